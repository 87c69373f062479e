// mrm: reflected-mass metrics of a robot posture at a point of interest.
//
//   mrm --q 1.81,-1.76,-0.75,-2.43,-2.35,1.86,-2.27 --point tcp --json
//   mrm --posture q_max --direction 1,0,0 --region chest --velocity 0.3
//
// Bad input prints a message and nothing on stdout. Exit status and --version:
// sim/tools/tool_main.h.

#include <iostream>

#include "sim/tools/mrm_command.h"
#include "sim/tools/tool_main.h"

int main(int argc, char** argv) {
  using namespace mrms::tools;
  ToolMain tool("mrm", "mrm: reflected-mass metrics (MRM, principal masses, GIM, manipulability) of a robot posture");
  CLI::App& app = tool.app();
  MrmArgs a;
  bool json_out = false;
  app.add_option("--q", a.q_text, "joint angles, comma-separated [rad] (e.g. --q=-1.8,0.3,...), each within the joint's limits and +-100");
  app.add_option("--posture", a.posture, "a named posture from --postures (e.g. q_min, q_max)");
  app.add_option("--postures", a.postures_file, "YAML file with a 'postures' mapping (default: experiments/table1.yaml)");
  app.add_option("--point", a.point, "point of interest: tcp, flange, LINK or LINK:x,y,z (a URDF link; offset in the link frame, m, each within +-10)");
  app.add_option("--direction", a.direction_text, "direction x,y,z in the base frame for the reflected mass (any finite non-zero vector; normalised)");
  app.add_option("--region", a.region, "ISO/TS 15066 body region struck: " + mrms::iso15066_region_keys());
  app.add_option("--velocity", a.velocity_text, "relative speed for the collision force [m/s], 0..20 (needs --region)");
  app.add_flag("--json", json_out, "print one JSON object");
  app.add_flag("--allow-outside-limits", a.allow_outside_limits, "evaluate postures outside the joint limits");
  add_robot_options(app, &a.robot);
  return tool.run(argc, argv, [&] {
    const MrmResult r = compute_mrm(a);
    if (json_out) {
      std::cout << r.json.dump(2) << "\n";
    } else {
      std::cout << mrm_text(r);
    }
    return 0;
  });
}
