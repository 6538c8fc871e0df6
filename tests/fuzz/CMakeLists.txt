# libFuzzer harnesses (reliability issue): the plan parser, the sweep parsers and the URDF
# loader, built with clang and -fsanitize=fuzzer,address,undefined (RNSIM_FUZZ=ON, set by
# tools/fuzz). Seeds in corpus/<harness>/, including every input that once crashed, hung
# or misbehaved. ctest -L fuzz runs each seed once; tools/fuzz fuzzes for a given time.
foreach(h plan sweep urdf)
  add_executable(fuzz_${h} fuzz_${h}.cpp)
  target_link_libraries(fuzz_${h} PRIVATE rnsim::rnsim)
  target_compile_definitions(fuzz_${h} PRIVATE RNSIM_MODELS_DIR="${PROJECT_SOURCE_DIR}/models")
  target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
  add_test(NAME fuzz.${h}_seeds COMMAND fuzz_${h} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${h})
  set_tests_properties(fuzz.${h}_seeds PROPERTIES LABELS fuzz)
endforeach()
