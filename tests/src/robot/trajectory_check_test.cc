// Tests src/robot/trajectory_check.h on the Panda: the finite differences against exact
// derivatives, the point's speed against finite differences of its position (a second
// route), the reflected mass along the velocity against a dense Lambda from M(q), the
// limits against Annex A, the violation flags, and bad input.
#include "src/robot/trajectory_check.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/common/errors.h"
#include "src/metrics/collision_force.h"
#include "src/metrics/reflected_mass.h"
#include "src/robot/posture_metrics.h"

namespace mrms {
namespace {

const Robot& panda() {
  static const Robot r{RobotOptions{}};
  return r;
}

const Eigen::VectorXd kQmin = (Eigen::VectorXd(7) << 1.81, -1.76, -0.75, -2.43, -2.35, 1.86, -2.27).finished();
// q_min with joints 1, 2 and 4 moved well inside their limits: the TCP travels ~0.6 m
const Eigen::VectorXd kQb = kQmin + (Eigen::VectorXd(7) << 0.8, 0.5, 0.0, 0.6, 0.0, 0.0, 0.0).finished();

// q(t) from q_min to kQb with a smooth (cosine) profile over duration_s, n samples
JointTrajectory smooth_motion(int n, double duration_s) {
  JointTrajectory t;
  t.q.resize(7, n);
  for (int i = 0; i < n; ++i) {
    const double s = duration_s * i / (n - 1);
    t.t_s.push_back(s);
    const double a = 0.5 - 0.5 * std::cos(M_PI * s / duration_s);
    t.q.col(i) = kQmin + a * (kQb - kQmin);
  }
  return t;
}

TEST(TrajectoryCheckTest, FiniteDifferencesAreExactForQuadraticsOnUnevenSteps) {
  JointTrajectory t;
  const std::vector<double> times = {0.0, 0.1, 0.25, 0.3, 0.7, 1.0};
  t.q.resize(2, times.size());
  for (size_t i = 0; i < times.size(); ++i) {
    t.t_s.push_back(times[i]);
    t.q(0, i) = 2.0 - 3.0 * times[i];                               // linear: exact everywhere
    t.q(1, i) = 1.0 + 0.5 * times[i] + 4.0 * times[i] * times[i];  // quadratic: exact inside
  }
  const Eigen::MatrixXd qd = joint_velocities(t);
  for (size_t i = 0; i < times.size(); ++i) {
    EXPECT_NEAR(qd(0, i), -3.0, 1e-12);
    if (i > 0 && i + 1 < times.size()) {
      EXPECT_NEAR(qd(1, i), 0.5 + 8.0 * times[i], 1e-12);
    }
  }
}

TEST(TrajectoryCheckTest, SpeedAndMassesAgreeWithIndependentRoutes) {
  const JointTrajectory t = smooth_motion(2001, 2.0);
  const PointOfInterest tcp = panda().point("tcp");
  const TrajectoryCheck c = check_trajectory(panda(), tcp, t, {&iso15066_body_region("chest")});
  ASSERT_EQ(c.t_s.size(), 2001u);
  RobotKinematics kin(panda());
  const double h = t.t_s[1] - t.t_s[0];
  for (int i = 100; i < 2000; i += 150) {
    // speed: central difference of the TCP position (error ~ h^2 |p'''| / 6 ~ 1e-7 m/s)
    kin.set_posture(t.q.col(i + 1));
    const Eigen::Vector3d p1 = kin.point_position_W(tcp);
    kin.set_posture(t.q.col(i - 1));
    const Eigen::Vector3d p0 = kin.point_position_W(tcp);
    const Eigen::Vector3d v = (p1 - p0) / (2 * h);
    EXPECT_NEAR(c.speed_mps[i], v.norm(), 1e-5) << i;
    // reflected mass along v from a dense M and J (not the half solve)
    kin.set_posture(t.q.col(i));
    Matrix3Xd Jv, Jw;
    kin.point_jacobian(tcp, &Jv, &Jw);
    const Eigen::Matrix3d L = lambda_v_inv(kin.mass_matrix(), Jv);
    EXPECT_NEAR(c.m_v_kg[i], reflected_mass(L, v), 1e-4 * c.m_v_kg[i]) << i;
    EXPECT_NEAR(c.mrm_kg[i], posture_metrics(kin, t.q.col(i), tcp).mrm_kg, 1e-12);
    const BodyRegion& chest = iso15066_body_region("chest");
    EXPECT_NEAR(c.regions[0].limit_mps[i],
                280.0 / std::sqrt(reduced_mass_kg(c.m_v_kg[i], chest.m_kg) * chest.k_N_per_m), 1e-12);
  }
}

TEST(TrajectoryCheckTest, ViolationsAreTheSamplesFasterThanTheLimit) {
  // the same path at two durations (peak TCP speed ~pi/2 x mean): in 0.15 s the TCP moves at
  // several m/s mid-motion, above the hand's ~1.5 m/s limit, in 20 s at a few cm/s
  const PointOfInterest tcp = panda().point("tcp");
  const BodyRegion& hand = iso15066_body_region("hand");
  const TrajectoryCheck slow = check_trajectory(panda(), tcp, smooth_motion(501, 20.0), {&hand});
  EXPECT_EQ(slow.regions[0].violations, 0);
  EXPECT_LT(slow.regions[0].worst_ratio, 1.0);
  const TrajectoryCheck fast = check_trajectory(panda(), tcp, smooth_motion(501, 0.15), {&hand, &iso15066_body_region("face")});
  const RegionTrack& r = fast.regions[0];
  int count = 0;
  for (size_t i = 0; i < fast.t_s.size(); ++i) {
    EXPECT_EQ(r.violation[i] != 0, fast.speed_mps[i] > r.limit_mps[i]) << i;
    count += r.violation[i];
  }
  EXPECT_EQ(count, r.violations);
  ASSERT_GT(r.violations, 0);
  EXPECT_LT(r.violations, 501);  // the ends are slow
  EXPECT_GT(r.first_violation_t_s, 0.0);
  EXPECT_GT(r.worst_ratio, 1.0);
  // the face permits no transient contact: every moving sample violates
  int moving = 0;
  for (double s : fast.speed_mps) moving += s > 0.0;
  EXPECT_EQ(fast.regions[1].violations, moving);
}

TEST(TrajectoryCheckTest, BadInputIsRejectedNamingTheSample) {
  const PointOfInterest tcp = panda().point("tcp");
  JointTrajectory one = smooth_motion(2, 1.0);
  one.t_s.resize(1);
  one.q.conservativeResize(7, 1);
  EXPECT_THROW(check_trajectory(panda(), tcp, one, {}), InputError);
  JointTrajectory back = smooth_motion(5, 1.0);
  back.t_s[3] = back.t_s[2];
  try {
    check_trajectory(panda(), tcp, back, {});
    ADD_FAILURE() << "times that do not increase were accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sample 4"), std::string::npos) << e.what();
  }
  JointTrajectory out = smooth_motion(5, 1.0);
  out.q(1, 2) = 3.0;
  try {
    check_trajectory(panda(), tcp, out, {});
    ADD_FAILURE() << "a posture outside the limits was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("trajectory sample 3: posture: joint panda_joint2"), std::string::npos) << e.what();
  }
  JointTrajectory rows = smooth_motion(5, 1.0);
  rows.q.conservativeResize(6, 5);
  EXPECT_THROW(check_trajectory(panda(), tcp, rows, {}), InputError);
}

}  // namespace
}  // namespace mrms
