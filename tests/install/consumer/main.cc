// Uses the installed package as an application would: the MRM of the shipped Panda at
// q_min (TCP) and the ISO/TS 15066 transient speed limit for the chest with that mass.
// Prints "mrm_kg v_max_mps" with round-trip precision.

#include <cstdio>
#include <exception>

#include "src/metrics/iso15066.h"
#include "src/robot/posture_metrics.h"
#include "src/robot/robot.h"

int main() {
  try {
    mrms::RobotOptions options;
    options.urdf_path = CONSUMER_DATA_DIR "/models/panda/panda.urdf";
    // a robot file given by path names its flange and TCP (the suite assumes no Panda
    // frame on a file it cannot tell is its own): panda_link8, 0.1034 m along its z axis
    options.flange_link = "panda_link8";
    options.tcp_offset_F = Eigen::Vector3d(0.0, 0.0, 0.1034);
    const mrms::Robot robot(options);
    mrms::RobotKinematics kin(robot);
    Eigen::VectorXd q(7);
    q << 1.81, -1.76, -0.75, -2.43, -2.35, 1.86, -2.27;  // q_min of experiments/table1.yaml
    const mrms::PostureMetrics pm = mrms::posture_metrics(kin, q, robot.point("tcp"));
    const auto v_max = mrms::transient_speed_limit_mps(mrms::iso15066_body_region("chest"), pm.mrm_kg);
    std::printf("%.17g %.17g\n", pm.mrm_kg, v_max.value_or(-1.0));
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "consumer: %s\n", e.what());
    return 1;
  }
}
