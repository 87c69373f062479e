// Tests sim/collide/approach_trajectory.h on the Panda at q_min: the speed profile against
// the closed-form minimum-jerk ramp, and the joint path against forward kinematics (the
// striking point on the straight line, at constant orientation, at the commanded speed).
#include "sim/collide/approach_trajectory.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

namespace mrms::collide {
namespace {

Eigen::VectorXd q_min() { return (Eigen::VectorXd(7) << 1.81, -1.76, -0.75, -2.43, -2.35, 1.86, -2.27).finished(); }

TEST(ApproachTrajectoryTest, SpeedProfileIsTheMinimumJerkRampThenCruise) {
  const Robot robot(RobotOptions{});
  ApproachParams p;
  p.v_mps = 0.15;
  const ApproachTrajectory traj(robot, robot.point("tcp"), q_min(), Eigen::Vector3d::UnitX(), p);
  const double Ta = p.acceleration_time_s, vr = p.v_mps;
  // the quintic ramp covers v_r Ta / 2 (its speed is symmetric about Ta / 2), then cruise
  EXPECT_NEAR(traj.start_distance_m(), vr * (0.5 * Ta + p.cruise_time_s), 1e-15);
  EXPECT_NEAR(traj.contact_time_s(), Ta + p.cruise_time_s, 1e-15);
  double s, v, a;
  traj.path(0.0, &s, &v, &a);
  EXPECT_EQ(v, 0.0);
  EXPECT_EQ(a, 0.0);
  traj.path(0.5 * Ta, &s, &v, &a);
  EXPECT_NEAR(v, 0.5 * vr, 1e-15);
  EXPECT_NEAR(a, vr / Ta * 30.0 / 16.0, 1e-12);  // peak acceleration 15 v_r / (8 Ta) at mid-ramp
  traj.path(traj.contact_time_s(), &s, &v, &a);
  EXPECT_NEAR(s, 0.0, 1e-15);
  EXPECT_EQ(v, vr);
  traj.path(traj.contact_time_s() + 0.02, &s, &v, &a);  // the commanded path goes on into the plate
  EXPECT_NEAR(s, 0.02 * vr, 1e-15);
  // the speed is the derivative of the path: central differences, O(dt^2) ~ 1e-12
  const double dt = 1e-6;
  for (double t : {0.03, 0.1, 0.17, 0.25}) {
    double s1, s2, v0, dummy;
    traj.path(t - dt, &s1, &dummy, &dummy);
    traj.path(t + dt, &s2, &dummy, &dummy);
    traj.path(t, &s, &v0, &dummy);
    EXPECT_NEAR((s2 - s1) / (2 * dt), v0, 1e-8) << t;
  }
}

TEST(ApproachTrajectoryTest, JointPathKeepsThePointOnTheLineAtConstantOrientation) {
  const Robot robot(RobotOptions{});
  const PointOfInterest tcp = robot.point("tcp");
  RobotKinematics kin(robot);
  const Eigen::Vector3d u_W = Eigen::Vector3d(1.0, 0.3, -0.2).normalized();
  const ApproachTrajectory traj(robot, tcp, q_min(), u_W, ApproachParams{});
  kin.set_posture(q_min());
  const Eigen::Vector3d p_contact = kin.point_position_W(tcp);
  const Eigen::Matrix3d R_contact = kin.link_pose_W(tcp).linear();

  JointReference ref;
  traj.reference(traj.contact_time_s(), &ref);
  EXPECT_LT((ref.q - q_min()).cwiseAbs().maxCoeff(), 1e-12);  // s = 0 is the contact posture
  // RK4 in s at 0.1 mm steps and cubic Hermite between the nodes: errors of order h^4, far
  // below 1 nm on the 10 cm path
  for (double t = 0.0; t <= traj.end_time_s(); t += 0.0137) {
    traj.reference(t, &ref);
    kin.set_posture(ref.q);
    const Eigen::Vector3d p = kin.point_position_W(tcp);
    EXPECT_LT((p - (p_contact + ref.s_m * u_W)).norm(), 1e-9) << t;
    const Eigen::AngleAxisd dR(kin.link_pose_W(tcp).linear() * R_contact.transpose());
    EXPECT_LT(std::abs(dR.angle()), 1e-8) << t;
    // the joint velocity moves the point at the commanded speed along u, without rotating
    // it. dq/ds is interpolated linearly between the nodes (h = 0.1 mm): error h^2 / 8
    // |d^3q/ds^3| ~ 1e-9 x O(10 m^-2) relative; 1e-7 of the speed leaves a factor of ~5
    Matrix3Xd J_v, J_w;
    kin.point_jacobian(tcp, &J_v, &J_w);
    EXPECT_LT((J_v * ref.qd - ref.v_mps * u_W).norm(), 1e-7 * ref.v_mps + 1e-15) << t;
    EXPECT_LT((J_w * ref.qd).norm(), 1e-7 * ref.v_mps + 1e-15) << t;
  }
  EXPECT_LT(traj.max_path_error_m(), 1e-9);
}

}  // namespace
}  // namespace mrms::collide
