# Tests of the command-line tools (sim/tools): mrm, mrm --trajectory, collide and its
# subcommands, cube, run as a user runs them; their options and files.
mrms_add_test(tools_tests
  mrm_cli_test.cc
  trajectory_file_test.cc
  trajectory_command_test.cc
  collide_cli_test.cc
  safety_commands_test.cc
  cube_cli_test.cc
  tool_main_test.cc
  LIBS mrms_tool_common mrms_safety mrms_workspace nlohmann_json::nlohmann_json)
add_dependencies(tools_tests mrm collide cube)
