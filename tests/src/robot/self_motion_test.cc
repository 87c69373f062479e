// Tests src/robot/self_motion.h and the closed-form IK it is built on
// (src/robot/panda_inverse_kinematics.h).
//
// Independent routes: the closed form is checked against MuJoCo's forward kinematics of
// the URDF (not the DH table it is derived from), and its completeness against a dense
// numeric IK search (Levenberg-Marquardt on MuJoCo's Jacobian) from random seeds.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "src/common/errors.h"
#include "src/robot/self_motion.h"

namespace mrms {
namespace {

Vector7d qmin() { return (Vector7d() << 1.81, -1.76, -0.75, -2.43, -2.35, 1.86, -2.27).finished(); }
Vector7d qmax() { return (Vector7d() << 1.06, -0.98, -0.78, -2.30, -2.08, 2.63, -1.70).finished(); }

class SelfMotionTest : public ::testing::Test {
 protected:
  Robot robot{RobotOptions{}};
  RobotKinematics kin{robot};
  PandaSelfMotion sm{robot};
  PointOfInterest tcp = robot.point("tcp");

  PoseError error_of(const Vector7d& q, const EndEffectorPose& pose) {
    const EndEffectorPose p = end_effector_pose(kin, q);
    return {(p.p_tcp_W - pose.p_tcp_W).norm(), Eigen::AngleAxisd(pose.R_WF.transpose() * p.R_WF).angle()};
  }

  Vector7d random_posture(std::mt19937& rng) {
    Vector7d q;
    for (int i = 0; i < 7; ++i) q[i] = std::uniform_real_distribution<double>(sm.lower_rad()[i], sm.upper_rad()[i])(rng);
    return q;
  }

  // Damped least squares on the 6 joints q1..q6 at fixed q7 (MuJoCo kinematics), from seed.
  // Returns false if it does not converge to 1e-12 m / rad.
  bool numeric_ik(const EndEffectorPose& pose, Vector7d* q, bool q7_free) {
    for (int it = 0; it < 200; ++it) {
      kin.set_posture(*q);
      const Eigen::Vector3d e_p = pose.p_tcp_W - kin.point_position_W(tcp);
      const Eigen::AngleAxisd aa(pose.R_WF * kin.link_pose_W(tcp).linear().transpose());
      Eigen::Matrix<double, 6, 1> e;
      e << e_p, aa.angle() * aa.axis();
      if (e.norm() < 1e-12) return true;
      Matrix3Xd J_v, J_w;
      kin.point_jacobian(tcp, &J_v, &J_w);
      Eigen::Matrix<double, 6, 7> J;
      J << J_v, J_w;
      if (!q7_free) J.col(6).setZero();
      // damping 1e-6: negligible at convergence, keeps steps bounded near singularities
      const Eigen::Matrix<double, 6, 6> A = J * J.transpose() + 1e-6 * Eigen::Matrix<double, 6, 6>::Identity();
      *q += J.transpose() * A.ldlt().solve(e);
    }
    return false;
  }
};

TEST_F(SelfMotionTest, DhModelMatchesMujocoForwardKinematics) {
  // check values of the DH table of Gaz et al. 2019 at q_min, printed to 1e-5 m
  const Eigen::Isometry3d T = panda_flange_pose_W(sm.dh(), qmin());
  EXPECT_NEAR(T.translation().x(), 0.39967, 1e-5);
  EXPECT_NEAR(T.translation().y(), 0.00430, 1e-5);
  EXPECT_NEAR(T.translation().z(), 0.65883, 1e-5);
  std::mt19937 rng(1);
  const PointOfInterest flange = robot.point("flange");
  for (int k = 0; k < 200; ++k) {
    const Vector7d q = random_posture(rng);
    kin.set_posture(q);
    const PoseError e = pose_error(panda_flange_pose_W(sm.dh(), q), kin.link_pose_W(flange));
    // same link lengths and angles (the URDF writes pi/2 to 17 digits): the two routes
    // differ by round-off of ~20 rotation products, ~1e-15 each
    EXPECT_LT(e.position_m, 1e-12);
    EXPECT_LT(e.rotation_rad, 1e-12);
  }
}

TEST_F(SelfMotionTest, EveryConfigurationReachesThePoseInsideTheLimits) {
  std::mt19937 rng(2);
  std::vector<EndEffectorPose> poses{end_effector_pose(kin, qmin()), end_effector_pose(kin, qmax())};
  for (int k = 0; k < 30; ++k) poses.push_back(end_effector_pose(kin, random_posture(rng)));
  int total = 0;
  for (const EndEffectorPose& pose : poses) {
    const auto configs = sm.enumerate(pose);
    EXPECT_FALSE(configs.empty());  // each pose comes from a posture inside the limits
    for (const auto& c : configs) {
      const PoseError e = error_of(c.q, pose);
      EXPECT_LT(e.position_m, 1e-6);
      EXPECT_LT(e.rotation_rad, 1e-6);
      EXPECT_TRUE(((c.q - sm.lower_rad()).array() >= 0.0).all() && ((sm.upper_rad() - c.q).array() >= 0.0).all());
      EXPECT_DOUBLE_EQ(c.q[6], sm.q7_at(c.q7_index));
      ++total;
    }
  }
  EXPECT_GT(total, 32 * 10);
}

TEST_F(SelfMotionTest, PaperPosturesShareAPoseAndAreOnTheEnumeratedManifold) {
  const EndEffectorPose a = end_effector_pose(kin, qmin()), b = end_effector_pose(kin, qmax());
  // the printed angles are rounded to 0.01 rad, i.e. each is off by <= 0.005 rad. To first
  // order that moves the TCP by <= 0.005 * sum_i |J_v column i| and turns the flange by
  // <= 0.005 * 7 rad, for each of the two postures
  double bound_m = 0.0;
  for (const Vector7d& q : {qmin(), qmax()}) {
    kin.set_posture(q);
    Matrix3Xd J_v, J_w;
    kin.point_jacobian(tcp, &J_v, &J_w);
    bound_m += 0.005 * J_v.colwise().norm().sum();
  }
  const double distance_m = (a.p_tcp_W - b.p_tcp_W).norm();
  const double angle_rad = Eigen::AngleAxisd(a.R_WF.transpose() * b.R_WF).angle();
  std::printf("q_min vs q_max: TCP %.2f mm apart (rounding bound %.2f mm), flange %.4f rad (bound 0.07)\n",
              1e3 * distance_m, 1e3 * bound_m, angle_rad);
  EXPECT_LT(distance_m, bound_m);
  EXPECT_LT(angle_rad, 2 * 7 * 0.005);
  const auto configs = sm.enumerate(a);
  for (const Vector7d& q : {qmin(), qmax()}) {
    double best = 1e9;
    for (const auto& c : configs) best = std::min(best, (c.q - q).cwiseAbs().maxCoeff());
    EXPECT_LT(best, 0.1) << "nearest enumerated configuration differs by " << best << " rad in some joint";
  }
}

// Completeness at fixed q7: every numeric solution from 400 random seeds is one the closed
// form found (1e-6 rad: the numeric route converges to 1e-12, the closed form is exact).
TEST_F(SelfMotionTest, RandomSeedSearchAtFixedQ7FindsNothingNew) {
  std::mt19937 rng(3);
  for (int k = 0; k < 6; ++k) {
    const EndEffectorPose pose = end_effector_pose(kin, random_posture(rng));
    const double q7 = std::uniform_real_distribution<double>(-2.8, 2.8)(rng);
    const auto closed = sm.solve_at_q7(pose, q7);
    for (int s = 0; s < 400; ++s) {
      Vector7d q = random_posture(rng);
      q[6] = q7;
      if (!numeric_ik(pose, &q, false) || !sm.fit_to_limits(&q)) continue;
      double best = 1e9;
      for (const auto& c : closed) best = std::min(best, (c.q - q).cwiseAbs().maxCoeff());
      EXPECT_LT(best, 1e-6) << "numeric solution missed by the closed form at q7 = " << q7;
    }
  }
}

// Completeness of the discretised manifold: numeric 7-DoF solutions (q7 free) lie on it,
// i.e. the closed form at their own q7 contains them; and the q7 grid holds their
// continuation: following the solution's IK branch from its q7 to the nearest grid value
// (closed form at 16 intermediate q7), the enumerated set has a configuration no farther
// than that path's length. The worst such distance is printed (it is the discretisation's
// resolution in joint space, large only where the manifold is steep near singularities).
TEST_F(SelfMotionTest, RandomSeedSearchWithFreeQ7FindsNothingOffTheManifold) {
  std::mt19937 rng(4);
  double worst_grid_distance = 0.0;
  int solutions = 0, followed = 0;
  const double step = sm.q7_at(1) - sm.q7_at(0);
  for (int k = 0; k < 8; ++k) {
    const EndEffectorPose pose = end_effector_pose(kin, random_posture(rng));
    const auto grid = sm.enumerate(pose);
    for (int s = 0; s < 500; ++s) {
      Vector7d q = random_posture(rng);
      if (!numeric_ik(pose, &q, true) || !sm.fit_to_limits(&q)) continue;
      ++solutions;
      int branch = -1;
      double best = 1e9;
      for (const auto& c : sm.solve_at_q7(pose, q[6])) {
        const double d = (c.q - q).cwiseAbs().maxCoeff();
        if (d < best) {
          best = d;
          branch = c.branch;
        }
      }
      ASSERT_LT(best, 1e-6) << "numeric solution off the closed-form manifold";
      // follow the branch to the nearest grid q7
      const int index = static_cast<int>(std::lround((q[6] - sm.q7_at(0)) / step));
      const double q7_grid = sm.q7_at(index);
      Vector7d prev = q;
      double path = 0.0;
      bool continuous = true;
      for (int t = 1; t <= 16 && continuous; ++t) {
        const double q7 = q[6] + (q7_grid - q[6]) * t / 16.0;
        continuous = false;
        for (const auto& c : sm.solve_at_q7(pose, q7)) {
          if (c.branch != branch) continue;
          path += (c.q - prev).cwiseAbs().maxCoeff();
          prev = c.q;
          continuous = true;
        }
      }
      if (!continuous) continue;  // the branch leaves the limits before the grid value
      ++followed;
      double g = 1e9;
      for (const auto& c : grid) g = std::min(g, (c.q - q).cwiseAbs().maxCoeff());
      EXPECT_LE(g, path + 1e-9) << "the grid misses the continuation of a numeric solution";
      worst_grid_distance = std::max(worst_grid_distance, g);
    }
  }
  EXPECT_GT(solutions, 100);  // ~7 % of random seeds converge inside the limits
  EXPECT_GT(followed, solutions / 2);
  std::printf("%d numeric solutions, %d followed to the grid; worst distance from the 72-sample grid %.4f rad\n",
              solutions, followed, worst_grid_distance);
}

TEST_F(SelfMotionTest, RejectsBadOptions) {
  SelfMotionOptions o;
  o.q7_samples = 1;
  EXPECT_THROW(PandaSelfMotion(robot, o), InputError);
}

}  // namespace
}  // namespace mrms
