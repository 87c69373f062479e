// Tests sim/workspace/manifold_minimum.h and the interval description of the self-motion
// (src/robot/self_motion.h intervals()).
//
// Independent route, written here: a bounded random-restart numerical IK on the chain's
// kinematics (MuJoCo's forward kinematics and Jacobian of the URDF, q7 free, no q7
// parameterisation and no closed form), followed by a bounded descent of the MRM along the
// 1-D null space. Whatever in-limit posture it reaches must not have a lower MRM than the
// exact manifold minimum.

#include "sim/workspace/manifold_minimum.h"

#include <gtest/gtest.h>

#include <cmath>
#include <Eigen/SVD>
#include <algorithm>
#include <random>
#include <string>

#include "src/metrics/collision_force.h"
#include "src/robot/posture_metrics.h"

namespace mrms::workspace {
namespace {

using Vector6d = Eigen::Matrix<double, 6, 1>;

class ManifoldMinimumTest : public ::testing::Test {
 protected:
  Robot robot{RobotOptions{}};
  RobotKinematics kin{robot};
  PandaSelfMotion sm{robot};
  PointOfInterest tcp = robot.point("tcp");
  ManifoldMinimaOptions mo{{"paper_head", PaperHeadExample::m_kg, PaperHeadExample::k_N_per_m}, 1.0, 1e-8};

  Vector7d lo() const { return sm.lower_rad(); }
  Vector7d hi() const { return sm.upper_rad(); }
  bool in_limits(const Vector7d& q) const {
    return ((q - lo()).array() >= 0.0).all() && ((hi() - q).array() >= 0.0).all();
  }

  Vector6d pose_residual(const Vector7d& q, const EndEffectorPose& pose) {
    kin.set_posture(q);
    const Eigen::AngleAxisd aa(pose.R_WF * kin.link_pose_W(tcp).linear().transpose());
    Vector6d e;
    e << pose.p_tcp_W - kin.point_position_W(tcp), aa.angle() * aa.axis();
    return e;
  }
  Eigen::Matrix<double, 6, 7> task_jacobian(const Vector7d& q) {
    kin.set_posture(q);
    Matrix3Xd J_v, J_w;
    kin.point_jacobian(tcp, &J_v, &J_w);
    Eigen::Matrix<double, 6, 7> J;
    J << J_v, J_w;
    return J;
  }

  // Bounded Gauss-Newton (damped, joints clamped to their limits each step) onto the
  // pose; true if the residual falls below 1e-12 m / rad inside the limits.
  bool bounded_ik(const EndEffectorPose& pose, Vector7d* q, int iterations = 100) {
    for (int it = 0; it < iterations; ++it) {
      const Vector6d e = pose_residual(*q, pose);
      if (e.norm() < 1e-12) return in_limits(*q);
      const auto J = task_jacobian(*q);
      // damping 1e-8: negligible at convergence, bounds the steps near singularities
      const Eigen::Matrix<double, 6, 6> A = J * J.transpose() + 1e-8 * Eigen::Matrix<double, 6, 6>::Identity();
      *q = (*q + J.transpose() * A.ldlt().solve(e)).cwiseMax(lo()).cwiseMin(hi());
    }
    return false;
  }

  double mrm(const Vector7d& q) { return posture_metrics(kin, q, tcp).mrm_kg; }

  // Bounded descent of the MRM along the manifold: steps along the Jacobian's null vector
  // (both signs), each projected back onto the pose inside the limits, halved until none
  // improves and the step is below 1e-9 rad.
  double descend(const EndEffectorPose& pose, Vector7d* q) {
    double f = mrm(*q);
    double step = 0.05;
    while (step > 1e-9) {
      const Eigen::JacobiSVD<Eigen::Matrix<double, 6, 7>> svd(task_jacobian(*q), Eigen::ComputeFullV);
      const Vector7d n = svd.matrixV().col(6);
      bool improved = false;
      for (const double sgn : {1.0, -1.0}) {
        Vector7d t = (*q + sgn * step * n).cwiseMax(lo()).cwiseMin(hi());
        if (!bounded_ik(pose, &t, 30)) continue;
        const double ft = mrm(t);
        if (ft < f) {
          f = ft;
          *q = t;
          improved = true;
          break;
        }
      }
      if (!improved) step *= 0.5;
    }
    return f;
  }

  Vector7d random_posture(std::mt19937& rng) {
    Vector7d q;
    for (int i = 0; i < 7; ++i) q[i] = std::uniform_real_distribution<double>(lo()[i], hi()[i])(rng);
    return q;
  }
};

// The posture of the report that the 72-sample grid stepped over: TCP (0.515, 0.1, 0.026),
// tool down, yaw pi/4; q2 is 4 mrad from its limit, MRM 1.551 kg (the grid's minimum was
// 1.975 kg). The printed posture is rounded to 1e-4 rad, so it is first moved onto the pose.
TEST_F(ManifoldMinimumTest, FindsTheShortIntervalTheGridSteppedOver) {
  const EndEffectorPose pose{Eigen::Vector3d(0.515, 0.1, 0.026), tool_orientation_W(M_PI / 4)};
  Vector7d q = (Vector7d() << -1.5785, -1.7586, 1.7192, -2.1643, 1.8091, 1.5868, 0.1683).finished();
  ASSERT_TRUE(bounded_ik(pose, &q));
  const double m_known = mrm(q);
  EXPECT_NEAR(m_known, 1.551, 1e-3);  // the value of the report (given to 4 digits)
  double grid_min = INFINITY;
  for (const auto& c : sm.enumerate(pose)) grid_min = std::min(grid_min, mrm(c.q));
  std::printf("grid minimum %.4f kg, known posture %.4f kg\n", grid_min, m_known);
  // an interval of some branch contains the known posture's q7, also when the feasibility
  // grid is the 72-value grid itself (step 0.082 rad, wider than the interval): then the
  // search for hidden extrema has to find it
  SelfMotionOptions coarse;
  coarse.interval_refinement = 1;
  const PandaSelfMotion sm_coarse(robot, coarse);
  bool covered_coarse = false;
  for (const SelfMotionInterval& iv : sm_coarse.intervals(pose)) {
    covered_coarse = covered_coarse || (q[6] >= iv.q7_lo_rad && q[6] <= iv.q7_hi_rad && iv.branch == 7);
    if (iv.branch == 7) {
      EXPECT_LT(iv.q7_hi_rad - iv.q7_lo_rad, sm.q7_at(1) - sm.q7_at(0));
    }
  }
  EXPECT_TRUE(covered_coarse);
  bool covered = false;
  for (const SelfMotionInterval& iv : sm.intervals(pose)) {
    if (q[6] < iv.q7_lo_rad || q[6] > iv.q7_hi_rad) continue;
    Vector7d qb;
    if (sm.branch_feasibility(sm.flange_pose_W(pose), iv.branch, q[6], &qb) >= 0.0 &&
        (qb - q).cwiseAbs().maxCoeff() < 1e-6) {
      covered = true;
      std::printf("interval of branch %d: q7 in [%.6f, %.6f], ends %s / %s\n", iv.branch, iv.q7_lo_rad, iv.q7_hi_rad,
                  to_string(iv.lo_end), to_string(iv.hi_end));
    }
  }
  EXPECT_TRUE(covered);
  const ManifoldMinima mm = manifold_minima(kin, sm, pose, tcp, mo);
  ASSERT_GE(mm.mrm_min.branch, 0);
  EXPECT_LE(mm.mrm_min.mrm_kg, m_known * (1.0 + 1e-12));
  EXPECT_LE(mm.mrm_min.mrm_kg, descend(pose, &q) * (1.0 + 1e-6));
}

// The 5-D task contains every fixed-yaw task at the same TCP: its minimum is no higher
// than theirs at the yaw grid's values and at pi/4, and its minimiser keeps the TCP and
// the tool axis (to 1e-9) inside the limits.
TEST_F(ManifoldMinimumTest, ToolAxisTaskIsNoWorseThanAnyFixedYaw) {
  CubeConfig cube;
  cube.grid_points = 5;
  for (const int index : {31, 62}) {
    const Eigen::Vector3d p = grid_point_W(cube, index);
    const ManifoldMinima free_yaw = manifold_minima_tool_axis(kin, sm, p, tcp, mo);
    ASSERT_GE(free_yaw.mrm_min.branch, 0);
    for (const double yaw : {M_PI / 4, -M_PI / 2, 1.0, 2.5}) {
      const ManifoldMinima fixed = manifold_minima(kin, sm, {p, tool_orientation_W(yaw)}, tcp, mo);
      if (fixed.mrm_min.branch < 0) continue;
      EXPECT_LE(free_yaw.mrm_min.mrm_kg, fixed.mrm_min.mrm_kg * (1.0 + 1e-12)) << "yaw " << yaw;
      EXPECT_LE(free_yaw.gim_min.gim_kg32, fixed.gim_min.gim_kg32 * (1.0 + 1e-12)) << "yaw " << yaw;
    }
    const EndEffectorPose e = end_effector_pose(kin, free_yaw.mrm_min.q);
    EXPECT_LT((e.p_tcp_W - p).norm(), 1e-9);
    EXPECT_LT((e.R_WF.col(2) + Eigen::Vector3d::UnitZ()).norm(), 1e-9);
    EXPECT_TRUE(in_limits(free_yaw.mrm_min.q));
  }
}

// 31 poses: 12 of random postures, 9 of postures with a joint within 1e-3 rad of a limit,
// 6 near singularities (shoulder q2 ~ 0, elbow stretched q4 at its upper limit, wrist q6
// ~ 0), 4 points of the 5 x 5 x 5 cube with the study's tool orientation. At each, 40
// random seeds (seed 11) plus the generating posture go through the bounded IK; the 4
// solutions of lowest MRM are descended along the null space. No in-limit posture found
// may beat the exact minimum by more than 1e-6 relative: the numeric postures reach the
// pose only to 1e-12 m / rad, and near a singularity the MRM moves with the pose by up to
// |dMRM/dq| / sigma_min(J) ~ 1e4 kg per unit of pose error, i.e. < 1e-8 kg; 1e-6 (1.5 ug
// on 1.5 kg) is far below any missed interval (the report's was 27 %) and far above
// that. The exact minimiser itself must reach the pose to 1e-9 m / rad (MuJoCo FK).
TEST_F(ManifoldMinimumTest, RandomRestartIkNeverBeatsTheExactMinimum) {
  std::mt19937 rng(11);
  std::vector<std::pair<std::string, Vector7d>> generators;
  for (int k = 0; k < 12; ++k) generators.emplace_back("random", random_posture(rng));
  const int limit_joints[9] = {0, 1, 2, 3, 4, 5, 1, 3, 5};
  for (int k = 0; k < 9; ++k) {
    Vector7d q = random_posture(rng);
    const int j = limit_joints[k];
    q[j] = k % 2 == 0 ? lo()[j] + 1e-3 : hi()[j] - 1e-3;
    generators.emplace_back("near limit q" + std::to_string(j + 1), q);
  }
  for (int k = 0; k < 6; ++k) {
    Vector7d q = random_posture(rng);
    if (k < 2) q[1] = k == 0 ? 1e-3 : -1e-3;  // shoulder: z2 nearly along z0
    if (k == 2 || k == 3) q[3] = hi()[3] - 1e-3;  // elbow nearly stretched
    if (k >= 4) q[5] = 1e-3;  // wrist: z5 nearly along z7
    generators.emplace_back("near singular", q);
  }
  std::vector<std::pair<std::string, EndEffectorPose>> poses;
  for (const auto& [name, q] : generators) poses.emplace_back(name, end_effector_pose(kin, q));
  CubeConfig cube;
  cube.grid_points = 5;
  for (const int index : {0, 31, 62, 110}) {
    poses.emplace_back("cube point " + std::to_string(index),
                       EndEffectorPose{grid_point_W(cube, index), tool_orientation_W(cube.tool_yaw_rad)});
  }
  ASSERT_GE(poses.size(), 30u);
  int solutions = 0, grid_misses = 0;
  double worst_gap = -INFINITY;
  for (size_t p = 0; p < poses.size(); ++p) {
    const auto& [name, pose] = poses[p];
    const ManifoldMinima mm = manifold_minima(kin, sm, pose, tcp, mo);
    std::vector<std::pair<double, Vector7d>> found;
    std::vector<Vector7d> seeds;
    if (p < generators.size()) seeds.push_back(generators[p].second);
    for (int s = 0; s < 40; ++s) seeds.push_back(random_posture(rng));
    for (Vector7d q : seeds) {
      if (bounded_ik(pose, &q)) found.emplace_back(mrm(q), q);
    }
    solutions += static_cast<int>(found.size());
    if (found.empty()) {
      EXPECT_TRUE(mm.mrm_min.branch >= 0 || p >= generators.size()) << name << ": reachable but no minimum";
      continue;
    }
    ASSERT_GE(mm.mrm_min.branch, 0) << name << ": the numeric route reaches the pose, the intervals are empty";
    std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    double best_numeric = found.front().first;
    for (size_t k = 0; k < std::min<size_t>(4, found.size()); ++k) {
      Vector7d q = found[k].second;
      best_numeric = std::min(best_numeric, descend(pose, &q));
      EXPECT_TRUE(in_limits(q));
    }
    EXPECT_GE(best_numeric, mm.mrm_min.mrm_kg * (1.0 - 1e-6))
        << name << ": numeric " << best_numeric << " kg below the exact minimum " << mm.mrm_min.mrm_kg << " kg";
    worst_gap = std::max(worst_gap, (mm.mrm_min.mrm_kg - best_numeric) / best_numeric);
    const Vector6d e = pose_residual(mm.mrm_min.q, pose);
    EXPECT_LT(e.head<3>().norm(), 1e-9) << name;
    EXPECT_LT(e.tail<3>().norm(), 1e-9) << name;
    EXPECT_TRUE(in_limits(mm.mrm_min.q)) << name;
    double grid_min = INFINITY;
    for (const auto& c : sm.enumerate(pose)) grid_min = std::min(grid_min, mrm(c.q));
    if (grid_min > mm.mrm_min.mrm_kg * (1.0 + 1e-3)) ++grid_misses;
  }
  EXPECT_GT(solutions, 100);
  std::printf("%zu poses, %d numeric solutions; worst (exact - numeric) / numeric %.3g; the 72-sample grid "
              "alone is > 0.1 %% above the exact minimum at %d poses\n",
              poses.size(), solutions, worst_gap, grid_misses);
}

TEST_F(ManifoldMinimumTest, LocalMinimaAreMinimaOfTheirIntervalsAndHoldTheGlobalOne) {
  // the local minima the motion planner's database follows: without the force (its
  // quadrature skipped) the MRM minimum is the same; every listed minimum lies on its
  // interval and is no higher than its neighbours a hair away along q7; the global minimum
  // is one of them
  const CubeConfig cube;
  ManifoldMinimaOptions lo_opts = mo;
  lo_opts.force = false;
  lo_opts.local_minima = true;
  for (const int index : {0, 40, 364, 500, 728}) {
    const EndEffectorPose pose{grid_point_W(cube, index), tool_orientation_W(cube.tool_yaw_rad)};
    const ManifoldMinima full = manifold_minima(kin, sm, pose, tcp, mo);
    const ManifoldMinima m = manifold_minima(kin, sm, pose, tcp, lo_opts);
    if (full.mrm_min.branch < 0) continue;
    EXPECT_EQ(m.mrm_min.mrm_kg, full.mrm_min.mrm_kg) << index;
    EXPECT_EQ(m.force_min.branch, -1);
    ASSERT_EQ(m.mrm_local_minima.size(), m.mrm_local_minimum_interval.size());
    ASSERT_FALSE(m.mrm_local_minima.empty());
    bool has_global = false;
    const Eigen::Isometry3d T_WF = sm.flange_pose_W(pose);
    for (size_t i = 0; i < m.mrm_local_minima.size(); ++i) {
      const ManifoldPoint& p = m.mrm_local_minima[i];
      const SelfMotionInterval& iv = m.intervals[static_cast<size_t>(m.mrm_local_minimum_interval[i])];
      EXPECT_EQ(p.branch, iv.branch);
      EXPECT_GE(p.q[6], iv.q7_lo_rad - 1e-12);
      EXPECT_LE(p.q[6], iv.q7_hi_rad + 1e-12);
      EXPECT_GE(p.mrm_kg, m.mrm_min.mrm_kg * (1.0 - 1e-12));
      has_global = has_global || p.mrm_kg == m.mrm_min.mrm_kg;
      // Brent stops at 1e-7 rad in q7: a step of 1e-4 rad either way cannot go lower by more
      // than the value's round-off
      for (const double d : {-1e-4, 1e-4}) {
        Vector7d q;
        if (sm.branch_feasibility(T_WF, p.branch, p.q[6] + d, &q) < 0.0) continue;
        EXPECT_GE(mrm(q), p.mrm_kg * (1.0 - 1e-12)) << index << " minimum " << i << " step " << d;
      }
    }
    EXPECT_TRUE(has_global) << index;
  }
}

}  // namespace
}  // namespace mrms::workspace
