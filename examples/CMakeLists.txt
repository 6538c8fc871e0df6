# Examples: the C++ capture run (built), and the Python examples run as tests.
add_executable(rnsim_example_capture cpp/capture.cpp)
target_link_libraries(rnsim_example_capture PRIVATE rnsim::rnsim)
target_compile_definitions(rnsim_example_capture PRIVATE RNSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
set_target_properties(rnsim_example_capture PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/cpp)

if(RNSIM_BUILD_TESTS)
  add_test(NAME examples.cpp_capture COMMAND rnsim_example_capture ${PROJECT_SOURCE_DIR}/models/plans/capture.yaml
           ${CMAKE_CURRENT_BINARY_DIR}/capture-cpp.csv)
  set_tests_properties(examples.cpp_capture PROPERTIES LABELS cli)
  if(TARGET rnsim_python)
    foreach(ex capture sweep_map custom_controller pinocchio_crosscheck pinocchio_spatial_crosscheck spatial_slew
             spatial_sweep_stalls)
      add_test(NAME examples.python_${ex} COMMAND ${Python_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python/${ex}.py
               ${CMAKE_CURRENT_BINARY_DIR}/out)
      set_tests_properties(examples.python_${ex} PROPERTIES LABELS python SKIP_RETURN_CODE 77
                           ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python")
    endforeach()
  endif()
endif()
