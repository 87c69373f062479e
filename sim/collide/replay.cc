#include "sim/collide/replay.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

#include "sim/collide/approach_trajectory.h"
#include "sim/collide/cover_contact.h"
#include "sim/collide/elastic_joints.h"
#include "sim/collide/force_sensor.h"
#include "sim/collide/joint_impedance.h"
#include "src/common/errors.h"
#include "src/metrics/collision_force.h"
#include "src/robot/posture_metrics.h"
#include "src/common/number_format.h"

namespace mrms::collide {
namespace {

// acceptance bands at first contact: the peak force scales with the speed (eq. 16), so 1 %
// of v_r keeps the replay within the paper's scatter; 1 mrad per joint keeps m_u unchanged
constexpr double kSpeedTolerance = 0.01;     // 1 % of v_r
constexpr double kPostureToleranceRad = 1e-3;  // 1 mrad per joint


// Throws InputError unless the speed, the posture and the per-joint lists fit the robot.
void check_replay_inputs(const ExperimentConfig& cfg, const Robot& robot, const Eigen::VectorXd& q_c, double v_r) {
  if (!(v_r > 0.0) || !std::isfinite(v_r)) throw InputError("collision speed: expected a value > 0 m/s");
  robot.check_posture(q_c, false);
  const int n = robot.dof();
  if (static_cast<int>(cfg.controller.stiffness_Nm_per_rad.size()) != n) {
    throw InputError("controller.stiffness_Nm_per_rad: expected " + std::to_string(n) + " values (one per joint), got " +
                     std::to_string(cfg.controller.stiffness_Nm_per_rad.size()));
  }
}

// The joint impedance law: K from the config, D critical per joint on M_ii at the contact
// posture (M the robot's mass matrix there); with elastic joints the springs and rotors,
// each joint's mode checked against the timestep dt.
JointImpedanceParams impedance_params(const ExperimentConfig& cfg, const Robot& robot, const Rig& rig, const Eigen::MatrixXd& M,
                                      double dt) {
  const int n = robot.dof();
  JointImpedanceParams jp = rigid_impedance_params(cfg.controller, robot, M);
  if (!cfg.physics.elasticity.enabled) return jp;
  const JointElasticityConfig& e = cfg.physics.elasticity;
  if (static_cast<int>(e.stiffness_Nm_per_rad.size()) != n || static_cast<int>(e.rotor_inertia_kgm2.size()) != n ||
      static_cast<int>(e.damping_Nms_per_rad.size()) != n)
    throw InputError("robot_physics.joint_elasticity: expected " + std::to_string(n) + " values per list (one per joint)");
  jp.rotor_dof = rig.rotor_dof;
  jp.rotor_qpos = rig.rotor_qpos;
  jp.joint_stiffness_Nm_per_rad = Eigen::Map<const Eigen::VectorXd>(e.stiffness_Nm_per_rad.data(), n);
  jp.rotor_inertia_kgm2 = Eigen::Map<const Eigen::VectorXd>(e.rotor_inertia_kgm2.data(), n);
  // the joint mode's frequency sqrt(K (1/J_m + (M^-1)_ii)) must be resolved by the
  // explicit spring: symplectic Euler is stable below omega dt = 2, and errs in the
  // frequency by (omega dt)^2 / 24, 1 % at 0.5
  const Eigen::MatrixXd M_inv = M.inverse();
  for (int i = 0; i < n; ++i) {
    if (!(e.rotor_inertia_kgm2[i] > 0.0))
      throw InputError("robot_physics.joint_elasticity.rotor_inertia_kgm2[" + std::to_string(i) +
                       "]: expected a value > 0 with elastic joints (a massless rotor behind a spring has no finite "
                       "frequency: disable joint_elasticity for the rigid limit)");
    const double omega = std::sqrt(e.stiffness_Nm_per_rad[i] * (1.0 / e.rotor_inertia_kgm2[i] + M_inv(i, i)));
    if (omega * dt > 0.5)
      throw InputError("robot_physics.joint_elasticity.stiffness_Nm_per_rad[" + std::to_string(i) + "]: the joint mode (" +
                       significant(omega, 4) + " rad/s) needs simulation.timestep_s <= " + significant(0.5 / omega, 4) + " s, got " + significant(dt, 4));
    // collocated motor-side damping on the inertia the rotor drives: the link's and its own
    // (the rigid law's D on a robot with armature J_m)
    jp.D_Nms_per_rad[i] = 2.0 * cfg.controller.damping_ratio * std::sqrt(jp.K_Nm_per_rad[i] * (M(i, i) + e.rotor_inertia_kgm2[i]));
  }
  return jp;
}

// The joint springs between links 0..n-1 and their rotors (elastic joints only).
ElasticJoints elastic_springs(const Rig& rig, const JointImpedanceParams& jp, const JointElasticityConfig& e, int n) {
  ElasticJoints springs;
  for (int i = 0; i < n; ++i) {
    springs.link_dof.push_back(i);
    springs.link_qpos.push_back(i);
  }
  springs.rotor_dof = rig.rotor_dof;
  springs.rotor_qpos = rig.rotor_qpos;
  springs.stiffness_Nm_per_rad = jp.joint_stiffness_Nm_per_rad;
  springs.damping_Nms_per_rad = Eigen::Map<const Eigen::VectorXd>(e.damping_Nms_per_rad.data(), n);
  return springs;
}

ApproachParams approach_params(const ExperimentConfig& cfg, double v_r) {
  ApproachParams ap;
  ap.v_mps = v_r;
  ap.acceleration_time_s = cfg.approach.acceleration_time_s;
  ap.cruise_time_s = cfg.approach.cruise_time_s;
  ap.after_contact_s = cfg.approach.after_contact_s;
  ap.ik_step_m = cfg.sim.ik_step_m;
  return ap;
}

// The cover law on every striking sphere (strike.primitives: each with its own Hertz radius).
CoverContactSet contact_set(const ExperimentConfig& cfg, const CoverLaw& law, const Rig& rig) {
  CoverContactSet contact;
  for (const auto& g : rig.contacts) {
    if (cfg.strike.primitives.empty()) {
      contact.add(law, g);
    } else {
      CoverLawParams lp = cover_law_params(cfg);
      lp.impactor_radius_m = g.sphere_radius_m;  // each sphere's own Hertz radius
      contact.add(CoverLaw(lp), g);
    }
  }
  return contact;
}

// The initial state: at rest on the reference at t = 0 (into ref), the pendulum hanging at
// rest; elastic rotors at the static deflection that holds the arm against gravity.
void reset_at_rest(const mjModel* m, mjData* d, const ApproachTrajectory& traj, const Rig& rig, const JointImpedanceParams& jp,
                   bool elastic, int n, JointReference* ref) {
  traj.reference(0.0, ref);
  mj_resetData(m, d);
  for (int i = 0; i < n; ++i) d->qpos[i] = ref->q[i];
  mj_forward(m, d);
  if (elastic) {
    // theta = q + g / K
    for (int i = 0; i < n; ++i) d->qpos[rig.rotor_qpos[i]] = ref->q[i] + d->qfrc_bias[i] / jp.joint_stiffness_Nm_per_rad[i];
    mj_forward(m, d);
  }
}

// Whether the reflex fires on this step's contact: -1 for the force threshold, the joint
// index for a joint torque threshold, -2 for neither. The external force on the robot
// (every striking sphere) and its joint torques J^T f are exact here, where the robot
// estimates them from its model and torque sensors. jacp: 3 nv scratch.
int reflex_trigger(const mjModel* m, mjData* d, const CoverContactSet& contact, const ReflexConfig& reflex, int n,
                   std::vector<mjtNum>* jacp) {
  Eigen::Vector3d f_W = Eigen::Vector3d::Zero();
  Eigen::VectorXd tau_ext = Eigen::VectorXd::Zero(n);
  for (size_t k = 0; k < contact.parts().size(); ++k) {
    const CoverContactState& ps = contact.parts_state()[k];
    if (!(ps.force_N > 0.0)) continue;
    const Eigen::Vector3d f = ps.force_N * ps.normal_out_W;  // pushes the impactor out of the cover
    mj_jac(m, d, jacp->data(), nullptr, ps.point_W.data(), contact.parts()[k].geometry().impactor_body);
    for (int i = 0; i < n; ++i) tau_ext[i] += (*jacp)[i] * f[0] + (*jacp)[m->nv + i] * f[1] + (*jacp)[2 * m->nv + i] * f[2];
    f_W += f;
  }
  int fired = -2;
  if (f_W.norm() > reflex.force_threshold_N) fired = -1;
  for (int i = 0; i < n && fired == -2; ++i)
    if (std::abs(tau_ext[i]) > reflex.joint_torque_threshold_Nm[i]) fired = i;
  return fired;
}

// libfranka limitRate: each joint's change of the new command tau_new from tau_cmd bounded
// by rate_limit times the control period dt_c (no bound at rate_limit 0); max_rate: the
// largest rate of change so far [Nm/s].
void limit_torque_rate(double rate_limit, double dt_c, const Eigen::VectorXd& tau_cmd, Eigen::VectorXd* tau_new,
                       double* max_rate) {
  const int n = static_cast<int>(tau_cmd.size());
  if (rate_limit > 0.0) {
    const double max_step = rate_limit * dt_c;
    for (int i = 0; i < n; ++i) (*tau_new)[i] = tau_cmd[i] + std::clamp((*tau_new)[i] - tau_cmd[i], -max_step, max_step);
  }
  for (int i = 0; i < n; ++i) *max_rate = std::max(*max_rate, std::abs((*tau_new)[i] - tau_cmd[i]) / dt_c);
}

// Speeds along u of the striking point and of the plate's point opposite it (plate_point_W).
void speeds_along_u(const mjModel* m, const mjData* d, const Rig& rig, const Eigen::Vector3d& plate_point_W, double* v_point,
                    double* v_plate) {
  const Eigen::Map<const Eigen::Vector3d> xb(d->xpos + 3 * rig.strike_body);
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> Rb(d->xmat + 9 * rig.strike_body);
  const Eigen::Vector3d p_W = xb + Rb * rig.strike_point_B;
  *v_point = point_velocity_W(m, d, rig.strike_body, p_W).dot(rig.u_W);
  *v_plate = point_velocity_W(m, d, rig.contact.plate_body, plate_point_W).dot(rig.u_W);
}

// The contact episodes of a replay: the first contact (when, at what speed, how far off the
// contact posture q_c), its duration, and how many episodes there were.
struct ContactEpisodes {
  bool in_contact{false};
  bool first_open{false};  // the first episode has begun and not ended
  double t_first{0.0};

  void update(bool touching, double t, double v_point, double v_r, const Eigen::VectorXd& q_c, const mjData* d, int n,
              ReplayResult* result) {
    ReplayResult& r = *result;
    if (touching && !r.contact) {
      r.contact = true;
      r.t_contact_s = t;
      t_first = t;
      first_open = true;
      r.v_contact_mps = v_point;
      r.v_contact_rel_error = (v_point - v_r) / v_r;
      for (int i = 0; i < n; ++i) r.posture_error_rad = std::max(r.posture_error_rad, std::abs(d->qpos[i] - q_c[i]));
    }
    if (touching && !in_contact) ++r.contact_episodes;
    if (!touching && in_contact && first_open) {
      r.impact_duration_s = t - t_first;
      r.separated = true;
      first_open = false;
    }
    in_contact = touching;
  }
};

// The reflex's reference: stop and hold where the robot is (ref's other fields kept).
JointReference held_where_it_is(const JointReference& ref, const mjData* d, int n) {
  JointReference hold = ref;
  for (int i = 0; i < n; ++i) hold.q[i] = d->qpos[i];
  hold.qd.setZero();
  hold.qdd.setZero();
  hold.v_mps = hold.a_mps2 = 0.0;
  return hold;
}

// The step's contributions to the peaks: the law's force (and when), the sensor's reading
// once in contact, the deepest penetration and the layer correction's largest chi.
void record_peaks(double t, const CoverContactState& cs, double f_sensor, const CoverLaw& law, ReplayResult* result) {
  ReplayResult& r = *result;
  if (cs.force_N > r.peak_force_N) {
    r.peak_force_N = cs.force_N;
    r.t_peak_s = t;
  }
  if (r.contact) r.peak_sensor_N = std::max(r.peak_sensor_N, f_sensor);
  r.max_penetration_m = std::max(r.max_penetration_m, cs.delta_m);
  r.max_layer_chi = std::max(r.max_layer_chi, law.layer_chi(cs.delta_m));
}

// The replay's checks at first contact, and a loud warning for each thing that went wrong.
void add_checks_and_warnings(double v_r, ReplayResult* result) {
  ReplayResult& r = *result;
  r.velocity_ok = r.contact && std::abs(r.v_contact_rel_error) <= kSpeedTolerance;
  r.posture_ok = r.contact && r.posture_error_rad <= kPostureToleranceRad;
  if (r.mujoco_instabilities > 0)
    r.warnings.push_back("the simulation was unstable: MuJoCo reset the state " + std::to_string(r.mujoco_instabilities) +
                         " times after NaN/Inf or huge values in qpos/qvel/qacc; this run's numbers are meaningless");
  if (!r.contact) r.warnings.push_back("no contact: the striking point never reached the cover");
  if (r.contact && !r.velocity_ok)
    r.warnings.push_back("contact speed " + significant(r.v_contact_mps, 4) + " m/s misses v_r = " + significant(v_r, 4) + " m/s by " +
                         significant(100 * r.v_contact_rel_error, 4) + " % (tolerance 1 %)");
  if (r.contact && !r.posture_ok)
    r.warnings.push_back("posture at contact is " + significant(1e3 * r.posture_error_rad, 4) + " mrad off the contact posture (tolerance 1 mrad)");
  if (r.contact && !r.separated) r.warnings.push_back("the first contact did not end within approach.after_contact_s");
  if (r.mujoco_contact_steps > 0)
    r.warnings.push_back("robot geoms touched the pendulum arm in " + std::to_string(r.mujoco_contact_steps) + " steps");
  if (r.left_cover) r.warnings.push_back("the impactor left the cover's area while pressing the plate");
  if (r.torque_clamped_steps > 0)
    r.warnings.push_back("joint torques were clamped at the effort limits in " + std::to_string(r.torque_clamped_steps) + " steps");
  if (r.max_layer_chi > 1.0)
    r.warnings.push_back("cover compressed beyond the layer correction's range (chi = " + significant(r.max_layer_chi, 4) + " > 1)");
}

}  // namespace

StrikeOutcome strike_outcome(const ReplayResult& r) {
  const auto no = [](const char* why) { return StrikeOutcome{false, why}; };
  if (!r.contact || !(r.peak_sensor_300hz_N > 0.0)) return no("no contact with the target");
  if (r.mujoco_instabilities > 0) return no("unstable simulation (MuJoCo reset the state)");
  if (r.mujoco_contact_steps > 0) return no("robot geometry touched the rig outside the target's surface");
  if (!r.velocity_ok) return no("contact speed off the commanded speed");
  if (!r.posture_ok) return no("contact posture off the commanded posture");
  if (!r.separated) return no("the first contact did not end within the simulated time");
  return {true, ""};
}

Eq16Prediction predict_eq16(const CoverLaw& law, double m_robot_kg, double m_struck_kg, double v_mps) {
  Eq16Prediction p;
  p.robot_mass_kg = m_robot_kg;
  p.reduced_mass_kg = reduced_mass_kg(m_robot_kg, m_struck_kg);
  p.stiffness_N_per_m = linearise_energy_equivalent(law, p.reduced_mass_kg, v_mps).stiffness_N_per_m;
  p.force_N = collision_force_N(m_robot_kg, m_struck_kg, p.stiffness_N_per_m, v_mps);
  return p;
}

namespace {

// The masses at the striking point and the eq. (16) predictions, into r
void strike_masses_and_predictions(RobotKinematics& kin, const Rig& rig, const Eigen::VectorXd& q_c, double v_r,
                                   const CoverLaw& law, ReplayResult* r) {
  const PostureMetrics pm = posture_metrics(kin, q_c, rig.poi);
  if (pm.status == MetricsStatus::kSingular) throw InputError("contact posture is singular at the striking point");
  r->mrm_kg = pm.mrm_kg;
  r->reflected_mass_normal_kg = reflected_mass(pm.Lambda_v_inv, rig.u_W);
  r->predicted_mrm = predict_eq16(law, r->mrm_kg, r->pendulum_effective_mass_kg, v_r);
  r->predicted_mu = predict_eq16(law, r->reflected_mass_normal_kg, r->pendulum_effective_mass_kg, v_r);
}

// The robot's torque command: the impedance law evaluated every step (rate 0) or at rate_hz
// with the torque held in between (ZOH), its rate of change limited
struct ControlLoop {
  double period{0.0}, rate_limit{0.0};
  double t_next{0.0}, t_last{0.0};
  Eigen::VectorXd tau, tau_new;
  bool have_tau{false}, clamped{false};

  ControlLoop(const ControlLoopConfig& c, int n)
      : period(c.rate_hz > 0.0 ? 1.0 / c.rate_hz : 0.0),
        rate_limit(c.torque_rate_limit_Nm_per_s),
        tau(Eigen::VectorXd::Zero(n)),
        tau_new(n) {}
  bool due(double t, double dt) const { return period == 0.0 || t >= t_next - 0.5 * dt; }
  void update(JointImpedance& controller, const mjModel* m, mjData* d, const JointReference& ref, double t,
              ReplayResult* r) {
    clamped = controller.compute(m, d, ref, &tau_new);
    if (have_tau) limit_torque_rate(rate_limit, t - t_last, tau, &tau_new, &r->max_torque_rate_Nm_per_s);
    tau = tau_new;
    have_tau = true;
    t_last = t;
    if (period > 0.0) t_next += period;
    ++r->control_updates;
  }
};

// The collision reflex: once it fires, the reference stops and holds where the robot is
struct Reflex {
  bool holding{false};
  JointReference hold;
  std::vector<mjtNum> jacp;

  explicit Reflex(const mjModel* m) : jacp(3 * m->nv) {}
  void check(const mjModel* m, mjData* d, const CoverContactSet& contact, const ReflexConfig& reflex, int n, double t,
             const CoverContactState& cs, const JointReference& ref, ReplayResult* r) {
    if (r->reflex_triggered) return;
    const int fired = reflex_trigger(m, d, contact, reflex, n, &jacp);
    if (fired <= -2) return;
    r->reflex_triggered = true;
    r->t_reflex_s = t;
    r->reflex_force_N = cs.force_N;
    r->reflex_joint = fired;
    holding = true;
    hold = held_where_it_is(ref, d, n);
  }
};

// What one step logs: the time series and the states (every log_every steps and near contact)
void log_step(const ReplayOptions& options, int k, int log_every, double t, const CoverContactState& cs,
              double f_sensor, double f_filtered, double v_point, double v_plate, double ref_v_mps, const mjModel* m,
              const mjData* d, ReplayResult* r) {
  if (options.log_series)
    r->series.push_back({t, cs.delta_m, cs.delta_dot_mps, cs.force_N, f_sensor, f_filtered, v_point, v_plate, ref_v_mps});
  if (options.log_states && (k % log_every == 0 || cs.delta_m > -1e-3))
    r->states.push_back({t, std::vector<double>(d->qpos, d->qpos + m->nq), std::vector<double>(d->qvel, d->qvel + m->nv)});
}

// After the last step: counts, MuJoCo's instability warnings, the impact duration and the
// 300 Hz sensor's peak after first contact
void finish_replay(const mjData* d, int steps, const ContactEpisodes& episodes, const SampledSensor& sensor300,
                   double v_r, ReplayResult* r) {
  r->steps = steps;
  for (const int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC}) r->mujoco_instabilities += d->warning[w].number;
  if (episodes.first_open) r->impact_duration_s = d->time - episodes.t_first;
  for (const auto& s : sensor300.samples()) {
    if (s.t_s >= r->t_contact_s || !r->contact) r->peak_sensor_300hz_N = std::max(r->peak_sensor_300hz_N, s.force_N);
  }
  r->samples_300hz = sensor300.samples();
  add_checks_and_warnings(v_r, r);
}

}  // namespace

ReplayResult run_replay(const ExperimentConfig& cfg, const Robot& robot, const Eigen::VectorXd& q_c, double v_r,
                        const ReplayOptions& options) {
  check_replay_inputs(cfg, robot, q_c, v_r);
  const int n = robot.dof();
  ReplayResult r;
  r.v_r_mps = v_r;
  r.q_contact = q_c;

  Rig rig = build_rig(cfg, robot, q_c);
  const mjModel* m = rig.model.get();
  MjDataPtr data = make_data(m);
  mjData* d = data.get();
  r.p_contact_W = rig.p_contact_W;
  r.u_W = rig.u_W;
  r.pendulum_effective_mass_kg = rig.pendulum_effective_mass_kg;
  RobotKinematics kin(robot);
  const CoverLaw law(cover_law_params(cfg));
  strike_masses_and_predictions(kin, rig, q_c, v_r, law, &r);

  // controller: the impedance law at the contact posture, the joint springs if elastic
  kin.set_posture(q_c);
  const Eigen::MatrixXd M = kin.mass_matrix();
  const RobotPhysicsConfig& ph = cfg.physics;
  const bool elastic = ph.elasticity.enabled;
  const double dt = m->opt.timestep;
  const JointImpedanceParams jp = impedance_params(cfg, robot, rig, M, dt);
  JointImpedance controller(jp);
  ElasticJoints springs;
  if (elastic) springs = elastic_springs(rig, jp, ph.elasticity, n);

  const ApproachParams ap = approach_params(cfg, v_r);
  const ApproachTrajectory traj(robot, rig.poi, q_c, rig.u_W, ap);
  r.t_contact_planned_s = traj.contact_time_s();
  r.path_error_m = traj.max_path_error_m();

  CoverContactSet contact = contact_set(cfg, law, rig);
  SampledSensor sensor300(cfg.sensor.rate_hz, cfg.sensor.filter_cutoff_hz, cfg.sensor.phase_s, dt);

  JointReference ref;
  reset_at_rest(m, d, traj, rig, jp, elastic, n, &ref);
  ControlLoop loop(ph.control_loop, n);
  Reflex reflex(m);
  r.robot_physics_on = elastic || loop.period > 0.0 || loop.rate_limit > 0.0 || ph.reflex.enabled;

  const int steps = static_cast<int>(std::ceil(traj.end_time_s() / dt));
  if (options.log_series) r.series.reserve(steps);
  const int log_every = std::max(1, static_cast<int>(std::lround(cfg.sim.state_log_interval_s / dt)));
  ContactEpisodes episodes;
  const auto wall0 = std::chrono::steady_clock::now();
  // time inside MuJoCo's own step, to report our overhead over bare MuJoCo (two clock
  // reads per call: ~50 ns against a ~10 us step)
  using Clock = std::chrono::steady_clock;
  Clock::duration in_mujoco{0};
  for (int k = 0; k < steps; ++k) {
    const double t = d->time;
    auto c0 = Clock::now();
    mj_step1(m, d);
    in_mujoco += Clock::now() - c0;
    traj.reference(t, &ref);
    const JointReference& cmd_ref = reflex.holding ? reflex.hold : ref;
    const bool control_update = loop.due(t, dt);
    if (control_update) loop.update(controller, m, d, cmd_ref, t, &r);
    controller.write(d, loop.tau);
    if (loop.clamped) ++r.torque_clamped_steps;
    if (options.log_torques) {
      r.torque_t_s.push_back(t);
      r.torques.push_back(loop.tau);
    }
    if (elastic) r.max_joint_deflection_rad = std::max(r.max_joint_deflection_rad, springs.apply(d));
    const CoverContactState cs = contact.update(m, d);
    if (ph.reflex.enabled && control_update) reflex.check(m, d, contact, ph.reflex, n, t, cs, ref, &r);
    if (cs.outside_cover) r.left_cover = true;
    double v_point = 0.0, v_plate = 0.0;
    speeds_along_u(m, d, rig, cs.point_W, &v_point, &v_plate);
    episodes.update(cs.force_N > 0.0, t, v_point, v_r, q_c, d, n, &r);
    c0 = Clock::now();
    mj_step2(m, d);
    in_mujoco += Clock::now() - c0;
    if (d->ncon > 0) ++r.mujoco_contact_steps;

    // sensor: force of the sensor body on the plate, plate frame; z_L points out of the cover,
    // so the compressive force appears as +z
    const double f_sensor = d->sensordata[rig.ft_force_adr + 2];
    sensor300.feed(t, f_sensor);
    record_peaks(t, cs, f_sensor, contact.parts().front().law(), &r);
    log_step(options, k, log_every, t, cs, f_sensor, sensor300.filtered(), v_point, v_plate, cmd_ref.v_mps, m, d, &r);
    r.pendulum_speed_after_mps = v_plate;
  }
  r.loop_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.mujoco_wall_s = std::chrono::duration<double>(in_mujoco).count();
  finish_replay(d, steps, episodes, sensor300, v_r, &r);
  return r;
}

}  // namespace mrms::collide
