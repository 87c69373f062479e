// Tests sim/motion/redundancy.h, database_attractor.h, speed_scaling.h and motion_planner.h
// by routes that do not share the planner's code: the joint paths against the Panda's
// modified-DH forward kinematics (not MuJoCo's), the database's minima against the cube
// sweep's exact manifold minimiser, every constraint recomputed at every sample from the
// robot's Jacobian and the ISO/TS 15066 table, and two analytic time scalings on a joint-1
// rotation (a constant speed limit: the trapezoid; a binding joint velocity: the joint's
// traversal time).

#include "sim/motion/motion_planner.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <fstream>
#include <string>

#include "sim/motion/database_attractor.h"
#include "sim/workspace/manifold_minimum.h"
#include "src/common/errors.h"
#include "src/metrics/collision_force.h"
#include "src/metrics/reflected_mass.h"
#include "src/robot/panda_inverse_kinematics.h"
#include "src/robot/posture_metrics.h"
#include "tests/support/tool_run.h"

namespace mrms::motion {
namespace {

const std::string kTasks = std::string(MRMS_SOURCE_DIR) + "/experiments/motions/";
const std::string kLimits = kTasks + "panda_limits.yaml";

const Robot& panda() {
  static const Robot robot{RobotOptions{}};
  return robot;
}

// a shipped task with fewer samples (the tests' cost; the methods are the same)
MotionTask shipped(const std::string& name, int samples = 300) {
  MotionTask t = load_motion_task(kTasks + name + ".yaml");
  t.samples = samples;
  return t;
}

MotionTask task_of(const std::string& waypoints, const std::string& extra = "") {
  return parse_motion_task("limits: " + kLimits + "\nwaypoints:\n" + waypoints + extra, "task.yaml");
}

TEST(MotionPlannerTest, JointPathsHoldThePoseOnOneBranchInsideTheLimits) {
  const MotionTask t = shipped("pick_and_place");
  const MotionPlan plan = plan_motion(panda(), t);
  const PandaDh dh;
  const JointLimits& l = t.limits;
  for (const StrategyPlan& sp : plan.strategies) {
    SCOPED_TRACE(to_string(sp.strategy));
    ASSERT_TRUE(sp.ok()) << sp.failure();
    const ResolvedPath& r = sp.resolved;
    int branch = -1;
    for (Eigen::Index k = 0; k < r.q.cols(); ++k) {
      const Vector7d q = r.q.col(k);
      // the pose by the DH table of Gaz et al. (an independent route to MuJoCo's tree)
      const Eigen::Isometry3d T = panda_flange_pose_W(dh, q);
      const PathPoint pt = plan.path.at(r.s[static_cast<size_t>(k)]);
      const Eigen::Vector3d p_tcp = T * Eigen::Vector3d(0.0, 0.0, 0.1034);
      ASSERT_LT((p_tcp - pt.p_W).norm(), 1e-9) << "sample " << k;
      ASSERT_LT(Eigen::AngleAxisd(T.linear().transpose() * pt.R_WF).angle(), 1e-9) << "sample " << k;
      for (int i = 0; i < 7; ++i) ASSERT_TRUE(q[i] >= l.lower_rad[i] && q[i] <= l.upper_rad[i]) << "joint " << i;
      // continuous: the shipped tasks' joint rates stay below 10 rad per metre of path; a jump
      // between branches would move a joint ~pi in one sample (~1000 rad/m here)
      if (k > 0) {
        const double ds = r.s[static_cast<size_t>(k)] - r.s[static_cast<size_t>(k) - 1];
        ASSERT_LT((r.q.col(k) - r.q.col(k - 1)).cwiseAbs().maxCoeff() / ds, 20.0) << "sample " << k;
      }
      // the closed-form IK branch the posture is on: it changes only where two branches meet
      // (q2 through 0, where the shoulder's two Z-Y-Z solutions swap labels, or a double root
      // where the old branch's solution is still the posture): never a jump between branches
      const PandaIkBranches br = panda_ik_branches(dh, T, q[6]);
      int here = -1;
      for (int b = 0; b < 8 && here < 0; ++b)
        if (br.exists(b) && (br.q[static_cast<size_t>(b)] - q).cwiseAbs().maxCoeff() < 1e-7) here = b;
      ASSERT_GE(here, 0) << "sample " << k;
      if (branch >= 0 && here != branch) {
        const bool shoulder = r.q(1, k) * r.q(1, k - 1) <= 0.0;
        // a double root: the two branches' solutions are one sample step apart here or at the
        // sample before (roots separate as the square root of the distance to the merge)
        double apart = std::numeric_limits<double>::infinity();
        for (const Eigen::Index j : {k - 1, k}) {
          const Vector7d qj = r.q.col(j);
          const PandaIkBranches bj = panda_ik_branches(dh, panda_flange_pose_W(dh, qj), qj[6]);
          if (bj.exists(branch) && bj.exists(here))
            apart = std::min(apart, (bj.q[static_cast<size_t>(branch)] - bj.q[static_cast<size_t>(here)]).cwiseAbs().maxCoeff());
        }
        EXPECT_TRUE(shoulder || apart < 0.05) << "branch " << branch << " -> " << here << " at sample " << k
                                              << " (solutions " << apart << " rad apart)";
      }
      branch = here;
    }
  }
}

TEST(MotionPlannerTest, MrmStrategiesLowerTheMrmWhereTheDatabaseApplies) {
  for (const char* name : {"pick_and_place", "straight_pass", "vertical_lift"}) {
    SCOPED_TRACE(name);
    const MotionPlan plan = plan_motion(panda(), shipped(name));
    const StrategyPlan *b = plan.find(Strategy::kBaseline), *l = plan.find(Strategy::kLocal),
                       *d = plan.find(Strategy::kDatabase);
    ASSERT_TRUE(b->ok() && l->ok() && d->ok());
    EXPECT_LE(d->mean_mrm_kg, b->mean_mrm_kg);
    EXPECT_LE(l->mean_mrm_kg, b->mean_mrm_kg);
    // no posture can be below the exact minimum of the manifold at its pose (the cube sweep's
    // minimiser), and the database strategy stays within 2 % of it on average
    RobotKinematics kin(panda());
    const PandaSelfMotion sm(panda());
    const workspace::ManifoldMinimaOptions mo;
    double robot_sum = 0.0, exact_sum = 0.0;
    const TimedMotion& tm = d->timed;
    for (size_t k = 0; k < tm.s_m.size(); k += 30) {
      const PathPoint pt = plan.path.at(tm.s_m[k]);
      EndEffectorPose pose;
      pose.p_tcp_W = pt.p_W;
      pose.R_WF = pt.R_WF;
      const double exact = workspace::manifold_minima(kin, sm, pose, panda().point("tcp"), mo).mrm_min.mrm_kg;
      for (const StrategyPlan* sp : {b, l, d})
        EXPECT_GE(sp->timed.points.front().mrm_kg[k], exact * (1.0 - 1e-9)) << to_string(sp->strategy) << " sample " << k;
      robot_sum += tm.points.front().mrm_kg[k];
      exact_sum += exact;
    }
    // the followed minimum is the robot's component's (or within the 2 % switch fraction of
    // its lowest), and the attraction lags a moving minimum: within 5 % of the exact mean
    EXPECT_LT(robot_sum / exact_sum, 1.05);
  }
}

TEST(MotionPlannerTest, DatabaseKnotsAreTheExactManifoldMinima) {
  // The knots come from the cube sweep's minimiser (manifold_minimum.h, the MRM alone, every
  // local minimum listed); checked here by routes it does not use: its minimum is the full
  // minimiser's (force evaluated), no posture of a dense brute-force q7 scan of every IK
  // branch is lower, and every listed minimum holds the pose by the DH forward kinematics.
  const MotionTask t = shipped("vertical_lift");
  const MotionPlan plan = plan_motion(panda(), t, PlanOptions{{Strategy::kBaseline}, std::nullopt, std::nullopt});
  ResolutionSetup su;
  su.robot = &panda();
  su.path = &plan.path;
  su.grid = plan.grid;
  su.tcp = panda().point("tcp");
  su.primary = su.tcp;
  su.lower_rad = t.limits.lower_rad;
  su.upper_rad = t.limits.upper_rad;
  su.options = t.redundancy;
  RobotKinematics kin(panda());
  const PandaSelfMotion sm(panda());
  const DatabaseAttractor att(kin, sm, su);
  ASSERT_EQ(att.knots().size(), 11u);  // 0.4 m at the default 0.04 m
  workspace::ManifoldMinimaOptions mo;
  constexpr int kScan = 4000;  // q7 step 1.5 mrad over [-2.8973, 2.8973]
  for (size_t j = 0; j < att.knots().size(); j += 5) {
    const AttractorKnot& k = att.knots()[j];
    const workspace::ManifoldMinima exact = workspace::manifold_minima(kin, sm, k.pose, su.primary, mo);
    ASSERT_GE(exact.mrm_min.branch, 0);
    EXPECT_EQ(k.global_min.mrm_kg, exact.mrm_min.mrm_kg) << "knot " << j;
    const Eigen::Isometry3d T_WF = sm.flange_pose_W(k.pose);
    double scan_min = std::numeric_limits<double>::infinity();
    for (int b = 0; b < 8; ++b)
      for (int i = 0; i <= kScan; ++i) {
        const double q7 = t.limits.lower_rad[6] + (t.limits.upper_rad[6] - t.limits.lower_rad[6]) * i / kScan;
        Vector7d q;
        if (sm.branch_feasibility(T_WF, b, q7, &q) < 0.0) continue;
        const PostureMetrics pm = posture_metrics(kin, q, su.primary);
        if (pm.status != MetricsStatus::kSingular) scan_min = std::min(scan_min, pm.mrm_kg);
      }
    ASSERT_TRUE(std::isfinite(scan_min)) << "knot " << j;
    EXPECT_LE(k.global_min.mrm_kg, scan_min * (1.0 + 1e-12)) << "knot " << j;
    ASSERT_FALSE(k.minima.empty());
    for (const workspace::ManifoldPoint& p : k.minima) {
      const Eigen::Isometry3d T = panda_flange_pose_W(sm.dh(), p.q);
      EXPECT_LT((T * Eigen::Vector3d(0, 0, 0.1034) - k.pose.p_tcp_W).norm(), 1e-9);
      EXPECT_GE(p.mrm_kg, exact.mrm_min.mrm_kg * (1.0 - 1e-12));
    }
  }
}

TEST(MotionPlannerTest, TimeScalingKeepsEveryConstraintAtEverySample) {
  RobotKinematics kin(panda());
  Matrix3Xd J_v, J_w;
  for (const char* name : {"pick_and_place", "straight_pass", "vertical_lift"}) {
    MotionTask t = shipped(name);
    t.human_speed_mps = 0.1;  // exercise the relative speed too
    const MotionPlan plan = plan_motion(panda(), t);
    const JointLimits& l = t.limits;
    for (const StrategyPlan& sp : plan.strategies) {
      SCOPED_TRACE(std::string(name) + " " + to_string(sp.strategy));
      ASSERT_TRUE(sp.ok()) << sp.failure();
      const TimedMotion& tm = sp.timed;
      const size_t n = tm.t_s.size();
      for (size_t k = 0; k < n; ++k) {
        const Eigen::Index c = static_cast<Eigen::Index>(k);
        // joint velocities; joint accelerations with the constant path acceleration of the
        // step before and of the step after the sample (what the time law commands there)
        for (int j = 0; j < 7; ++j) ASSERT_LE(std::abs(tm.qd(j, c)), l.velocity_rad_s[j] * (1.0 + 1e-9)) << k;
        for (const int side : {-1, 1}) {
          if ((side < 0 && k == 0) || (side > 0 && k + 1 == n)) continue;
          const size_t a = side < 0 ? k - 1 : k;
          if (tm.s_m[a + 1] == tm.s_m[a]) continue;
          const double u = (tm.sd[a + 1] * tm.sd[a + 1] - tm.sd[a] * tm.sd[a]) / (2.0 * (tm.s_m[a + 1] - tm.s_m[a]));
          const Eigen::VectorXd qdd = tm.dq_ds.col(c) * u + tm.d2q_ds2.col(c) * tm.sd[k] * tm.sd[k];
          for (int j = 0; j < 7; ++j) ASSERT_LE(std::abs(qdd[j]), l.acceleration_rad_s2[j] * (1.0 + 1e-6)) << k << " joint " << j;
        }
        // the TCP's speed from MuJoCo's Jacobian and the joint velocities, its limit from the
        // ISO/TS 15066 table with m_u along that velocity, the human's speed added
        const Eigen::VectorXd q = tm.q.col(c);
        const PostureMetrics pm = posture_metrics(kin, q, panda().point("tcp"));
        kin.point_jacobian(panda().point("tcp"), &J_v, &J_w);
        const Eigen::Vector3d v = J_v * tm.qd.col(c);
        if (v.norm() < 1e-6) continue;
        const double m_u = reflected_mass(pm.Lambda_v_inv, v.normalized());
        for (const BodyRegion* r : plan.limits.regions) {
          const double limit = *transient_speed_limit_mps(*r, m_u);
          ASSERT_LE(v.norm() + t.human_speed_mps, kSpeedLimitFraction * limit * (1.0 + 1e-9) + 1e-12)
              << "sample " << k << " region " << r->key;
        }
      }
    }
  }
}

// A joint-1 rotation of a fixed arm: the path q(s) = q0 + s e_1 over s in [0, L] [rad]. The
// arm turns rigidly about z0, so the TCP's speed per unit s, its direction relative to the
// arm and m_u along it are the same at every s: a constant speed limit.
ResolvedPath joint1_rotation(const Eigen::VectorXd& q0, double L, int steps) {
  ResolvedPath r;
  r.complete = true;
  r.q.resize(7, steps + 1);
  for (int i = 0; i <= steps; ++i) {
    r.s.push_back(L * i / steps);
    r.q.col(i) = q0;
    r.q(0, i) += r.s.back();
  }
  StretchDerivatives d;
  d.begin = 0;
  d.end = steps;
  d.dq_ds = Eigen::MatrixXd::Zero(7, steps + 1);
  d.dq_ds.row(0).setOnes();
  d.d2q_ds2 = Eigen::MatrixXd::Zero(7, steps + 1);
  r.stretches.push_back(d);
  r.q_start = q0;
  return r;
}

TEST(MotionPlannerTest, ConstantSpeedLimitWithAccelerationLimitGivesTheTrapezoid) {
  const MotionTask t = shipped("straight_pass");
  const TcpPath path(t);
  Eigen::VectorXd q0(7);
  q0 << 0.0, 0.2, 0.0, -1.8, 0.0, 2.0, 0.785;
  const double L = 1.0;  // rad of joint 1
  const ResolvedPath r = joint1_rotation(q0, L, 4000);
  SpeedLimitSettings set;
  set.points = {panda().point("tcp")};
  set.regions = {&iso15066_body_region("lower_leg")};
  set.mass = MassMode::kDirectional;
  set.velocity_rad_s = t.limits.velocity_rad_s;
  set.acceleration_rad_s2 = t.limits.acceleration_rad_s2;
  RobotKinematics kin(panda());
  const TimedMotion tm = scale_speed(kin, r, path, set);
  ASSERT_TRUE(tm.feasible) << tm.message;
  // the closed form: the TCP circles z0 at radius rho, |dp/ds| = rho; along the tangent m_u
  const PostureMetrics pm = posture_metrics(kin, q0, panda().point("tcp"));
  const Eigen::Vector3d p = pm.p_W;
  const double rho = std::hypot(p.x(), p.y());
  const Eigen::Vector3d tangent = Eigen::Vector3d(-p.y(), p.x(), 0.0).normalized();
  const double v_tcp = kSpeedLimitFraction * *transient_speed_limit_mps(*set.regions[0], reflected_mass(pm.Lambda_v_inv, tangent));
  const double v_s = v_tcp / rho, a_s = t.limits.acceleration_rad_s2[0];  // joint 1: sddot = qdd_1
  ASSERT_LT(v_s, t.limits.velocity_rad_s[0]);  // the speed limit binds, not joint 1's velocity
  ASSERT_LT(v_s * v_s / a_s, L);               // a trapezoid, not a triangle
  // the collocation's step (0.25 mrad) holds the switch points to within one step: the time
  // errs by less than d / v_s
  EXPECT_NEAR(tm.cycle_time_s(), L / v_s + v_s / a_s, 2.5e-4 / v_s);
  EXPECT_NEAR(tm.points[0].speed_mps[2000], v_tcp, 1e-9);
  EXPECT_EQ(binding_label(tm.binding[2000], set, panda(), {"tcp"}), "speed tcp (Lower legs)");
  EXPECT_EQ(binding_label(tm.binding[20], set, panda(), {"tcp"}), "joint acceleration panda_joint1");
}

TEST(MotionPlannerTest, BindingJointVelocityGivesTheJointsTraversalTime) {
  const MotionTask t = shipped("straight_pass");
  const TcpPath path(t);
  Eigen::VectorXd q0(7);
  q0 << -1.0, 0.2, 0.0, -1.8, 0.0, 2.0, 0.785;
  const double L = 2.0;  // rad of joint 1
  const ResolvedPath r = joint1_rotation(q0, L, 4000);
  SpeedLimitSettings set;  // no body region: the joints' limits alone
  set.points = {panda().point("tcp")};
  set.velocity_rad_s = t.limits.velocity_rad_s;
  set.acceleration_rad_s2 = t.limits.acceleration_rad_s2;
  RobotKinematics kin(panda());
  const TimedMotion tm = scale_speed(kin, r, path, set);
  ASSERT_TRUE(tm.feasible) << tm.message;
  const double qd = t.limits.velocity_rad_s[0], qdd = t.limits.acceleration_rad_s2[0];
  EXPECT_NEAR(tm.cycle_time_s(), L / qd + qd / qdd, 5e-4 / qd);
  // at the limit to the elimination's round-off allowance (1e-12 of sdot^2: 5e-13 of qd)
  EXPECT_NEAR(tm.qd(0, 2000), qd, 1e-12 * qd);
  EXPECT_EQ(binding_label(tm.binding[2000], set, panda(), {"tcp"}), "joint velocity panda_joint1");
}

TEST(MotionPlannerTest, BadTasksAreRefusedBeforePlanning) {
  const std::string start = "  - {position_m: [0.4, 0.0, 0.3], tool_down_yaw_rad: 0.7853981633974483}\n";
  const std::pair<std::string, std::string> cases[] = {
      {start + "  - {position_m: [1.5, 0.0, 0.3]}\n", "waypoints[1] (1.5, 0, 0.3) m: unreachable"},
      {start + "  - {position_m: [0.05, 0.0, 0.1]}\n", "outside the joint limits on every IK branch"},
      // the workspace's edge at z = 0.226 m (x = 0.79988 m): the arm stretched, every posture singular
      {start + "  - {position_m: [0.79988, 0.0, 0.226]}\n", "a path through a singularity"},
  };
  for (const auto& [wps, expected] : cases) {
    try {
      plan_motion(panda(), task_of(wps));
      ADD_FAILURE() << expected;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  }
  const MotionTask ok = task_of(start + "  - {position_m: [0.5, 0.0, 0.3]}\n");
  MotionTask t = ok;
  t.points = {"tcp", "panda_link99"};
  EXPECT_THROW(plan_motion(panda(), t), InputError);
  t = ok;
  t.limits.joints[3] = "elbow";
  EXPECT_THROW(plan_motion(panda(), t), InputError);
  t = ok;
  t.limits.velocity_rad_s[0] = 3.0;  // above the URDF's 2.175 rad/s
  EXPECT_THROW(plan_motion(panda(), t), InputError);
  t = ok;
  t.start_posture = kPandaReadyPosture;  // not at the first waypoint
  EXPECT_THROW(plan_motion(panda(), t), InputError);
  PlanOptions po;
  po.regions = "face";
  EXPECT_THROW(plan_motion(panda(), ok, po), InputError);
}

TEST(MotionPlannerTest, StopsWhereThePathForcesAJointLimit) {
  // a 6 rad turn of the tool about its axis (three waypoints, 3 rad apart) exceeds joint 7's
  // 5.79 rad range: every waypoint is reachable, the continuous path is not
  const MotionTask t = task_of(
      "  - {position_m: [0.45, 0.0, 0.3], tool_down_yaw_rad: -2.8}\n  - {position_m: [0.5, 0.0, 0.3], tool_down_yaw_rad: 0.2}\n"
      "  - {position_m: [0.55, 0.0, 0.3], tool_down_yaw_rad: 3.2}\n",
      "samples: 300\n");
  const MotionPlan plan = plan_motion(panda(), t, PlanOptions{{Strategy::kBaseline, Strategy::kLocal}, std::nullopt, std::nullopt});
  for (const StrategyPlan& sp : plan.strategies) {
    EXPECT_FALSE(sp.ok()) << to_string(sp.strategy);
    EXPECT_FALSE(sp.resolved.complete);
    EXPECT_NE(sp.resolved.stop_message.find("limit"), std::string::npos) << sp.resolved.stop_message;
    EXPECT_NE(sp.resolved.stop_message.find("between waypoints"), std::string::npos);
  }
}

TEST(MotionPlannerTest, AnotherSevenJointRobotGetsTheNumericalRoute) {
  // the Panda with its forearm 2 cm longer: the closed-form IK does not reproduce it, so
  // baseline and local run by numerical continuation from the task's start posture, and the
  // database strategy is not run (it needs the closed-form self-motion)
  const std::string urdf = std::string(MRMS_SOURCE_DIR) + "/models/panda/panda.urdf";
  std::string text = mrms::testing::read_file(urdf);
  const std::string joint5 = "<joint name=\"panda_joint5\" type=\"revolute\">";
  const size_t at = text.find("xyz=\"-0.0825 0.384 0\"", text.find(joint5));
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("xyz=\"-0.0825 0.384 0\"").size(), "xyz=\"-0.0825 0.404 0\"");
  const std::filesystem::path dir = mrms::testing::fresh_created_temp_dir("motion_other_robot");
  std::ofstream(dir / "arm.urdf") << text;
  RobotOptions o;
  o.urdf_path = (dir / "arm.urdf").string();
  o.flange_link = "panda_link8";  // another robot: its flange and TCP named (no Panda default)
  o.tcp_offset_F = Eigen::Vector3d(0.0, 0.0, 0.1034);
  const Robot arm(o);
  // a start posture and its pose as the first waypoint
  Eigen::VectorXd q0 = kPandaReadyPosture;
  RobotKinematics kin(arm);
  const EndEffectorPose pose = end_effector_pose(kin, q0);
  MotionTask t = task_of("  - {position_m: [" + std::to_string(pose.p_tcp_W.x()) + ", " + std::to_string(pose.p_tcp_W.y()) +
                             ", " + std::to_string(pose.p_tcp_W.z()) + "], tool_down_yaw_rad: 0}\n  - {position_m: [0.4, 0.1, 0.4]}\n",
                         "samples: 200\n");
  t.waypoints[0].p_tcp_W = pose.p_tcp_W;
  t.waypoints[0].R_WF = t.waypoints[1].R_WF = pose.R_WF;
  t.start_posture = q0;
  const MotionPlan plan = plan_motion(arm, t);
  EXPECT_FALSE(plan.panda);
  EXPECT_TRUE(plan.find(Strategy::kBaseline)->ok()) << plan.find(Strategy::kBaseline)->failure();
  EXPECT_TRUE(plan.find(Strategy::kLocal)->ok()) << plan.find(Strategy::kLocal)->failure();
  EXPECT_FALSE(plan.find(Strategy::kDatabase)->run);
  EXPECT_NE(plan.find(Strategy::kDatabase)->not_run.find("closed-form"), std::string::npos);
  t.start_posture.reset();
  EXPECT_THROW(plan_motion(arm, t), InputError);  // no closed form: the start must be given
}

}  // namespace
}  // namespace mrms::motion
