// Example 2: the reflected mass along a direction of motion.
//
//   build/examples/02_reflected_mass_along_a_direction [UX UY UZ]
//
// The mass the TCP of the Panda at q_max presents to a collision along u (base frame),
// m_u = (u^T Lambda_v^-1 u)^-1, next to its bounds: the smallest and largest principal
// masses, reached along their principal axes.

#include <cstdio>
#include <cstdlib>
#include <exception>

#include "src/metrics/reflected_mass.h"
#include "src/robot/posture_metrics.h"
#include "src/robot/mujoco_adapter.h"
#include "src/robot/robot.h"

int main(int argc, char** argv) {
  try {
    mrms::install_mujoco_handlers();
    const mrms::Robot robot(mrms::RobotOptions{});  // the shipped Panda (src/common/data_path.h)
    mrms::RobotKinematics kin(robot);
    Eigen::VectorXd q(7);
    q << 1.06, -0.98, -0.78, -2.30, -2.08, 2.63, -1.70;  // q_max [rad]
    const mrms::PostureMetrics pm = mrms::posture_metrics(kin, q, robot.point("tcp"));

    Eigen::Vector3d u_W = Eigen::Vector3d::UnitX();  // direction of motion in the base frame
    if (argc == 4) u_W = {std::atof(argv[1]), std::atof(argv[2]), std::atof(argv[3])};
    const double m_u_kg = mrms::reflected_mass(pm.Lambda_v_inv, u_W);  // normalises u
    std::printf("u = (%.3f, %.3f, %.3f): m_u = %.3f kg\n", u_W.x(), u_W.y(), u_W.z(), m_u_kg);
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d axis_W = pm.principal.axes.col(i);
      std::printf("principal axis %d (%.3f, %.3f, %.3f): m = %.3f kg\n", i + 1, axis_W.x(), axis_W.y(), axis_W.z(),
                  mrms::reflected_mass(pm.Lambda_v_inv, axis_W));
    }
    std::printf("MRM (mean over all directions) %.3f kg\n", pm.mrm_kg);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "02_reflected_mass_along_a_direction: %s\n", e.what());
    return 2;
  }
}
