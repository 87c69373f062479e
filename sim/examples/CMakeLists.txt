# Examples: short numbered programs that use the libraries as another project would (the
# metrics core through mrms::metrics and mrms::robot). Each is run by ctest (test
# example_NN_...): exit status 0 and the line its result is printed on must appear.

option(MRMS_BUILD_EXAMPLES "Build the programs of sim/examples" ON)
if(NOT MRMS_BUILD_EXAMPLES)
  return()
endif()

# name, libraries, what its output must contain
set(mrms_examples
  "01_mrm_of_a_posture|mrms::robot|MRM [0-9.]+ kg, principal masses"
  "02_reflected_mass_along_a_direction|mrms::robot|m_u = [0-9.]+ kg"
  "03_safe_speed_for_a_body_region|mrms::robot|v_max [0-9.]+ m/s"
  "04_custom_replay|mrms_collide|peak force [0-9.]+ N")
foreach(entry IN LISTS mrms_examples)
  string(REPLACE "|" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 libs)
  list(GET parts 2 expect)
  add_executable(${name} ${name}.cc)
  # build/examples: beside build/bin, so the data folder is found the same way (data_path.h)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/examples)
  target_link_libraries(${name} PRIVATE ${libs} mrms_options)
  if(MRMS_BUILD_TESTS)
    # both must hold (PASS_REGULAR_EXPRESSION alone would ignore the exit status)
    add_test(NAME example_${name} COMMAND sh -c
      "out=$(\"$1\") || exit 1; printf '%s\\n' \"$out\"; printf '%s\\n' \"$out\" | grep -Eq \"$2\""
      sh $<TARGET_FILE:${name}> "${expect}")
  endif()
endforeach()
