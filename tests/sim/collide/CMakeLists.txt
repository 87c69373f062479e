# Tests of sim/collide, one file per header; `ctest -L collide` selects them (label: the
# folder). The posture-pair and replay tests also check that the studies (sim/studies) use
# the same pairs and flags.
mrms_add_test(collide_tests
  experiment_config_test.cc
  cover_law_test.cc
  cover_contact_test.cc
  approach_trajectory_test.cc
  joint_impedance_test.cc
  elastic_joints_test.cc
  force_sensor_test.cc
  rig_scene_test.cc
  pendulum_rig_test.cc
  body_region_test.cc
  body_region_rig_test.cc
  replay_test.cc
  table1_test.cc
  posture_pair_test.cc
  LIBS mrms_collide mrms_studies)
