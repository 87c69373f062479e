# Workspace study (paper Figs. 6 and 7): self-motion enumeration over the ISO 9283 cube,
# the cube sweep and its result files, MRM posture optimisation, and the correlation study
# with the collide rig. The `cube` tool is the thin front end.

# The closed-form Panda IK and the self-motion enumeration are pure robot math: they live
# in src/robot/ (target mrms_robot).
add_library(mrms_workspace STATIC
  cube_config.cc
  cube_sweep.cc
  manifold_minimum.cc
  cube_results.cc
  cube_plots.cc
  posture_optimiser.cc
  spearman.cc
  output_dir.cc)
target_include_directories(mrms_workspace PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrms_workspace PUBLIC mrms_robot mrms_render yaml-cpp nlohmann_json::nlohmann_json Threads::Threads
  PRIVATE mrms_options)

# point 4 (correlation with simulated collisions) needs the collide rig
if(TARGET mrms_collide)
  target_sources(mrms_workspace PRIVATE correlation_study.cc)
  target_link_libraries(mrms_workspace PUBLIC mrms_collide)
  target_compile_definitions(mrms_workspace PUBLIC MRMS_HAVE_COLLIDE=1)
endif()

add_executable(cube cube_main.cc)
target_link_libraries(cube PRIVATE mrms_workspace mrms_tool_common mrms_options)
