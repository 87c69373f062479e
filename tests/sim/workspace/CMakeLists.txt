# Tests of the workspace study (sim/workspace/); the Panda IK and self-motion it uses are
# tested with src/robot (tests/src/robot/self_motion_test.cc), the cube tool with the tools.
mrms_add_test(workspace_tests
  spearman_test.cc
  cube_sweep_test.cc
  posture_optimiser_test.cc
  manifold_minimum_test.cc
  LIBS mrms_workspace)
