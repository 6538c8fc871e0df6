# The Python package `rnsim` (pybind11 from Debian, NumPy in and out): the extension
# module rnsim._rnsim and the pure-Python layer in python/rnsim/. In the build tree the
# package is assembled in ${PROJECT_BINARY_DIR}/python/rnsim (PYTHONPATH=build/python);
# installed into RNSIM_PYTHON_INSTALL_DIR (relative to the prefix).
set(RNSIM_PY_OUT ${PROJECT_BINARY_DIR}/python/rnsim)
pybind11_add_module(rnsim_python MODULE
  src/module.cpp src/planar/model.cpp src/planar/algorithms.cpp src/planar/control.cpp src/planar/sim.cpp
  src/spatial/model.cpp src/spatial/sim.cpp src/spatial/laws.cpp)
target_link_libraries(rnsim_python PRIVATE rnsim::rnsim)
target_include_directories(rnsim_python PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
set_target_properties(rnsim_python PROPERTIES OUTPUT_NAME _rnsim LIBRARY_OUTPUT_DIRECTORY ${RNSIM_PY_OUT})
# Two translation units of four files (RNSIM_UNITY_FRONTENDS; two, for the two cores of the
# CI machines): each file parsed pybind11 and rnsim's headers again (clang -O0: 128 CPU-s as
# eight TUs, 40 s as two).
set_target_properties(rnsim_python PROPERTIES UNITY_BUILD ${RNSIM_UNITY_FRONTENDS} UNITY_BUILD_BATCH_SIZE 4)
target_compile_definitions(rnsim_python PRIVATE RNSIM_VERSION_STRING="${PROJECT_VERSION}")

# the pure-Python files next to the extension (copied at build time, so edits are picked up)
file(GLOB RNSIM_PY_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/rnsim/*.py ${CMAKE_CURRENT_SOURCE_DIR}/rnsim/*.pyi
     ${CMAKE_CURRENT_SOURCE_DIR}/rnsim/py.typed)
set(_copied "")
foreach(f IN LISTS RNSIM_PY_FILES)
  get_filename_component(_n ${f} NAME)
  add_custom_command(OUTPUT ${RNSIM_PY_OUT}/${_n} COMMAND ${CMAKE_COMMAND} -E copy_if_different ${f} ${RNSIM_PY_OUT}/${_n}
                     DEPENDS ${f} VERBATIM)
  list(APPEND _copied ${RNSIM_PY_OUT}/${_n})
endforeach()
add_custom_target(rnsim_python_files ALL DEPENDS ${_copied})
add_dependencies(rnsim_python rnsim_python_files)

install(TARGETS rnsim_python LIBRARY DESTINATION ${RNSIM_PYTHON_INSTALL_DIR}/rnsim COMPONENT python)
install(FILES ${RNSIM_PY_FILES} DESTINATION ${RNSIM_PYTHON_INSTALL_DIR}/rnsim COMPONENT python)

if(RNSIM_BUILD_TESTS AND TARGET rnsim_cli)
  # one ctest test per pytest file (they run in parallel); they compare with the CLI
  file(GLOB _pytests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(t IN LISTS _pytests)
    get_filename_component(_n ${t} NAME_WE)
    add_test(NAME python.${_n} COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${t}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python.${_n} PROPERTIES LABELS python TIMEOUT 600
      ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;RNSIM_CLI=$<TARGET_FILE:rnsim_cli>;RNSIM_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  endforeach()
endif()
