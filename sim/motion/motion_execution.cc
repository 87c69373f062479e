#include "sim/motion/motion_execution.h"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "sim/collide/joint_impedance.h"
#include "sim/collide/rig_scene.h"
#include "src/common/errors.h"
#include "src/metrics/reflected_mass.h"
#include "src/robot/posture_metrics.h"

namespace mrms::motion {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// a point moving slower than this has no direction of motion to take a mass along [m/s]
constexpr double kAtRest_mps = 1e-6;

}  // namespace

std::string motion_scene_mjcf(const Robot& robot, const collide::ExperimentConfig& cfg) {
  collide::RigSceneParts parts;
  parts.model_name = "motion";
  parts.timestep_s = cfg.sim.timestep_s;
  parts.floor = true;
  parts.robot_bodies = collide::robot_body_elements(robot.mjcf());
  parts.ft_sensor = false;  // no target
  return collide::rig_scene_mjcf(parts);
}

ExecutionResult execute_motion(const Robot& robot, const collide::ExperimentConfig& cfg, const MotionPlan& plan,
                               const StrategyPlan& sp, const ExecutionOptions& options) {
  MRMS_CHECK(sp.ok(), "execute_motion: the strategy has no timed motion");
  const collide::RobotPhysicsConfig& ph = cfg.physics;
  if (ph.elasticity.enabled || ph.control_loop.rate_hz > 0.0 || ph.control_loop.torque_rate_limit_Nm_per_s > 0.0 ||
      ph.reflex.enabled)
    throw InputError(cfg.source + ": robot_physics: the motion is executed by the rigid robot with the controller "
                                  "evaluated every step; turn its options off for `motion execute`");
  const int n = robot.dof();
  const TimedMotion& tm = sp.timed;
  ExecutionResult r;
  r.scene_mjcf = motion_scene_mjcf(robot, cfg);
  const MjModelPtr model = load_model_from_xml(r.scene_mjcf);
  const mjModel* m = model.get();
  MjDataPtr data = make_data(m);
  mjData* d = data.get();
  MRMS_CHECK(m->nv >= n && m->nq >= n, "motion scene: the robot's joints are its first dofs");
  r.timestep_s = m->opt.timestep;

  // the controller: libfranka's stiffness, per-joint critical damping on M_ii at the start
  RobotKinematics kin(robot);
  const Eigen::VectorXd q0 = tm.q.col(0);
  kin.set_posture(q0);
  const Eigen::MatrixXd M0 = kin.mass_matrix();
  const collide::JointImpedanceParams jp = collide::rigid_impedance_params(cfg.controller, robot, M0);
  collide::JointImpedance controller(jp);

  // at rest on the start posture
  mj_resetData(m, d);
  for (int i = 0; i < n; ++i) d->qpos[i] = q0[i];
  mj_forward(m, d);
  const double dt = m->opt.timestep;
  const double t_end = tm.cycle_time_s() + options.settle_s;
  const int steps = static_cast<int>(std::ceil(t_end / dt));
  const int log_every = std::max(1, static_cast<int>(std::lround(options.log_interval_s / dt)));
  collide::JointReference ref;
  const Eigen::Index n_log = (steps + log_every - 1) / log_every;
  r.q.resize(n, n_log);
  r.qd.resize(n, n_log);
  r.q_ref.resize(n, n_log);
  r.qd_ref.resize(n, n_log);
  const auto log = [&](double t, const MotionState& st) {
    const Eigen::Index c = static_cast<Eigen::Index>(r.t_s.size());
    r.t_s.push_back(t);
    for (int i = 0; i < n; ++i) {
      r.q(i, c) = d->qpos[i];
      r.qd(i, c) = d->qvel[i];
    }
    r.q_ref.col(c) = st.q;
    r.qd_ref.col(c) = st.qd;
    r.qpos.emplace_back(d->qpos, d->qpos + m->nq);
  };
  for (int k = 0; k < steps; ++k) {
    const double t = d->time;
    mj_step1(m, d);
    const MotionState st = motion_state_at(tm, t);
    ref.q = st.q;
    ref.qd = st.qd;
    ref.qdd = st.qdd;
    ref.s_m = st.s_m;
    ref.v_mps = st.sd;
    ref.a_mps2 = st.sdd;
    if (controller.apply(m, d, ref)) ++r.torque_clamped_steps;
    if (k % log_every == 0) log(t, st);
    mj_step2(m, d);
  }
  MRMS_CHECK(static_cast<Eigen::Index>(r.t_s.size()) == n_log, "execute_motion: log count");
  r.steps = steps;
  for (const int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC}) r.mujoco_instabilities += d->warning[w].number;

  // tracking and the executed speeds against the limits at the executed postures
  const PointOfInterest tcp = robot.point("tcp");
  const SpeedLimitSettings& set = plan.limits;
  r.points.resize(set.points.size());
  double sum_sq = 0.0;
  Matrix3Xd J_v, J_w;
  for (Eigen::Index c = 0; c < r.q.cols(); ++c) {
    const Eigen::VectorXd q = r.q.col(c), qd = r.qd.col(c);
    for (int i = 0; i < n; ++i) {
      const double e = std::abs(q[i] - r.q_ref(i, c));
      sum_sq += e * e;
      if (e > r.max_joint_error_rad) {
        r.max_joint_error_rad = e;
        r.max_joint_error_joint = i;
        r.max_joint_error_t_s = r.t_s[static_cast<size_t>(c)];
      }
    }
    kin.set_posture(r.q_ref.col(c));
    const Eigen::Vector3d p_ref = kin.point_position_W(tcp);
    kin.set_posture(q);
    r.tcp_error_m.push_back((kin.point_position_W(tcp) - p_ref).norm());
    r.max_tcp_error_m = std::max(r.max_tcp_error_m, r.tcp_error_m.back());
    for (size_t p = 0; p < set.points.size(); ++p) {
      const PostureMetrics pm = posture_metrics(kin, q, set.points[p]);
      kin.point_jacobian(set.points[p], &J_v, &J_w);
      const Eigen::Vector3d v = J_v * qd;
      ExecutedPoint& ep = r.points[p];
      ep.speed_mps.push_back(v.norm());
      double limit = kInf, mass = std::numeric_limits<double>::quiet_NaN();
      int region = -1;
      if (v.norm() > kAtRest_mps) {
        const double m_u = reflected_mass(pm.Lambda_v_inv, v.normalized());
        mass = set.mass == MassMode::kDirectional ? m_u
               : set.mass == MassMode::kMrm      ? pm.mrm_kg
                                                  : pm.principal.masses_kg.maxCoeff();
        for (size_t g = 0; g < set.regions.size(); ++g) {
          const double lim = *transient_speed_limit_mps(*set.regions[g], mass) - set.human_speed_mps;
          if (lim < limit) limit = lim, region = static_cast<int>(g);
        }
      }
      ep.limit_mps.push_back(limit);
      ep.region.push_back(region);
      ep.mass_kg.push_back(mass);
      if (std::isfinite(limit)) {
        const double ratio = limit > 0.0 ? v.norm() / limit : kInf;
        if (ratio > r.worst_ratio) {
          r.worst_ratio = ratio;
          r.worst_t_s = r.t_s[static_cast<size_t>(c)];
          r.worst_point = static_cast<int>(p);
          r.worst_region = region;
        }
      }
    }
  }
  r.rms_joint_error_rad = r.q.cols() > 0 ? std::sqrt(sum_sq / (static_cast<double>(r.q.cols()) * n)) : 0.0;
  r.plan_worst_ratio = sp.worst.ratio;
  return r;
}

}  // namespace mrms::motion
