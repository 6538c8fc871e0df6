find_package(benchmark REQUIRED)
add_executable(rnsim_bench_dynamics bench_dynamics.cpp)
target_link_libraries(rnsim_bench_dynamics PRIVATE rnsim::rnsim benchmark::benchmark)
target_compile_definitions(rnsim_bench_dynamics PRIVATE RNSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")

add_executable(rnsim_bench_sweep bench_sweep.cpp)
target_link_libraries(rnsim_bench_sweep PRIVATE rnsim::rnsim benchmark::benchmark)
target_compile_definitions(rnsim_bench_sweep PRIVATE RNSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")

add_executable(rnsim_bench_control bench_control.cpp)
target_link_libraries(rnsim_bench_control PRIVATE rnsim::rnsim benchmark::benchmark)
target_compile_definitions(rnsim_bench_control PRIVATE RNSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")

add_executable(rnsim_bench_spatial bench_spatial.cpp)
target_link_libraries(rnsim_bench_spatial PRIVATE rnsim::rnsim benchmark::benchmark)
target_compile_definitions(rnsim_bench_spatial PRIVATE RNSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
