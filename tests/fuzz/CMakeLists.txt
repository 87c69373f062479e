# libFuzzer targets (MRMS_BUILD_FUZZERS, clang) and, in the normal test build, one
# regression test per target that feeds it the committed seeds and crash inputs.
# TARGET -> library it exercises, and a shipped file the target must accept (proves the
# harness gets past the parser's first check).
set(MRMS_FUZZ_TARGETS experiment_config cube_config urdf_to_mjcf cube_merge mjcf_robot)
set(MRMS_FUZZ_LIB_experiment_config mrms_studies)
set(MRMS_FUZZ_LIB_cube_config mrms_workspace)
set(MRMS_FUZZ_LIB_urdf_to_mjcf mrms_robot)
set(MRMS_FUZZ_LIB_cube_merge mrms_workspace)
set(MRMS_FUZZ_LIB_mjcf_robot mrms_robot)
set(MRMS_FUZZ_ACCEPT_experiment_config experiments/table1.yaml)
set(MRMS_FUZZ_ACCEPT_cube_config experiments/cube.yaml)
set(MRMS_FUZZ_ACCEPT_urdf_to_mjcf models/panda/panda.urdf)
set(MRMS_FUZZ_ACCEPT_cube_merge tests/fuzz/corpus/cube_merge/two_shards.txt)
set(MRMS_FUZZ_ACCEPT_mjcf_robot tests/fuzz/corpus/mjcf_robot/panda.xml)

foreach(t ${MRMS_FUZZ_TARGETS})
  if(MRMS_BUILD_FUZZERS)
    add_executable(fuzz_${t} ${t}_fuzz.cc)
    target_compile_definitions(fuzz_${t} PRIVATE MRMS_FUZZ_DRIVER=1)
    target_link_libraries(fuzz_${t} PRIVATE ${MRMS_FUZZ_LIB_${t}} mrms_options)
    target_include_directories(fuzz_${t} PRIVATE ${PROJECT_SOURCE_DIR})
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${t} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
  endif()
  if(MRMS_BUILD_TESTS AND NOT MRMS_BUILD_FUZZERS)
    mrms_add_test(fuzz_${t}_regression_test regression_test.cc ${t}_fuzz.cc LIBS ${MRMS_FUZZ_LIB_${t}})
    target_compile_definitions(fuzz_${t}_regression_test PRIVATE
      MRMS_FUZZ_TARGET="${t}" MRMS_FUZZ_SUITE=fuzz_${t} MRMS_FUZZ_ACCEPTED="${MRMS_FUZZ_ACCEPT_${t}}")
  endif()
endforeach()
