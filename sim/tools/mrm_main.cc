// mrm: reflected-mass metrics of a robot posture at a point of interest.
//
//   mrm --q 1.81,-1.76,-0.75,-2.43,-2.35,1.86,-2.27 --point tcp --json
//   mrm --posture q_max --direction 1,0,0 --region chest --velocity 0.3
//   mrm --trajectory motion.csv --region all --out results/trajectory
//   mrm --save-mjcf panda.xml           # the robot as a standalone MJCF file
//
// Bad input prints a message and nothing on stdout. Exit status and --version:
// sim/tools/tool_main.h.

#include <filesystem>
#include <iostream>

#include "sim/tools/mrm_command.h"
#include "sim/tools/tool_common.h"
#include "sim/tools/tool_main.h"
#include "sim/tools/trajectory_command.h"
#include "src/common/errors.h"
#include "src/common/utf8.h"
#include "src/robot/mjcf_robot.h"

int main(int argc, char** argv) {
  using namespace mrms::tools;
  ToolMain tool("mrm", "mrm: reflected-mass metrics (MRM, principal masses, GIM, manipulability) of a robot posture");
  CLI::App& app = tool.app();
  MrmArgs a;
  bool json_out = false;
  TrajectoryArgs trajectory;
  std::string save_mjcf;  // --save-mjcf FILE: the robot (scene form) as a standalone MJCF file
  app.add_option("--q", a.q_text, "joint angles, comma-separated [rad] (e.g. --q=-1.8,0.3,...), each within the joint's limits and +-100");
  app.add_option("--posture", a.posture, "a named posture from --postures (e.g. q_min, q_max)");
  app.add_option("--postures", a.postures_file, "YAML file with a 'postures' mapping (default: experiments/table1.yaml)");
  app.add_option("--point", a.point, "point of interest: tcp, flange, LINK or LINK:x,y,z (a URDF link; offset in the link frame, m, each within +-10)");
  app.add_option("--direction", a.direction_text, "direction x,y,z in the base frame for the reflected mass (any finite non-zero vector; normalised)");
  app.add_option("--region", a.region, "ISO/TS 15066 body region struck: " + mrms::iso15066_region_keys() + " (with --trajectory also all, the default)");
  app.add_option("--velocity", a.velocity_text, "relative speed for the collision force [m/s], 0..20 (needs --region)");
  app.add_flag("--json", json_out, "print one JSON object");
  app.add_flag("--allow-outside-limits", a.allow_outside_limits, "evaluate postures outside the joint limits");
  add_robot_options(app, &a.robot);
  app.add_option("--trajectory", trajectory.trajectory, "check a joint trajectory (CSV: time,JOINT,...; or YAML) against the ISO/TS 15066 speed limits of --region (default all)");
  app.add_option("--save-mjcf", save_mjcf, "write the robot as a standalone MJCF file (every link a body, with its geoms; effort limits as force-limited motors) and exit");
  add_output_options(&app, &trajectory.output, "output folder of --trajectory (default results/trajectory)");
  app.add_flag("--no-plots", trajectory.no_plots, "do not draw the speed plot (--trajectory)");
  app.add_flag("--quiet", trajectory.quiet, "print nothing on success (--trajectory)");
  return tool.run(argc, argv, [&] {
    if (!save_mjcf.empty()) {
      // one job per run: a trajectory (or its output folder) given with --save-mjcf would be dropped unseen
      const std::vector<std::pair<const char*, bool>> dropped = {
          {"--trajectory", !trajectory.trajectory.empty()}, {"--out", !trajectory.output.out.empty()},
          {"--q", !a.q_text.empty()},  {"--posture", !a.posture.empty()}, {"--direction", !a.direction_text.empty()},
          {"--region", !a.region.empty()}, {"--velocity", !a.velocity_text.empty()}, {"--json", json_out},
          {"--no-plots", trajectory.no_plots}, {"--quiet", trajectory.quiet}};
      for (const auto& [flag, given] : dropped)
        if (given)
          throw mrms::InputError(std::string("--save-mjcf writes the robot and exits: ") + flag +
                                 " would be ignored; run it separately");
      const mrms::Robot robot(robot_options(a.robot));
      mrms::write_output_file(save_mjcf, mrms::export_robot_mjcf(robot.mjcf()), trajectory.output.force);
      return 0;
    }
    if (!trajectory.trajectory.empty()) {
      if (!a.q_text.empty() || !a.posture.empty() || !a.direction_text.empty() || !a.velocity_text.empty() || json_out)
        throw mrms::InputError(
            "--trajectory takes its postures and velocities from the file: drop --q, --posture, --direction, --velocity, --json");
      mrms::check_utf8(a.point, "--point");
      const mrms::Robot robot(robot_options(a.robot));
      TrajectoryArgs t = trajectory;
      t.region = a.region;
      t.allow_outside_limits = a.allow_outside_limits;
      return run_trajectory_command(t, robot, a.point, argc, argv);
    }
    if (!trajectory.output.out.empty() || trajectory.output.force || trajectory.no_plots || trajectory.quiet)
      throw mrms::InputError("--out, --force, --no-plots and --quiet belong to --trajectory (--force also to --save-mjcf)");
    const MrmResult r = compute_mrm(a);
    if (json_out) {
      std::cout << r.json.dump(2) << "\n";
    } else {
      std::cout << mrm_text(r);
    }
    return 0;
  });
}
