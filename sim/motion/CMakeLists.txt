# motion: tasks as data, redundancy resolution (baseline, local MRM descent, the database of
# exact minima), the SMU's time-optimal speed scaling, execution in MuJoCo, strikes of the
# ISO/TS 15066 body-region rig, and the result folder (the tool is sim/tools/motion_main.cc).
add_library(mrms_motion STATIC
  motion_task.cc
  tcp_path.cc
  redundancy.cc
  database_attractor.cc
  speed_scaling.cc
  motion_planner.cc
  motion_execution.cc
  motion_strikes.cc
  motion_clip.cc
  motion_report.cc)
target_include_directories(mrms_motion PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrms_motion PUBLIC mrms_workspace mrms_safety mrms_report mrms_render mrms_io yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE mrms_options)

