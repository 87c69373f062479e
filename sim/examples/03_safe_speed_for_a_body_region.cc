// Example 3: the safe speed for a body region (ISO/TS 15066 Annex A).
//
//   build/examples/03_safe_speed_for_a_body_region [REGION]     (default: hand)
//
// The transient speed limit v_max = F_max / sqrt(mu k) of the Panda's TCP at q_min moving
// along +x of the base frame into the region, with the reflected mass along that direction
// and, for comparison, with the MRM; then the eq. (16) force at 0.3 m/s.

#include <cstdio>
#include <exception>

#include "src/metrics/collision_force.h"
#include "src/metrics/iso15066.h"
#include "src/metrics/reflected_mass.h"
#include "src/robot/posture_metrics.h"
#include "src/robot/mujoco_adapter.h"
#include "src/robot/robot.h"

int main(int argc, char** argv) {
  try {
    mrms::install_mujoco_handlers();
    const mrms::BodyRegion& region = mrms::iso15066_body_region(argc > 1 ? argv[1] : "hand");  // InputError lists the keys
    const mrms::Robot robot(mrms::RobotOptions{});
    mrms::RobotKinematics kin(robot);
    Eigen::VectorXd q(7);
    q << 1.81, -1.76, -0.75, -2.43, -2.35, 1.86, -2.27;  // q_min [rad]
    const mrms::PostureMetrics pm = mrms::posture_metrics(kin, q, robot.point("tcp"));
    const double m_u_kg = mrms::reflected_mass(pm.Lambda_v_inv, Eigen::Vector3d::UnitX());

    std::printf("%s: k %.0f N/m, m %.2f kg, F_transient %.0f N\n", std::string(region.name).c_str(), region.k_N_per_m,
                region.m_kg, region.f_transient_N());
    const auto v_u = mrms::transient_speed_limit_mps(region, m_u_kg);
    const auto v_mrm = mrms::transient_speed_limit_mps(region, pm.mrm_kg);
    if (!v_u || !v_mrm) {
      std::printf("transient contact with this region is not permitted\n");
      return 0;
    }
    std::printf("along +x: m_u %.3f kg -> v_max %.3f m/s\n", m_u_kg, *v_u);
    std::printf("MRM       %.3f kg -> v_max %.3f m/s\n", pm.mrm_kg, *v_mrm);
    const double v_mps = 0.3;
    std::printf("at %.1f m/s along +x: F = %.1f N (limit %.0f N)\n", v_mps,
                mrms::collision_force_N(m_u_kg, region.m_kg, region.k_N_per_m, v_mps), region.f_transient_N());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "03_safe_speed_for_a_body_region: %s\n", e.what());
    return 2;
  }
}
