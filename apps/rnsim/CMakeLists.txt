find_package(CLI11 REQUIRED)
# The target is rnsim_cli (rnsim is the umbrella library); the binary is called rnsim.
add_executable(rnsim_cli main.cpp cmd_run.cpp cmd_check.cpp cmd_model.cpp cmd_sweep.cpp cmd_controllers.cpp)
target_link_libraries(rnsim_cli PRIVATE rnsim::rnsim CLI11::CLI11)
set_target_properties(rnsim_cli PROPERTIES OUTPUT_NAME rnsim)
install(TARGETS rnsim_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
