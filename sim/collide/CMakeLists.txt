# collide: the rig, the replay and Table I (library mrms_collide; the tool is in sim/tools):
# the experiment file, the cover law and its contact, the controller and approach, the F/T
# sensor, the pendulum and body-region rigs, one replay, the table and its posture pairs.
add_library(mrms_collide STATIC
  experiment_config.cc
  cover_law.cc
  cover_contact.cc
  approach_trajectory.cc
  joint_impedance.cc
  elastic_joints.cc
  force_sensor.cc
  rig.cc
  rig_scene.cc
  pendulum_rig.cc
  body_region.cc
  body_region_rig.cc
  replay.cc
  table1.cc
  posture_pair.cc
)
target_include_directories(mrms_collide PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(mrms_collide PUBLIC mrms_robot mrms_io yaml-cpp nlohmann_json::nlohmann_json PRIVATE mrms_options)
