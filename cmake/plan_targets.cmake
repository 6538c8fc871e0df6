# --- plans (yaml-cpp stays private) ---
add_library(rnsim_plan src/planar/plan.cpp src/planar/plan_checks.cpp src/planar/output.cpp src/spatial/plan.cpp
            src/spatial/output.cpp src/io/npy.cpp src/io/atomic_file.cpp src/io/sweep_io.cpp)
add_library(rnsim::plan ALIAS rnsim_plan)
target_include_directories(rnsim_plan PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(rnsim_plan PUBLIC rnsim_sim rnsim_urdf PRIVATE yaml-cpp)
set_target_properties(rnsim_plan PROPERTIES EXPORT_NAME plan POSITION_INDEPENDENT_CODE ON)
list(APPEND RNSIM_COMPILED_TARGETS rnsim_plan)
