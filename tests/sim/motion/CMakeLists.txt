# Tests of the motion planner (sim/motion/) and of the motion tool: the task and its path,
# the three strategies and the speed scaling by independent routes, the execution in MuJoCo
# and the strikes, and the tool as a user runs it (it runs `mrm --trajectory` on the plans).
mrms_add_test(motion_tests
  motion_task_test.cc
  motion_planner_test.cc
  motion_execution_test.cc
  motion_cli_test.cc
  LIBS mrms_motion)
add_dependencies(motion_tests motion mrm)
