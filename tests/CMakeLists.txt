# Tests mirror src/ and sim/: tests/src/metrics/reflected_mass_test.cc tests
# src/metrics/reflected_mass.h, and so on. The test files of one folder are one executable
# (tests/src/metrics -> metrics_tests): linked once, while ctest still runs every test on
# its own (gtest_discover_tests lists them when ctest starts).
include(GoogleTest)

# mrms_add_test(NAME SOURCES... LIBS lib...): one GoogleTest executable of a folder's test
# files, registered with ctest test by test.
# Test suites are named after the header they test, in CamelCase with the suffix Test
# (reflected_mass.h -> ReflectedMassTest); ctest labels each with the folder of its module
# (`ctest -L collide`, `ctest -L metrics`).
function(mrms_add_test name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  # every test runs under the MuJoCo guard: a MuJoCo warning or error fails it
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS} ${PROJECT_SOURCE_DIR}/tests/support/mujoco_test_environment.cc)
  # the PCH's headers are on every test's include path
  target_link_libraries(${name} PRIVATE GTest::gtest_main mrms_options mujoco::mujoco Eigen3::Eigen
    nlohmann_json::nlohmann_json yaml-cpp ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  # the tests' inputs (tests/data, experiments/, models/); never compiled into a library
  target_compile_definitions(${name} PRIVATE MRMS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MRMS_VERSION="${PROJECT_VERSION}")
  # The test code itself at -O1 (the libraries it tests keep the build type's flags): it
  # compiles about twice as fast as at -O3, and the time of a test is spent in the libraries.
  target_compile_options(${name} PRIVATE -O1)
  # (The test code stays instrumented in a sanitizer build: uninstrumented test objects
  # linked with instrumented libraries break Eigen's aligned allocation, whose malloc/free
  # pairing depends on whether ASan is on in the translation unit - a bad-free in every
  # test that passes a matrix across.)
  # one PCH for every test executable (the library PCH's headers and GoogleTest), built by
  # the first test target and reused by the others: they share flags and definitions
  if(MRMS_PRECOMPILED_HEADERS)
    get_property(pch_owner GLOBAL PROPERTY MRMS_TEST_PCH_OWNER)
    if(pch_owner)
      target_precompile_headers(${name} REUSE_FROM ${pch_owner})
    else()
      target_precompile_headers(${name} PRIVATE ${MRMS_PCH_HEADERS} <gtest/gtest.h>)
      set_property(GLOBAL PROPERTY MRMS_TEST_PCH_OWNER ${name})
    endif()
  endif()
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  # the folder of its first source file: tests/src/metrics/x_test.cc -> metrics
  list(GET ARG_UNPARSED_ARGUMENTS 0 first_source)
  get_filename_component(first_source ${first_source} ABSOLUTE)
  get_filename_component(label ${first_source} DIRECTORY)
  get_filename_component(label ${label} NAME)
  # listed when ctest starts, not after every link: the build does not run test binaries
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 DISCOVERY_MODE PRE_TEST
    PROPERTIES ENVIRONMENT "MRMS_BIN_DIR=${PROJECT_BINARY_DIR}/bin" LABELS ${label})
endfunction()

foreach(dir src sim/tools sim/render sim/collide sim/studies sim/safety sim/report sim/workspace sim/motion sim/python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
