# Thin command-line tools: parse, call the library, print or write results.
add_library(mrms_tool_common STATIC tool_common.cc trajectory_file.cc)
target_include_directories(mrms_tool_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrms_tool_common PUBLIC mrms_robot yaml-cpp nlohmann_json::nlohmann_json)

add_executable(mrm mrm_main.cc trajectory_command.cc)
target_link_libraries(mrm PRIVATE mrms_tool_common mrms_render)
