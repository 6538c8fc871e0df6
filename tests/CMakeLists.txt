find_package(GTest REQUIRED)
include(GoogleTest)

set(RNSIM_MODELS_DIR ${PROJECT_SOURCE_DIR}/models)

# The tests' shared robots, laws and probes (unit/fixtures.hpp), compiled once.
add_library(rnsim_test_fixtures STATIC unit/fixtures.cpp)
target_link_libraries(rnsim_test_fixtures PUBLIC rnsim::rnsim)
target_include_directories(rnsim_test_fixtures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/unit)
target_compile_definitions(rnsim_test_fixtures PRIVATE RNSIM_MODELS_DIR="${RNSIM_MODELS_DIR}")

function(rnsim_unit_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE rnsim_test_fixtures GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/unit)
  target_compile_definitions(${name} PRIVATE RNSIM_MODELS_DIR="${RNSIM_MODELS_DIR}")
  if(RNSIM_UNITY_TESTS)
    set_target_properties(${name} PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endfunction()

# test_spatial first: its translation unit is the longest to compile (341 s of CPU under
# ASan, as one unity TU), and Ninja starts ready edges in the order they are defined, so
# defined last it started late and left one core idle for ~4 min of CI's sanitizer build.
rnsim_unit_test(test_spatial unit/spatial/test_spatial_dynamics.cpp unit/spatial/test_spatial_urdf.cpp
                unit/spatial/test_spatial_sim.cpp unit/spatial/test_spatial_laws.cpp)
rnsim_unit_test(test_model unit/planar/test_model.cpp unit/io/test_urdf.cpp unit/io/test_output.cpp
                unit/io/test_plan.cpp)
rnsim_unit_test(test_algorithm unit/planar/test_dynamics.cpp unit/planar/test_reduced.cpp unit/planar/test_serial_chain.cpp)
# Allocation counting says nothing under AddressSanitizer (its allocator replaces malloc) and
# this TU was the sanitizer build's longest (155 s of CPU): sanitized builds leave it out.
if(NOT RNSIM_SANITIZE)
  rnsim_unit_test(test_no_alloc unit/planar/test_no_alloc.cpp)
endif()
# The float instantiations: sanitized builds leave them out (38 s of CPU under ASan for the
# same templates the sanitized tests run in double and Dual).
if(NOT RNSIM_SANITIZE)
  rnsim_unit_test(test_float unit/planar/test_float.cpp)
endif()
# The headers alone (rnsim::core, no compiled instances) and a scalar the library does not
# compile (long double). Sanitized builds leave it out: it runs the templates the sanitized
# tests already run through rnsim::instances, and instantiating them all again under ASan
# cost 62 s of CPU.
if(NOT RNSIM_SANITIZE)
  add_executable(test_header_only unit/header_only/test_header_only.cpp)
  target_link_libraries(test_header_only PRIVATE rnsim::core GTest::gtest GTest::gtest_main)
  gtest_discover_tests(test_header_only DISCOVERY_TIMEOUT 60 PROPERTIES LABELS unit)
endif()
# GCC 12 reports a false -Wstringop-overread inside Eigen's vectorized float assignment
# (a 16-byte packet over a 12-byte Vector3f, guarded at run time); keep the build quiet.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND TARGET test_float)
  target_compile_options(test_float PRIVATE -Wno-stringop-overread)
endif()
rnsim_unit_test(test_integration unit/sim/test_integration.cpp)
rnsim_unit_test(test_sweep unit/io/test_sweep.cpp unit/io/test_sweep_spatial.cpp unit/io/test_sweep_stall.cpp)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/unit/control/CMakeLists.txt)
  include(unit/control/CMakeLists.txt)
endif()
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cli/CMakeLists.txt AND TARGET rnsim_cli)
  add_subdirectory(cli)
endif()
add_subdirectory(package)
