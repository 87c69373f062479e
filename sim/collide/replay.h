#pragma once
// One collision of the robot with the pendulum: builds the rig for a contact posture,
// drives the robot along the approach with the joint impedance controller, applies the
// cover law, logs forces and states, and predicts the peak force with eq. (16).
//
// Usable from other targets (link mrms_collide), e.g. for a correlation study over many
// postures: run_replay(cfg, robot, q, v_r).peak_sensor_300hz_N.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/collide/experiment_config.h"
#include "sim/collide/force_sensor.h"
#include "sim/collide/rig.h"
#include "src/robot/robot.h"

namespace mrms::collide {

struct ReplayOptions {
  bool log_series{true};  // full-rate time series
  bool log_states{true};  // qpos/qvel snapshots for rendering
  bool log_torques{false};  // commanded joint torques every step (torques, torque_t_s)
};

// One full-rate row of the time series (SI units).
struct SeriesPoint {
  double t_s, delta_m, delta_dot_mps, cover_force_N, sensor_force_N, sensor_filtered_N;
  double v_point_mps;      // striking point's speed along u
  double v_plate_mps;      // plate's contact point speed along u
  double ref_v_mps;        // commanded speed along u
};

// Scene state for rendering afterwards (restore qpos/qvel, mj_forward, draw).
struct StateSample {
  double t_s{0.0};
  std::vector<double> qpos, qvel;
};

// Peak force of eq. (16) with the cover linearised (cover_law.h, energy-equivalent).
struct Eq16Prediction {
  double robot_mass_kg{0.0}, reduced_mass_kg{0.0}, stiffness_N_per_m{0.0}, force_N{0.0};
};

struct ReplayResult {
  double v_r_mps{0.0};
  Eigen::VectorXd q_contact;
  // masses at the striking point
  double mrm_kg{0.0};
  double reflected_mass_normal_kg{0.0};  // m_u along the direction of motion
  double pendulum_effective_mass_kg{0.0};
  Eigen::Vector3d p_contact_W{Eigen::Vector3d::Zero()}, u_W{Eigen::Vector3d::Zero()};
  Eq16Prediction predicted_mrm, predicted_mu;
  // checks at first contact (bands in replay.cc)
  bool contact{false};
  double t_contact_s{0.0}, t_contact_planned_s{0.0};
  double v_contact_mps{0.0};          // striking point along u at the first contact step
  double v_contact_rel_error{0.0};    // (v - v_r) / v_r
  double posture_error_rad{0.0};      // max_i |q_i - q_contact_i| at first contact
  bool velocity_ok{false}, posture_ok{false};
  // forces
  double peak_force_N{0.0};         // cover law, full simulation rate
  double t_peak_s{0.0};
  double peak_sensor_N{0.0};        // F/T sensor normal force, full rate (includes plate inertia)
  double peak_sensor_300hz_N{0.0};  // emulated 300 Hz sensor
  double impact_duration_s{0.0};    // first contact episode
  bool separated{false};            // the first episode ended within the simulated time
  int contact_episodes{0};
  double max_penetration_m{0.0}, max_layer_chi{0.0};
  double pendulum_speed_after_mps{0.0};  // plate contact point along u at the end
  // robot's reaction (robot_physics): the collision reflex and the commanded torques
  bool robot_physics_on{false};        // any robot_physics option enabled
  bool reflex_triggered{false};
  double t_reflex_s{0.0};
  double reflex_force_N{0.0};          // cover force on the robot when the reflex fired
  int reflex_joint{-1};                // joint whose external torque fired it; -1: the force
  double max_torque_rate_Nm_per_s{0.0};  // max over joints and steps of |dtau/dt| commanded
  int control_updates{0};              // controller evaluations (every step, or at rate_hz)
  double max_joint_deflection_rad{0.0};  // elastic joints: max |theta - q|
  std::vector<double> torque_t_s;      // log_torques: time of each row
  std::vector<Eigen::VectorXd> torques;  // log_torques: commanded torque per joint [Nm]
  // diagnostics
  int steps{0};
  int torque_clamped_steps{0};
  int mujoco_contact_steps{0};   // steps with any MuJoCo contact (robot vs pendulum arm)
  bool left_cover{false};
  // MuJoCo found NaN/Inf or huge values in qpos/qvel/qacc and reset the state to the model's
  // reference: every number of such a run is meaningless
  int mujoco_instabilities{0};
  double path_error_m{0.0};
  double loop_wall_s{0.0};       // wall time of the stepping loop (not written to result files)
  double mujoco_wall_s{0.0};     // of which inside mj_step1/mj_step2 (not written to result files)
  std::vector<std::string> warnings;
  std::vector<SeriesPoint> series;
  std::vector<SensorSample> samples_300hz;
  std::vector<StateSample> states;
};

// What a result row takes from the replay it was made from (a Table I row, a body-region
// check): the masses at the striking point, the first contact's duration and the replay's
// warnings. The row types derive from it: one copy of these fields and of their filling.
struct ReplayRowFacts {
  double mrm_kg{0.0};
  double m_u_kg{0.0};  // reflected mass along the direction of motion (reflected_mass_normal_kg)
  double impact_duration_s{0.0};  // first contact episode
  std::vector<std::string> warnings;

  void set_replay_facts(const ReplayResult& r) {
    mrm_kg = r.mrm_kg;
    m_u_kg = r.reflected_mass_normal_kg;
    impact_duration_s = r.impact_duration_s;
    warnings = r.warnings;
  }
};

// Whether a replay struck as the experiment says, and if not, the first reason why: the
// striking point met the target's law with a peak, no other robot geometry touched the
// rig (MuJoCo contact with the pendulum's arm, load or sensor), MuJoCo did not reset an
// unstable state, the point met the target at the commanded speed and posture (the
// replay's checks at first contact), and the first contact ended within the simulated
// time. Every study decides with this one predicate what counts as a strike.
struct StrikeOutcome {
  bool struck{false};
  std::string why_not;  // empty when struck
};
StrikeOutcome strike_outcome(const ReplayResult& r);

// Runs one collision at contact posture q_contact (checked against the joint limits) and
// speed v_r_mps > 0. Throws InputError for bad input (posture, direction, unreachable path).
ReplayResult run_replay(const ExperimentConfig& cfg, const Robot& robot, const Eigen::VectorXd& q_contact,
                        double v_r_mps, const ReplayOptions& options = {});

// Eq. (16) with the cover linearised at the operating point (m_robot, m_struck, v).
Eq16Prediction predict_eq16(const CoverLaw& law, double m_robot_kg, double m_struck_kg, double v_mps);

}  // namespace mrms::collide
