# --- plans (yaml-cpp stays private) ---
add_library(rnsim_plan src/plan.cpp src/plan_checks.cpp src/output.cpp src/npy.cpp src/spatial_plan.cpp src/spatial_output.cpp src/atomic_file.cpp src/sweep_io.cpp)
add_library(rnsim::plan ALIAS rnsim_plan)
target_link_libraries(rnsim_plan PUBLIC rnsim_sim rnsim_urdf PRIVATE yaml-cpp)
set_target_properties(rnsim_plan PROPERTIES EXPORT_NAME plan POSITION_INDEPENDENT_CODE ON)
list(APPEND RNSIM_COMPILED_TARGETS rnsim_plan)
