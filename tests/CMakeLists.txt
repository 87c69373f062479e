# Tests mirror src/ and sim/: tests/src/metrics/reflected_mass_test.cc tests
# src/metrics/reflected_mass.h, and so on. Every test file is one executable.
include(GoogleTest)

# mrms_add_test(NAME SOURCES... LIBS lib...): one GoogleTest executable, registered with ctest.
# Test suites are named after the header they test, in CamelCase with the suffix Test
# (reflected_mass.h -> ReflectedMassTest); ctest labels each with the folder of its module
# (`ctest -L collide`, `ctest -L metrics`).
function(mrms_add_test name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  # every test runs under the MuJoCo guard: a MuJoCo warning or error fails it
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS} ${PROJECT_SOURCE_DIR}/tests/support/mujoco_test_environment.cc)
  target_link_libraries(${name} PRIVATE GTest::gtest_main mrms_options mujoco::mujoco ${ARG_LIBS})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  # the tests' inputs (tests/data, experiments/, models/); never compiled into a library
  target_compile_definitions(${name} PRIVATE MRMS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MRMS_VERSION="${PROJECT_VERSION}")
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
  # the folder of its first source file: tests/src/metrics/x_test.cc -> metrics
  list(GET ARG_UNPARSED_ARGUMENTS 0 first_source)
  get_filename_component(first_source ${first_source} ABSOLUTE)
  get_filename_component(label ${first_source} DIRECTORY)
  get_filename_component(label ${label} NAME)
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "MRMS_BIN_DIR=${PROJECT_BINARY_DIR}/bin" LABELS ${label})
endfunction()

foreach(dir src sim/tools sim/render sim/collide sim/report sim/workspace sim/python)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
