find_package(CLI11 REQUIRED)
# The target is rnsim_cli (rnsim is the umbrella library); the binary is called rnsim.
add_executable(rnsim_cli main.cpp cmd_run.cpp cmd_check.cpp cmd_model.cpp cmd_sweep.cpp cmd_controllers.cpp)
target_link_libraries(rnsim_cli PRIVATE rnsim::rnsim CLI11::CLI11)
set_target_properties(rnsim_cli PROPERTIES OUTPUT_NAME rnsim)
# One translation unit (RNSIM_UNITY_FRONTENDS): the subcommands' files each parsed CLI11 and
# rnsim's headers again (clang -O0: 44 CPU-s as seven TUs, 11 s as one).
set_target_properties(rnsim_cli PROPERTIES UNITY_BUILD ${RNSIM_UNITY_FRONTENDS} UNITY_BUILD_BATCH_SIZE 0)
install(TARGETS rnsim_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
