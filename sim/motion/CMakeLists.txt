# motion: tasks as data, redundancy resolution (baseline, local MRM descent, the database of
# exact minima), the SMU's time-optimal speed scaling, execution in MuJoCo, strikes of the
# ISO/TS 15066 body-region rig, and the result folder (the tool is sim/tools/motion_main.cc).
add_library(mrms_motion STATIC
  motion_task.cc
  tcp_path.cc
  redundancy.cc
  database_attractor.cc
  knot_minima_prelim.cc
  speed_scaling.cc
  motion_planner.cc
  motion_execution.cc
  motion_strikes.cc
  motion_clip.cc
  motion_report.cc
  ${PROJECT_SOURCE_DIR}/sim/report/report_document.cc)
target_include_directories(mrms_motion PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrms_motion PUBLIC mrms_workspace mrms_collide mrms_render mrms_io yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE mrms_options)

# the tool (its target moves to sim/tools/CMakeLists.txt after the test-folder split)
add_executable(motion ${PROJECT_SOURCE_DIR}/sim/tools/motion_main.cc ${PROJECT_SOURCE_DIR}/sim/tools/motion_commands.cc)
target_link_libraries(motion PRIVATE mrms_motion mrms_tool_common mrms_options)
