# Tests of the workspace study (sim/workspace/) and of the Panda IK / self-motion code it
# adds to src/robot/ (self_motion_test.cc).
mrms_add_test(self_motion_test self_motion_test.cc LIBS mrms_workspace)
mrms_add_test(spearman_test spearman_test.cc LIBS mrms_workspace)
mrms_add_test(cube_sweep_test cube_sweep_test.cc LIBS mrms_workspace)
mrms_add_test(posture_optimiser_test posture_optimiser_test.cc LIBS mrms_workspace)
mrms_add_test(cube_cli_test cube_cli_test.cc LIBS mrms_workspace)
mrms_add_test(manifold_minimum_test manifold_minimum_test.cc LIBS mrms_workspace)
