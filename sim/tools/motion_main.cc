// motion: make a motion safe, not only check it (the paper's Sec. V): plan a task with
// three redundancy strategies and the SMU's time-optimal ISO/TS 15066 speed scaling, then
// check the plan by independent routes.
//
//   motion plan    --task experiments/motions/pick_and_place.yaml --out results/pick
//   motion execute --task experiments/motions/vertical_lift.yaml    # + MuJoCo execution, clips
//   motion strike  --task experiments/motions/straight_pass.yaml    # + strikes of the body-region rig
//
// Exit status and --version: sim/tools/tool_main.h.

#include "sim/tools/motion_commands.h"
#include "sim/tools/tool_main.h"
#include "src/common/errors.h"

int main(int argc, char** argv) {
  using namespace mrms::tools;
  ToolMain tool("motion", "motion: plan a task by three redundancy strategies under the ISO/TS 15066 speed limits, execute and strike it");
  CLI::App& app = tool.app();
  app.require_subcommand(1);
  RobotArgs robot_args;
  add_robot_options(app, &robot_args);
  MotionArgs plan_args, execute_args, strike_args;
  CLI::App* plan = app.add_subcommand("plan", "plan the task: baseline, local and database strategies, time-optimal speed scaling");
  add_motion_options(plan, &plan_args, MotionJob::kPlan);
  CLI::App* execute = app.add_subcommand("execute", "plan and execute it in MuJoCo with the joint impedance controller (clips)");
  add_motion_options(execute, &execute_args, MotionJob::kExecute);
  CLI::App* strike = app.add_subcommand("strike", "plan, execute and strike it with the ISO/TS 15066 body-region rig");
  add_motion_options(strike, &strike_args, MotionJob::kStrike);
  return tool.run(argc, argv, [&]() -> int {
    if (plan->parsed()) return run_motion_command(plan_args, robot_args, MotionJob::kPlan, argc, argv);
    if (execute->parsed()) return run_motion_command(execute_args, robot_args, MotionJob::kExecute, argc, argv);
    if (strike->parsed()) return run_motion_command(strike_args, robot_args, MotionJob::kStrike, argc, argv);
    return mrms::kExitBadInput;
  });
}
