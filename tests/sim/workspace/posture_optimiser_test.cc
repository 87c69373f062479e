// Tests sim/workspace/posture_optimiser.h. The reference is independent of the gradient
// descent: a dense sampling of the self-motion by the closed-form IK.

#include "sim/workspace/posture_optimiser.h"

#include <gtest/gtest.h>

#include <cmath>

#include "src/robot/posture_metrics.h"

namespace mrms::workspace {
namespace {

Vector7d qmin() { return (Vector7d() << 1.81, -1.76, -0.75, -2.43, -2.35, 1.86, -2.27).finished(); }
Vector7d qmax() { return (Vector7d() << 1.06, -0.98, -0.78, -2.30, -2.08, 2.63, -1.70).finished(); }

class PostureOptimiserTest : public ::testing::Test {
 protected:
  Robot robot{RobotOptions{}};
  RobotKinematics kin{robot};
  PointOfInterest tcp = robot.point("tcp");
  PostureOptimiser opt{robot, tcp};
};

TEST_F(PostureOptimiserTest, FromQmaxLowersTheMrmAndHoldsThePose) {
  const OptimiserResult r = opt.from_posture(kin, qmax());
  EXPECT_EQ(r.status, OptimiserStatus::kConverged);
  EXPECT_DOUBLE_EQ(r.mrm_start_kg, posture_metrics(kin, qmax(), tcp).mrm_kg);
  // q_max is the paper's MRM-maximal posture: the descent must lower it clearly
  EXPECT_LT(r.mrm_kg, 0.9 * r.mrm_start_kg);
  EXPECT_LT(r.pose_error.position_m, 1e-8);
  EXPECT_LT(r.pose_error.rotation_rad, 1e-8);
  for (int i = 0; i < 7; ++i) {
    EXPECT_GE(r.q[i], robot.joints()[static_cast<size_t>(i)].lower);
    EXPECT_LE(r.q[i], robot.joints()[static_cast<size_t>(i)].upper);
  }
  // and it ends no higher than q_min, the paper's MRM-minimal posture of the same task
  EXPECT_LE(r.mrm_kg, posture_metrics(kin, qmin(), tcp).mrm_kg);
}

// The optimum is a local minimum along the self-motion: dense closed-form samples of the
// same manifold near it (same IK branch, q7 within 0.3 rad, inside the limits) are not
// lower. Tolerance 1e-6 kg: the descent stops when a step gains < 1e-10 kg, and the
// samples are exact, so only the final step's residual slope remains.
TEST_F(PostureOptimiserTest, OptimumIsALocalMinimumOfTheSampledManifold) {
  const PandaSelfMotion sm(robot);
  const OptimiserResult r = opt.from_posture(kin, qmax());
  const EndEffectorPose pose = end_effector_pose(kin, qmax());
  int compared = 0;
  for (int k = -300; k <= 300; ++k) {
    const double q7 = r.q[6] + 0.001 * k;
    for (const auto& c : sm.solve_at_q7(pose, q7)) {
      if ((c.q - r.q).cwiseAbs().maxCoeff() > 0.3) continue;  // another branch or far away
      EXPECT_GE(posture_metrics(kin, c.q, tcp).mrm_kg, r.mrm_kg - 1e-6) << "q7 = " << q7;
      ++compared;
    }
  }
  EXPECT_GT(compared, 10);
}

TEST_F(PostureOptimiserTest, ForPoseIsNoWorseThanTheBestSample) {
  const PandaSelfMotion sm(robot);
  const EndEffectorPose pose = end_effector_pose(kin, qmin());
  double best = INFINITY;
  for (const auto& c : sm.enumerate(pose)) best = std::min(best, posture_metrics(kin, c.q, tcp).mrm_kg);
  const OptimiserResult r = opt.for_pose(kin, sm, pose, nullptr);
  ASSERT_NE(r.status, OptimiserStatus::kLostPose);
  EXPECT_LE(r.mrm_kg, best);
  EXPECT_LT(r.pose_error.position_m, 1e-8);
  // a database seed from a nearby point (2 cm away) is moved onto the pose and used
  MinimaEntry e;
  e.p_tcp_W = pose.p_tcp_W + Eigen::Vector3d(0.02, 0, 0);
  e.R_WF = pose.R_WF;
  e.q = qmin();
  const std::vector<MinimaEntry> db{e};
  const OptimiserResult rd = opt.for_pose(kin, sm, pose, &db);
  EXPECT_LE(rd.mrm_kg, r.mrm_kg + 1e-9);
}

TEST_F(PostureOptimiserTest, ManipulabilityTermChangesTheObjective) {
  PostureOptimiserOptions o;
  o.manipulability_weight = 1.0;
  const PostureOptimiser with_term(robot, tcp, o);
  const OptimiserResult r = with_term.from_posture(kin, qmax());
  const PostureMetrics start = posture_metrics(kin, qmax(), tcp), end = posture_metrics(kin, r.q, tcp);
  EXPECT_DOUBLE_EQ(r.objective_start, start.mrm_kg - start.coupled_manipulability);
  EXPECT_LT(r.objective, r.objective_start);
  EXPECT_DOUBLE_EQ(r.objective, end.mrm_kg - end.coupled_manipulability);
}

TEST_F(PostureOptimiserTest, StrongManipulabilityTermMovesTheOptimum) {
  // against the MRM-only descent from the same start, a weight that makes the term
  // dominate (coupled manipulability ~0.4 here, x 100 against an MRM of ~2.5 kg) ends
  // elsewhere on the self-motion, trading MRM for manipulability. (At weight 1 the descent
  // from q_max ends where the MRM-only one does.)
  PostureOptimiserOptions o;
  o.manipulability_weight = 100.0;
  const OptimiserResult r = PostureOptimiser(robot, tcp, o).from_posture(kin, qmax());
  const OptimiserResult mrm_only = opt.from_posture(kin, qmax());
  const PostureMetrics end = posture_metrics(kin, r.q, tcp), at_mrm_only = posture_metrics(kin, mrm_only.q, tcp);
  EXPECT_GT((r.q - mrm_only.q).cwiseAbs().maxCoeff(), 0.1);
  EXPECT_GT(end.mrm_kg, at_mrm_only.mrm_kg);
  EXPECT_GT(end.coupled_manipulability, at_mrm_only.coupled_manipulability);
  EXPECT_LT(r.objective, at_mrm_only.mrm_kg - o.manipulability_weight * at_mrm_only.coupled_manipulability);
  EXPECT_LT(r.pose_error.position_m, 1e-8);  // still the same task pose
}

}  // namespace
}  // namespace mrms::workspace
