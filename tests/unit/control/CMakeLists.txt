# included from tests/CMakeLists.txt
rnsim_unit_test(test_control unit/control/test_laws.cpp unit/control/test_reactionless.cpp
                unit/control/test_diagnostics.cpp unit/control/test_frame_a.cpp)
rnsim_unit_test(test_capture_sim unit/control/test_capture_sim.cpp)
# The search that found the stall pinned in test_diagnostics.cpp (not a test itself, so
# sanitized builds, which only run tests, leave it out).
if(NOT RNSIM_SANITIZE)
  add_executable(rnsim_stall_search unit/control/stall_search.cpp)
  target_link_libraries(rnsim_stall_search PRIVATE rnsim_test_fixtures)
  target_compile_definitions(rnsim_stall_search PRIVATE RNSIM_MODELS_DIR="${RNSIM_MODELS_DIR}")
endif()
