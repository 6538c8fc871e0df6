cmake_minimum_required(VERSION 3.25)
project(rnsim VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Reactionless control of free-floating space robots")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
# Release is -O2 here (not CMake's -O3): the figures in BENCHMARKS.md are for -O2.
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG" CACHE STRING "" FORCE)

option(RNSIM_BUILD_TESTS "Build the tests" ON)
option(RNSIM_BUILD_BENCHMARKS "Build the Google Benchmark suites" ON)
option(RNSIM_BUILD_APPS "Build the rnsim command-line tool" ON)
option(RNSIM_SANITIZE "Build with -fsanitize=address,undefined" OFF)
option(RNSIM_BUILD_EXAMPLES "Build examples/cpp (and test examples/python)" ON)
option(RNSIM_PYTHON "Build the Python package (pybind11; skipped with a note when pybind11 is not found)" ON)
option(RNSIM_FUZZ "Build the libFuzzer harnesses in tests/fuzz (clang; see tools/fuzz)" OFF)
option(RNSIM_UNITY_TESTS "Compile each unit-test executable as one translation unit (CI's sanitizer build: less CPU)" OFF)
option(RNSIM_UNITY_FRONTENDS "Compile the CLI as one translation unit and the Python module as two (their files share CLI11 or pybind11 and rnsim's headers: about a third of the CPU); OFF: one per file, for quicker edits" ON)
option(RNSIM_ARGUMENT_CHECKS "Check argument sizes of the public algorithms (rnsim/check.hpp)" ON)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(SUNDIALS REQUIRED)
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)

if(RNSIM_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "RNSIM_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++, or run tools/fuzz")
  endif()
  # everything instrumented for coverage; the harnesses add the fuzzer's main. A fuzz build
  # is a sanitized build (below), so its tests, when built (tools/fuzz --tests, CI), run
  # under ASan + UBSan with the sanitized builds' switches.
  add_compile_options(-fsanitize=fuzzer-no-link)
  set(RNSIM_SANITIZE ON)
endif()

if(RNSIM_SANITIZE)
  # float-cast-overflow is not in GCC's "undefined" group (it is in clang's): casts of
  # out-of-range doubles
  add_compile_options(-fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined,float-cast-overflow)
endif()

configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/include/rnsim/version.hpp @ONLY)

# --- header-only core: model, algorithms, controllers (Eigen only) ---
add_library(rnsim_core INTERFACE)
add_library(rnsim::core ALIAS rnsim_core)
target_include_directories(rnsim_core INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<BUILD_INTERFACE:${PROJECT_BINARY_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(rnsim_core INTERFACE Eigen3::Eigen)
target_compile_features(rnsim_core INTERFACE cxx_std_17)
if(NOT RNSIM_ARGUMENT_CHECKS)
  target_compile_definitions(rnsim_core INTERFACE RNSIM_NO_ARGUMENT_CHECKS)
endif()
set_target_properties(rnsim_core PROPERTIES EXPORT_NAME core)

# --- the templates compiled once (explicit instantiation; docs/architecture.md) ---
# The law adapters, the Data buffers, the floating-base terms and the laws' diagnostics for
# double and Dual, and the (double) model builders. Every target
# that links it gets RNSIM_EXTERN_TEMPLATES, under which the headers declare these
# `extern template` (or only declare the builders), so no other translation unit compiles
# them again. Linking rnsim::core alone keeps the headers fully header-only.
file(GLOB RNSIM_INSTANCE_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/instances/*.cpp)
add_library(rnsim_instances ${RNSIM_INSTANCE_SOURCES})
add_library(rnsim::instances ALIAS rnsim_instances)
target_link_libraries(rnsim_instances PUBLIC rnsim_core)
target_compile_definitions(rnsim_instances PUBLIC RNSIM_EXTERN_TEMPLATES)
set_target_properties(rnsim_instances PROPERTIES EXPORT_NAME instances POSITION_INDEPENDENT_CODE ON)

# --- URDF input (urdfdom stays private) ---
add_library(rnsim_urdf src/planar/urdf.cpp src/spatial/urdf.cpp)
add_library(rnsim::urdf ALIAS rnsim_urdf)
target_include_directories(rnsim_urdf PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rnsim_urdf PUBLIC rnsim_instances PRIVATE urdfdom::urdfdom_model)
set_target_properties(rnsim_urdf PROPERTIES EXPORT_NAME urdf POSITION_INDEPENDENT_CODE ON)

# --- CVODE integration (SUNDIALS stays private) ---
add_library(rnsim_cvode src/sim/integrator.cpp src/sim/small_vector.cpp src/sim/dense_lu.cpp)
add_library(rnsim::cvode ALIAS rnsim_cvode)
target_include_directories(rnsim_cvode PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rnsim_cvode PUBLIC rnsim_instances
  PRIVATE SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
          SUNDIALS::sunlinsoldense_shared SUNDIALS::sunnonlinsolfixedpoint_shared)
set_target_properties(rnsim_cvode PROPERTIES EXPORT_NAME cvode POSITION_INDEPENDENT_CODE ON)

# --- phase simulation (double only, over rnsim_cvode) ---
# Controllers: one file each in src/controllers/; the registry's list is generated from them.
file(GLOB RNSIM_CONTROLLER_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/controllers/*.cpp)
set(_list "")
foreach(src IN LISTS RNSIM_CONTROLLER_SOURCES)
  get_filename_component(_name ${src} NAME_WE)
  string(APPEND _list "RNSIM_CONTROLLER(${_name})\n")
endforeach()
file(CONFIGURE OUTPUT ${PROJECT_BINARY_DIR}/src/rnsim_controllers_list.inc CONTENT "${_list}")
add_library(rnsim_sim src/planar/simulator.cpp src/planar/equations.cpp src/planar/metrics.cpp src/spatial/simulator.cpp src/spatial/sweep.cpp src/sim/sweep.cpp src/control/registry.cpp
            ${RNSIM_CONTROLLER_SOURCES})
target_include_directories(rnsim_sim PRIVATE ${PROJECT_BINARY_DIR}/src ${PROJECT_SOURCE_DIR}/src)
find_package(Threads REQUIRED)
add_library(rnsim::sim ALIAS rnsim_sim)
target_link_libraries(rnsim_sim PUBLIC rnsim_instances rnsim_cvode Threads::Threads)
set_target_properties(rnsim_sim PROPERTIES EXPORT_NAME sim POSITION_INDEPENDENT_CODE ON)

set(RNSIM_COMPILED_TARGETS rnsim_instances rnsim_urdf rnsim_cvode rnsim_sim)
if(EXISTS ${PROJECT_SOURCE_DIR}/src/planar/plan.cpp)
  include(${PROJECT_SOURCE_DIR}/cmake/plan_targets.cmake)
endif()

# --- umbrella ---
add_library(rnsim INTERFACE)
add_library(rnsim::rnsim ALIAS rnsim)
target_link_libraries(rnsim INTERFACE rnsim_core ${RNSIM_COMPILED_TARGETS})

if(RNSIM_BUILD_APPS AND EXISTS ${PROJECT_SOURCE_DIR}/apps/rnsim/CMakeLists.txt)
  add_subdirectory(apps/rnsim)
endif()

if(RNSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# --- Python package (python/): pybind11 and NumPy from Debian, for the Debian interpreter
# that python3-numpy and python3-pytest belong to unless -DPython_EXECUTABLE=... says otherwise
if(RNSIM_PYTHON)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3 AND NOT SKBUILD)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python COMPONENTS Interpreter Development.Module)
  find_package(pybind11 CONFIG QUIET)
  if(Python_FOUND AND pybind11_FOUND)
    if(NOT DEFINED RNSIM_PYTHON_INSTALL_DIR)
      # the interpreter's own site directory when installing into its prefix (e.g.
      # /usr/local/lib/python3.11/dist-packages), else PREFIX/lib/pythonX.Y/site-packages
      # (where colcon's setup.bash puts PYTHONPATH); "." in a wheel (scikit-build-core)
      execute_process(COMMAND ${Python_EXECUTABLE} -c "
import os, sys, sysconfig
prefix = os.path.realpath(sys.argv[1])
own = sysconfig.get_path('platlib')
if os.path.realpath(own).startswith(prefix + os.sep):
    print(os.path.relpath(own, prefix))
else:
    print(sysconfig.get_path('platlib', 'posix_prefix', {'platbase': '/', 'base': '/'}).lstrip('/'))
" ${CMAKE_INSTALL_PREFIX} OUTPUT_VARIABLE _pydir OUTPUT_STRIP_TRAILING_WHITESPACE)
      if(SKBUILD)
        set(_pydir ".")
      endif()
      set(RNSIM_PYTHON_INSTALL_DIR ${_pydir} CACHE STRING "Python package install directory, relative to the prefix")
    endif()
    add_subdirectory(python)
  else()
    message(STATUS "rnsim: the Python package is not built (pybind11 or the Python development files not found; tools/setup installs them)")
  endif()
endif()
if(RNSIM_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(RNSIM_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
if(RNSIM_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# --- install and package config ---
install(DIRECTORY include/rnsim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/include/rnsim/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/rnsim)
install(TARGETS rnsim_core ${RNSIM_COMPILED_TARGETS} rnsim EXPORT rnsimTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(EXPORT rnsimTargets NAMESPACE rnsim:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rnsim)
configure_package_config_file(cmake/rnsimConfig.cmake.in ${PROJECT_BINARY_DIR}/rnsimConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rnsim)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rnsimConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/rnsimConfig.cmake ${PROJECT_BINARY_DIR}/rnsimConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/rnsim)
install(DIRECTORY models/ DESTINATION ${CMAKE_INSTALL_DATADIR}/rnsim/models
  PATTERN "*.csv" EXCLUDE PATTERN "*.json" EXCLUDE)
install(FILES package.xml DESTINATION ${CMAKE_INSTALL_DATADIR}/rnsim)
