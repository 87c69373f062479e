# The command-line tools, one shape (tool_main.h): each main declares its options and calls
# a command function (*_command(s).cc) that parses, calls the libraries of sim/ and src/,
# and writes its results. Nothing below sim/tools includes from here.
add_library(mrms_tool_common STATIC tool_main.cc tool_common.cc trajectory_file.cc)
target_include_directories(mrms_tool_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrms_tool_common PUBLIC mrms_robot mrms_io yaml-cpp nlohmann_json::nlohmann_json)

add_executable(mrm mrm_main.cc mrm_command.cc trajectory_command.cc)
target_link_libraries(mrm PRIVATE mrms_tool_common mrms_report)

# the libraries are defined in the folders after this one (sim/CMakeLists.txt); CMake
# resolves the names when it generates
add_executable(collide collide_main.cc collide_commands.cc map_command.cc study_commands.cc safety_commands.cc)
target_link_libraries(collide PRIVATE mrms_collide mrms_studies mrms_safety mrms_report mrms_tool_common)

add_executable(cube cube_main.cc cube_commands.cc)
target_link_libraries(cube PRIVATE mrms_workspace mrms_studies mrms_tool_common mrms_options)

add_executable(motion motion_main.cc motion_commands.cc)
target_link_libraries(motion PRIVATE mrms_motion mrms_tool_common mrms_options)
