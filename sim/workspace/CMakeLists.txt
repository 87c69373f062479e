# Workspace study (paper Figs. 6 and 7): self-motion enumeration over the ISO 9283 cube,
# the cube sweep and its result files, MRM posture optimisation, and the correlation study
# with the collide rig. The `cube` tool (sim/tools/cube_main.cc) is the thin front end.

# The closed-form Panda IK and the self-motion enumeration are pure robot math: they live
# in src/robot/ (target mrms_robot).
add_library(mrms_workspace STATIC
  cube_config.cc
  cube_sweep.cc
  manifold_minimum.cc
  cube_results.cc
  posture_optimiser.cc
  spearman.cc
  correlation_study.cc)
target_include_directories(mrms_workspace PUBLIC ${PROJECT_SOURCE_DIR})
# the correlation study replays postures with the collide rig
target_link_libraries(mrms_workspace PUBLIC mrms_robot mrms_render mrms_collide mrms_io yaml-cpp nlohmann_json::nlohmann_json
  Threads::Threads PRIVATE mrms_options)
