# collide: the pendulum rig and the Table I replay (library mrms_collide; the tool is in sim/tools).
add_library(mrms_collide STATIC
  cover_law.cc
  experiment_config.cc
  cover_contact.cc
  pendulum_rig.cc
  approach_trajectory.cc
  joint_impedance.cc
  elastic_joints.cc
  force_sensor.cc
  replay.cc
  table1.cc
  posture_pair.cc
  calibrate.cc
  unknowns.cc
  peak_model.cc
  sensitivity.cc
  identification.cc
  body_region.cc
  body_region_rig.cc
  rig_scene.cc
  safety_check.cc
)
target_include_directories(mrms_collide PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrms_collide PUBLIC mrms_robot mrms_io yaml-cpp nlohmann_json::nlohmann_json NLopt::nlopt Threads::Threads)

# the direction and point map (collide map): replays over many directions, sharded like the
# cube sweep (src/common/sharded_table.h)
add_library(mrms_collide_map STATIC direction_map.cc)
target_include_directories(mrms_collide_map PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrms_collide_map PUBLIC mrms_collide Threads::Threads PRIVATE mrms_options)

# the tool is sim/tools/collide_main.cc (its command functions are next to it)
