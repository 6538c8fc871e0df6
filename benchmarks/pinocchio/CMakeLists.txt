# Side-by-side benchmark of rnsim and Pinocchio (optional; see benchmarks/with-pinocchio).
# Configured with CMAKE_PREFIX_PATH pointing at the `pin` wheel's cmeel.prefix.
cmake_minimum_required(VERSION 3.25)
project(rnsim_vs_pinocchio CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_FLAGS_RELEASE "-O2 -DNDEBUG")
find_package(pinocchio REQUIRED)
find_package(benchmark REQUIRED)
add_executable(rnsim_vs_pinocchio bench_vs_pinocchio.cpp bench_spatial_vs_pinocchio.cpp)
# rnsim's header-only core, built with the same Eigen (the wheel's) and the same flags
target_include_directories(rnsim_vs_pinocchio PRIVATE ${RNSIM_SOURCE_DIR}/include ${RNSIM_BINARY_DIR}/include)
target_link_libraries(rnsim_vs_pinocchio PRIVATE pinocchio::pinocchio benchmark::benchmark)
target_compile_definitions(rnsim_vs_pinocchio PRIVATE RNSIM_MODELS_DIR="${RNSIM_SOURCE_DIR}/models")
