# Tests of the workspace study (sim/workspace/); the Panda IK and self-motion it uses are
# tested with src/robot (tests/src/robot/self_motion_test.cc).
mrms_add_test(spearman_test spearman_test.cc LIBS mrms_workspace)
mrms_add_test(cube_sweep_test cube_sweep_test.cc LIBS mrms_workspace)
mrms_add_test(posture_optimiser_test posture_optimiser_test.cc LIBS mrms_workspace)
mrms_add_test(cube_cli_test cube_cli_test.cc LIBS mrms_workspace)
mrms_add_test(manifold_minimum_test manifold_minimum_test.cc LIBS mrms_workspace)
