# Installs rnsim into a staging prefix and builds a tiny consumer project against it
# with find_package(rnsim REQUIRED).
set(stage ${CMAKE_CURRENT_BINARY_DIR}/stage)
add_test(NAME package.install
  COMMAND ${CMAKE_COMMAND} --install ${PROJECT_BINARY_DIR} --prefix ${stage})
add_test(NAME package.consumer_configure
  COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/consumer -B ${CMAKE_CURRENT_BINARY_DIR}/consumer
          -DCMAKE_PREFIX_PATH=${stage} -DCMAKE_BUILD_TYPE=Release
          -DRNSIM_MODELS_DIR=${PROJECT_SOURCE_DIR}/models)
add_test(NAME package.consumer_build
  COMMAND ${CMAKE_COMMAND} --build ${CMAKE_CURRENT_BINARY_DIR}/consumer)
add_test(NAME package.consumer_run COMMAND ${CMAKE_CURRENT_BINARY_DIR}/consumer/consumer)
set_tests_properties(package.install PROPERTIES FIXTURES_SETUP rnsim_stage LABELS package)
set_tests_properties(package.consumer_configure PROPERTIES FIXTURES_REQUIRED rnsim_stage
  FIXTURES_SETUP rnsim_consumer_cfg LABELS package)
set_tests_properties(package.consumer_build PROPERTIES FIXTURES_REQUIRED rnsim_consumer_cfg
  FIXTURES_SETUP rnsim_consumer_bin LABELS package)
set_tests_properties(package.consumer_run PROPERTIES FIXTURES_REQUIRED rnsim_consumer_bin
  PASS_REGULAR_EXPRESSION "m~w = 2[0-9.]+ kg m\\^2.*plan 'rns_joint_ptp' with [0-9]+ registered controllers: goal met" LABELS package)
# The install carries the shipped models and plans, never generated CSV/JSON output.
add_test(NAME package.no_generated_files
  COMMAND sh -c "test -f '${stage}/share/rnsim/models/plans/capture.yaml' && \
! find '${stage}/share/rnsim' -name '*.csv' -o -name '*.json' | grep -q ."
)
set_tests_properties(package.no_generated_files PROPERTIES FIXTURES_REQUIRED rnsim_stage LABELS package)
# The Python package is installed under the prefix (RNSIM_PYTHON_INSTALL_DIR) and imports
# from there with PYTHONPATH set, as docs/python.md says.
if(TARGET rnsim_python)
  add_test(NAME package.python_import
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${stage}/${RNSIM_PYTHON_INSTALL_DIR}
            ${Python_EXECUTABLE} -c "import rnsim, sys; assert rnsim.__file__.startswith(sys.argv[1]), rnsim.__file__; print(rnsim.__version__, rnsim.load_urdf(sys.argv[2]))"
            ${stage} ${PROJECT_SOURCE_DIR}/models/paper_3r.urdf)
  set_tests_properties(package.python_import PROPERTIES FIXTURES_REQUIRED rnsim_stage LABELS package)
endif()
