#include "sim/motion/motion_planner.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "sim/motion/database_attractor.h"
#include "sim/workspace/cube_config.h"
#include "sim/workspace/posture_optimiser.h"
#include "src/common/errors.h"
#include "src/robot/panda_inverse_kinematics.h"
#include "src/robot/self_motion.h"
#include "src/common/number_format.h"

namespace mrms::motion {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

std::string wp(int k) { return "waypoints[" + std::to_string(k) + "]"; }


std::string position_text(const Eigen::Vector3d& p) {
  return "(" + significant(p.x(), 4) + ", " + significant(p.y(), 4) + ", " + significant(p.z(), 4) + ") m";
}

// the limits against the robot: same joints, none wider than the robot file's
void check_limits(const Robot& robot, const JointLimits& l, const std::string& source) {
  const std::string where = (l.file.empty() ? source + ": limits" : l.file);
  const auto& joints = robot.joints();
  if (l.joints.size() != joints.size())
    throw InputError(where + ": joints: the robot has " + std::to_string(joints.size()) + " joints, the limits name " +
                     std::to_string(l.joints.size()));
  for (size_t i = 0; i < joints.size(); ++i) {
    const JointInfo& j = joints[i];
    const std::string key = where + ": ";
    if (l.joints[i] != j.name)
      throw InputError(key + "joints[" + std::to_string(i) + "]: expected the robot's joint '" + j.name + "', got '" +
                       l.joints[i] + "' (the limits list the robot's joints in its order)");
    const Eigen::Index k = static_cast<Eigen::Index>(i);
    if (j.limited && (l.lower_rad[k] < j.lower - 1e-12 || l.upper_rad[k] > j.upper + 1e-12))
      throw InputError(key + "position_rad: " + j.name + " [" + significant(l.lower_rad[k], 4) + ", " + significant(l.upper_rad[k], 4) +
                       "] is wider than the robot file's [" + significant(j.lower, 4) + ", " + significant(j.upper, 4) + "]");
    if (j.velocity_limit > 0.0 && l.velocity_rad_s[k] > j.velocity_limit * (1.0 + 1e-12))
      throw InputError(key + "velocity_rad_s: " + j.name + " " + significant(l.velocity_rad_s[k], 4) +
                       " rad/s exceeds the robot file's limit " + significant(j.velocity_limit, 4) + " rad/s");
  }
}

EndEffectorPose pose_at(const TcpPath& path, double s) {
  const PathPoint pt = path.at(s);
  EndEffectorPose pose;
  pose.p_tcp_W = pt.p_W;
  pose.R_WF = pt.R_WF;
  return pose;
}

// the manifold's postures at a path pose (tool-axis tasks: over the tool's yaw about its axis)
std::vector<Vector7d> manifold_postures(const PandaSelfMotion& sm, const TcpPath& path, double s) {
  std::vector<Vector7d> out;
  const PathPoint pt = path.at(s);
  const int yaws = path.orientation() == OrientationMode::kFixed ? 1 : 24;
  for (int y = 0; y < yaws; ++y) {
    EndEffectorPose pose;
    pose.p_tcp_W = pt.p_W;
    pose.R_WF = Eigen::AngleAxisd(2.0 * M_PI * y / yaws, pt.tool_axis_W).toRotationMatrix() * pt.R_WF;
    for (const SelfMotionConfiguration& c : sm.sample_intervals(pose)) out.push_back(c.q);
  }
  return out;
}

// a waypoint without an in-limit posture: unreachable, or reachable only outside the limits
void check_waypoint(const PandaSelfMotion& sm, const TcpPath& path, const MotionTask& t, int k) {
  const double s = path.waypoint_s(k);
  if (!manifold_postures(sm, path, s).empty()) return;
  const PathPoint pt = path.at(s);
  EndEffectorPose pose;
  pose.p_tcp_W = pt.p_W;
  pose.R_WF = pt.R_WF;
  bool any_branch = false;
  for (int i = 0; i < 721 && !any_branch; ++i) {
    const double q7 = -M_PI + 2.0 * M_PI * i / 720.0;
    const PandaIkBranches b = panda_ik_branches(sm.dh(), sm.flange_pose_W(pose), q7);
    for (int br = 0; br < 8; ++br) any_branch = any_branch || b.exists(br);
  }
  throw InputError(t.source + ": " + wp(k) + " " + position_text(t.waypoints[static_cast<size_t>(k)].p_tcp_W) + ": " +
                   (any_branch ? "outside the joint limits on every IK branch (the pose is reachable only with some "
                                 "joint beyond its limit)"
                               : "unreachable (no inverse kinematics solution at any q7: beyond the arm's reach or "
                                 "with an orientation it cannot take there)"));
}

// nearest to the ready posture among the manifold's postures at the start
Eigen::VectorXd nearest_to_ready(const PandaSelfMotion& sm, const TcpPath& path) {
  Eigen::VectorXd best;
  double best_d = kInf;
  for (const Vector7d& q : manifold_postures(sm, path, 0.0)) {
    const double d = (q - kPandaReadyPosture).norm();
    if (d < best_d) best_d = d, best = q;
  }
  return best;
}

double path_mean(const std::vector<double>& s, const std::vector<double>& v) {
  double sum = 0.0;
  for (size_t i = 0; i + 1 < s.size(); ++i) sum += 0.5 * (v[i] + v[i + 1]) * (s[i + 1] - s[i]);
  return sum / (s.back() - s.front());
}

void summarise(StrategyPlan* sp) {
  const TimedMotion& tm = sp->timed;
  const PointTrack& p0 = tm.points.front();
  sp->mean_mrm_kg = path_mean(tm.s_m, p0.mrm_kg);
  sp->max_mrm_kg = *std::max_element(p0.mrm_kg.begin(), p0.mrm_kg.end());
  std::vector<double> mass = p0.mass_kg;
  // where the point rests (NaN: no direction of motion) the average takes the neighbours'
  for (size_t i = 0; i < mass.size(); ++i)
    if (std::isnan(mass[i])) mass[i] = i > 0 ? mass[i - 1] : (i + 1 < mass.size() ? mass[i + 1] : 0.0);
  for (size_t i = mass.size(); i-- > 0;)
    if (std::isnan(mass[i])) mass[i] = i + 1 < mass.size() ? mass[i + 1] : 0.0;
  sp->mean_mass_kg = path_mean(tm.s_m, mass);
  for (size_t pi = 0; pi < tm.points.size(); ++pi) {
    const PointTrack& pt = tm.points[pi];
    for (size_t i = 0; i < pt.speed_mps.size(); ++i) {
      if (!std::isfinite(pt.limit_mps[i])) continue;
      const double margin = pt.limit_mps[i] - pt.speed_mps[i];
      if (margin < sp->worst.margin_mps) {
        sp->worst.margin_mps = margin;
        sp->worst.ratio = pt.speed_mps[i] / pt.limit_mps[i];
        sp->worst.sample = static_cast<int>(i);
        sp->worst.point = static_cast<int>(pi);
        sp->worst.s_m = tm.s_m[i];
        sp->worst.t_s = tm.t_s[i];
        int strictest = 0;
        for (size_t r = 1; r < pt.region_limit_mps.size(); ++r)
          if (pt.region_limit_mps[r][i] < pt.region_limit_mps[static_cast<size_t>(strictest)][i]) strictest = static_cast<int>(r);
        sp->worst.region = strictest;
      }
    }
  }
}

}  // namespace

std::string StrategyPlan::failure() const {
  if (!run) return "not run: " + not_run;
  if (!resolved.complete) return "stopped: " + resolved.stop_message;
  if (!timed.feasible) return "no time scaling: " + timed.message;
  return "";
}

const StrategyPlan* MotionPlan::find(Strategy s) const {
  for (const StrategyPlan& p : strategies)
    if (p.strategy == s) return &p;
  return nullptr;
}

PlanContext prepare_plan(const Robot& robot, const MotionTask& task_in, const PlanOptions& options) {
  MotionTask task = task_in;
  if (options.regions) {
    task.regions = parse_region_set(*options.regions, "--region");
    task.regions_spec = *options.regions;
  }
  if (options.mass) task.mass = *options.mass;
  PlanContext ctx{MotionPlan{task, TcpPath(task), PathGrid{}, SpeedLimitSettings{}, {}, false, {}}, {}, {}, nullptr};
  MotionPlan& plan = ctx.plan;
  plan.grid = make_path_grid(plan.path, task.samples);

  // ---- checks before planning ----
  check_limits(robot, task.limits, task.source);
  const int n = robot.dof();
  ResolutionSetup& su = ctx.setup;
  su.robot = &robot;
  su.path = &plan.path;  // for the checks below; plan_strategy sets it again
  su.grid = plan.grid;
  su.tcp = robot.point("tcp");
  su.lower_rad = task.limits.lower_rad;
  su.upper_rad = task.limits.upper_rad;
  su.options = task.redundancy;
  for (const std::string& spec : task.points) {
    try {
      plan.limits.points.push_back(robot.point(spec));
    } catch (const InputError& e) {
      throw InputError(task.source + ": points: " + e.what());
    }
    plan.point_labels.push_back(spec);
  }
  su.primary = plan.limits.points.front();
  plan.limits.regions = task.regions;
  plan.limits.mass = task.mass;
  plan.limits.human_speed_mps = task.human_speed_mps;
  plan.limits.velocity_rad_s = task.limits.velocity_rad_s;
  plan.limits.acceleration_rad_s2 = task.limits.acceleration_rad_s2;

  if (n == 7) {
    try {
      ctx.self_motion = std::make_shared<const PandaSelfMotion>(robot);
    } catch (const InputError&) {
      ctx.self_motion.reset();  // not the Panda's kinematics: numerical continuation only
    }
  }
  const PandaSelfMotion* sm = ctx.self_motion.get();
  plan.panda = sm != nullptr;
  RobotKinematics kin(robot);
  if (sm) {
    for (int k = 0; k < plan.path.waypoints(); ++k) check_waypoint(*sm, plan.path, task, k);
    // every path pose needs a posture of full task rank
    const double L = plan.path.length_m();
    const int checks = std::max(2, static_cast<int>(std::ceil(L / kPathCheckSpacing_m)) + 1);
    for (int i = 0; i < checks; ++i) {
      const double s = L * i / (checks - 1);
      const std::vector<Vector7d> qs = manifold_postures(*sm, plan.path, s);
      if (qs.empty())
        throw InputError(task.source + ": the path leaves the reach of every in-limit posture at " + plan.path.where(s));
      double best = 0.0;
      for (const Vector7d& q : qs) best = std::max(best, task_sigma_min(kin, su, s, q));
      if (best < kSingularSigma)
        throw InputError(task.source + ": a path through a singularity at " + plan.path.where(s) +
                         ": every posture there loses the task's rank (largest smallest singular value " + significant(best, 4) +
                         ")");
    }
  }
  Eigen::VectorXd& q_base = ctx.q_base;
  if (task.start_posture) {
    q_base = *task.start_posture;
    if (q_base.size() != n)
      throw InputError(task.source + ": start_posture: expected " + std::to_string(n) + " angles, got " +
                       std::to_string(q_base.size()));
    for (int i = 0; i < n; ++i)
      if (q_base[i] < su.lower_rad[i] || q_base[i] > su.upper_rad[i])
        throw InputError(task.source + ": start_posture[" + std::to_string(i) + "]: " + significant(q_base[i], 4) +
                         " rad is outside the limits [" + significant(su.lower_rad[i], 4) + ", " + significant(su.upper_rad[i], 4) + "]");
    Eigen::VectorXd q = q_base;
    if (!project_to_path(kin, su, 0.0, &q) || (q - q_base).cwiseAbs().maxCoeff() > 1e-3)
      throw InputError(task.source + ": start_posture: not at the first waypoint's pose (its TCP pose must be " +
                       wp(0) + "'s to 1 mrad)");
    q_base = q;
  } else if (sm) {
    q_base = nearest_to_ready(*sm, plan.path);
  } else {
    throw InputError(task.source + ": start_posture: required for a robot without the Panda's closed-form inverse "
                                   "kinematics (the numerical continuation starts from it)");
  }
  return ctx;
}

StrategyPlan plan_strategy(RobotKinematics& kin, const PlanContext& ctx, Strategy strategy) {
  const MotionPlan& plan = ctx.plan;
  const MotionTask& task = plan.task;
  ResolutionSetup su = ctx.setup;
  su.path = &plan.path;
  const Robot& robot = *su.robot;
  const int n = robot.dof();
  const PandaSelfMotion* sm = ctx.self_motion.get();
  StrategyPlan sp;
  sp.strategy = strategy;
  const auto t0 = std::chrono::steady_clock::now();
  Eigen::VectorXd q_start = ctx.q_base;
  std::unique_ptr<DatabaseAttractor> attractor;
  if (strategy != Strategy::kBaseline && n < 7) {
    sp.run = false;
    sp.not_run = "the robot has no self-motion (" + std::to_string(n) + " joints for a " +
                 (task.orientation == OrientationMode::kFixed ? "6" : "5") + "-D task)";
  } else if (strategy == Strategy::kLocal) {
    const workspace::PostureOptimiser opt(robot, su.primary);
    const workspace::OptimiserResult res = task.orientation == OrientationMode::kFixed
                                               ? opt.descend(kin, ctx.q_base, pose_at(plan.path, 0.0))
                                               : opt.from_posture(kin, ctx.q_base);
    bool inside = res.status != workspace::OptimiserStatus::kLostPose;
    for (int i = 0; i < n && inside; ++i) inside = res.q[i] >= su.lower_rad[i] && res.q[i] <= su.upper_rad[i];
    if (inside) {
      q_start = res.q;
    } else {
      sp.resolved.notes.push_back("local: the descent at the start left the task's limits; started from the baseline's posture");
    }
  } else if (strategy == Strategy::kDatabase) {
    if (!sm) {
      sp.run = false;
      sp.not_run = "needs the Panda's closed-form self-motion (the exact manifold minimiser of sim/workspace)";
    } else if (task.orientation != OrientationMode::kFixed) {
      sp.run = false;
      sp.not_run = "needs a task that holds the full tool orientation (its minima are of 1-D self-motions)";
    } else {
      attractor = std::make_unique<DatabaseAttractor>(kin, *sm, su);
      if (attractor->start().branch < 0) {
        sp.run = false;
        sp.not_run = "the first pose has no in-limit minimum";
      } else {
        q_start = attractor->start().q;
      }
    }
  }
  if (sp.run) {
    std::vector<std::string> notes = sp.resolved.notes;
    sp.resolved = resolve_path(kin, su, strategy, q_start, attractor.get());
    sp.resolved.notes.insert(sp.resolved.notes.begin(), notes.begin(), notes.end());
    if (sp.resolved.complete) {
      sp.timed = scale_speed(kin, sp.resolved, plan.path, plan.limits);
      if (sp.timed.feasible) summarise(&sp);
    }
    if (attractor) sp.attractor_mrm_kg = attractor->attractor_mrm_kg();
  }
  sp.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sp;
}

MotionPlan plan_motion(const Robot& robot, const MotionTask& task, const PlanOptions& options) {
  PlanContext ctx = prepare_plan(robot, task, options);
  RobotKinematics kin(robot);
  for (const Strategy strategy : options.strategies) {
    StrategyPlan sp = plan_strategy(kin, ctx, strategy);
    ctx.plan.strategies.push_back(std::move(sp));
  }
  return std::move(ctx.plan);
}

}  // namespace mrms::motion
