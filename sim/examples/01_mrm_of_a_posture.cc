// Example 1: the Mean Reflected Mass of a posture, from a URDF.
//
//   build/examples/01_mrm_of_a_posture [ROBOT.urdf]
//
// Loads the robot (default: the shipped Panda with hand), sets posture q_min of the
// collision experiment and prints the MRM, the principal masses and the GIM at the TCP.

#include <cstdio>
#include <exception>

#include "src/common/data_path.h"
#include "src/robot/posture_metrics.h"
#include "src/robot/mujoco_adapter.h"
#include "src/robot/robot.h"

int main(int argc, char** argv) {
  try {
    mrms::install_mujoco_handlers();  // programs, not libraries, choose MuJoCo's error policy
    mrms::RobotOptions options;       // the Panda of models/panda/panda.urdf, with hand
    options.urdf_path = argc > 1 ? argv[1] : mrms::data_file("models/panda/panda.urdf").string();
    const mrms::Robot robot(options);
    mrms::RobotKinematics kin(robot);  // per-thread workspace

    Eigen::VectorXd q(7);
    q << 1.81, -1.76, -0.75, -2.43, -2.35, 1.86, -2.27;  // q_min [rad]
    robot.check_posture(q, /*allow_outside_limits=*/false);
    const mrms::PostureMetrics pm = mrms::posture_metrics(kin, q, robot.point("tcp"));

    std::printf("robot %s: %d dof, %.3f kg\n", options.urdf_path.c_str(), robot.dof(), robot.total_mass_kg());
    std::printf("TCP at (%.3f, %.3f, %.3f) m, status %s\n", pm.p_W.x(), pm.p_W.y(), pm.p_W.z(),
                mrms::to_string(pm.status));
    std::printf("MRM %.3f kg, principal masses %.3f %.3f %.3f kg, GIM %.3f kg^1.5\n", pm.mrm_kg,
                pm.principal.masses_kg[0], pm.principal.masses_kg[1], pm.principal.masses_kg[2], pm.gim_kg32);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "01_mrm_of_a_posture: %s\n", e.what());
    return 2;
  }
}
