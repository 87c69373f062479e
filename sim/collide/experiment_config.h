#pragma once
// The experiment file (experiments/table1.yaml): every parameter of the Table I replay as a
// plain struct with a documented default. The YAML comments of the shipped file carry the
// justification of each default; sim/collide/README.md summarises them.
//
// Loading is strict: unknown keys, duplicate keys, wrong types, missing required fields and
// values outside their range throw InputError naming the key path (e.g.
// "rig.cover.thickness_m"), before any work starts. The ranges, and why:
//   postures.*                  1..64 angles, each |q| <= 4 pi rad (two turns: beyond any
//                               revolute range; the joint limits are checked on the robot)
//   posture and scenario names  1..64 of [A-Za-z0-9_.-], not starting with '.' or '-': they
//                               name result files (run_I_q_min.json) and CSV columns
//   scenarios.*.velocity_mps    [1e-3, 2] m/s: the Panda's Cartesian limit is 1.7 m/s (FCI docs);
//                               below 1 mm/s the approach is a quasi-static press
//   paper[].force_N, sd_N       force in [1e-3, 1e4] N, sd in [0, force]
//   robot.armature_kgm2         [0, 10] kg m^2 (Menagerie's 0.1; rotor inertias reflected
//                               through the Panda's gears are below 1)
//   robot.tcp_offset_m          each |x| <= 1 m (a tool longer than the arm's 0.855 m reach
//                               is not a hand)
//   strike.direction            each |x| <= 1e6 and norm > 1e-6 (it is normalised)
//   strike.impactor_radius_m    [1e-3, 0.1] m: a fingertip to the plate's size
//   rig.pendulum.length_m       [0.05, 5] m; masses [1e-3, 50] kg (MuJoCo needs positive
//                               body masses; 50 kg is above ISO/TS 15066's 40 kg torso), the
//                               load's may be 0; radii and thicknesses [1e-3, 0.5] m
//   rig.plate                   mass [1e-3, 50] kg, side [0.01, 1] m, thickness [1e-3, 0.1] m
//   rig.cover                   shore_a (0, 100); thickness [1e-4, 0.1] m; density [10, 5000]
//                               kg/m^3 (foam to filled rubber); modulus_scale [0.01, 100];
//                               damping_s_per_m [0, 10] s/m (Hunt-Crossley: e ~ 1 - 2/3 alpha
//                               v reaches 0 at 10 s/m and 0.15 m/s); k [1, 1e12]; exponent [1, 3]
//   rig.sensor                  rate_hz [10, 1e5] Hz; filter_cutoff_hz [0, rate_hz / 2] (an
//                               anti-alias filter above the output Nyquist rate is none);
//                               phase_s [0, 1 / rate_hz)
//   controller                  stiffness [0, 1e5] Nm/rad per joint; damping_ratio [0, 10]
//   approach                    acceleration_time_s [0.01, 2] s, cruise_time_s [0, 2] s,
//                               after_contact_s [0.005, 1] s (contacts last ~10-20 ms)
//   simulation.timestep_s       [1e-6, 1e-3] s and at most 1/(10 rate_hz): a 10-20 ms contact
//                               needs >= 10 steps, and the sensor filter runs at the
//                               simulation rate, which must stay well above its cut-off
//   simulation.state_log_interval_s  [1e-6, 0.1] s
//   simulation.ik_step_m        [1e-6, 1e-2] m (the approach path is 0.01-4 m long)
//   perturb.*_rel               [0, 0.5]: a relative range below 1 keeps every perturbed
//                               value positive and within a factor of 3 of the nominal

#include <Eigen/Core>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "sim/collide/body_region.h"
#include "sim/collide/cover_law.h"
#include "src/robot/robot.h"

namespace mrms::collide {

// One measured row of the paper's Table I.
struct PaperRow {
  std::string scenario;       // "I" or "II"
  std::string configuration;  // posture name, "q_min" or "q_max"
  double force_N{0.0};        // mean peak force of 3 repetitions
  double sd_N{0.0};           // their standard deviation
  // The paper's stated MRM of this configuration "at the point of collision" [kg] (its own
  // model and point), for display next to ours only; NaN when the file does not give it.
  double mrm_kg{std::numeric_limits<double>::quiet_NaN()};
};

// A sphere of the hand (fingertip, hand body) that can strike the cover, fixed in the
// striking point's link; each applies the cover law with its own radius.
struct ImpactorPrimitive {
  std::string name;                                    // for messages and logs
  Eigen::Vector3d centre_L{Eigen::Vector3d::Zero()};   // sphere centre in the striking link's frame [m]
  double radius_m{0.01};
};

// Where the direction of motion comes from: kToolZ, the striking body's z axis at the
// contact posture (the flange z axis, +x0 at q_min/q_max); kVector, an explicit unit vector
// in the base frame (strike.direction: [x, y, z]).
enum class DirectionMode { kToolZ, kVector };

struct StrikeConfig {
  std::string point{"tcp"};   // Robot::point spec of the striking point
  DirectionMode direction_mode{DirectionMode::kToolZ};
  Eigen::Vector3d direction_W{1.0, 0.0, 0.0};  // used when direction_mode == kVector
  double impactor_radius_m{0.0125};             // rigid sphere whose front touches at the point
  // Empty (default): the single impactor sphere above. Otherwise these spheres strike
  // instead, the rig placed so that the front-most one touches the cover at contact.
  std::vector<ImpactorPrimitive> primitives;
};

struct PendulumConfig {
  double length_m{0.5};          // pivot to the plate centre (vertical)
  double arm_mass_kg{0.30};      // uniform rod from the pivot down
  double load_mass_kg{1.0};      // the paper's additional load (known)
  double load_radius_m{0.035};   // sphere of the load, right behind the sensor
  double sensor_mass_kg{0.25};   // F/T sensor body, between plate and arm
  double sensor_thickness_m{0.03};
  double sensor_radius_m{0.035};
  double plate_mass_kg{0.27};    // aluminium 0.1 x 0.1 x 0.01 m
  double plate_side_m{0.10};
  double plate_thickness_m{0.010};
  double cover_density_kg_m3{1200.0};  // rubber; the cover's mass is side^2 t rho
};

struct CoverConfig {
  CoverLawKind law{CoverLawKind::kHertzLayer};
  double shore_a{75.0};
  HardnessRelation hardness_relation{HardnessRelation::kGent};
  double thickness_m{0.010};
  bool layer_correction{true};
  double modulus_scale{1.0};
  double damping_s_per_m{0.5};
  double k_power{1.0e6};   // power / linear laws only
  double exponent{1.5};    // power law only
  std::vector<std::string> free;       // parameters calibrate may fit: modulus_scale, damping_s_per_m
  std::vector<std::string> fitted_on;  // Table I rows the shipped values were fitted on ("I:q_min")
};

struct SensorConfig {
  double rate_hz{300.0};
  double filter_cutoff_hz{150.0};  // 2nd-order Butterworth anti-alias; 0 = none
  double phase_s{0.0};             // first sample time modulo the period
};

struct ControllerConfig {
  std::vector<double> stiffness_Nm_per_rad{3000, 3000, 3000, 2500, 2500, 2000, 2000};
  double damping_ratio{1.0};   // D_i = 2 zeta sqrt(K_i M_ii(q_contact))
  bool feedforward{true};      // M(q) qdd_d + c(q, qd) + g(q)
  bool clamp_torque{true};     // at the URDF effort limits
};

// Elastic joints (harmonic drive + torque sensor): per joint a motor-side rotor of
// inertia J_m (reflected to the link side) behind a torsional spring K (damping D), the
// controller acting on the rotor. Off (default): today's rigid joints.
struct JointElasticityConfig {
  bool enabled{false};
  std::vector<double> stiffness_Nm_per_rad{1.0e4, 1.0e4, 1.0e4, 1.0e4, 1.0e4, 1.0e4, 1.0e4};
  std::vector<double> damping_Nms_per_rad{0, 0, 0, 0, 0, 0, 0};
  std::vector<double> rotor_inertia_kgm2{0.606, 0.606, 0.462, 0.462, 0.206, 0.206, 0.206};
};

// The robot's control loop: sampled torques and their rate limit.
struct ControlLoopConfig {
  double rate_hz{0.0};                     // 0: evaluated every physics step; else zero-order hold
  double torque_rate_limit_Nm_per_s{0.0};  // 0: none; else |dtau/dt| per joint
};

// Collision reflex: when the external joint torque of any joint or the external force at
// the striking body exceeds its threshold, the robot stops and holds where it is.
struct ReflexConfig {
  bool enabled{false};
  std::vector<double> joint_torque_threshold_Nm{20, 20, 20, 20, 20, 20, 20};
  double force_threshold_N{20.0};
};

struct RobotPhysicsConfig {
  JointElasticityConfig elasticity;
  ControlLoopConfig control_loop;
  ReflexConfig reflex;
};

struct ApproachConfig {
  double acceleration_time_s{0.20};  // quintic (minimum-jerk) speed ramp 0 -> v_r
  double cruise_time_s{0.10};        // constant speed before contact
  double after_contact_s{0.06};      // simulated time after first contact
};

struct SimConfig {
  double timestep_s{1.0e-4};
  double state_log_interval_s{5.0e-4};
  double ik_step_m{1.0e-4};
};

// Uncertain parameters for --perturb: each drawn uniformly in +-range (relative) around the
// configured value, the sample phase uniformly over one sensor period.
struct PerturbConfig {
  double velocity_rel{0.01};
  double modulus_rel{0.05};
  double damping_rel{0.20};
  double pendulum_mass_rel{0.02};
  bool sensor_phase{true};
};

// The documented range of one unknown of the experiment (YAML `unknowns.ranges`), read
// strictly; the parameters themselves are the registry of sim/studies/unknowns.h.
struct UnknownRange {
  std::string name;      // registry name, e.g. "pendulum.length_m"
  double low{0}, high{0};
  std::string scale;     // "linear", "log" (sampled in log space) or "boolean" (0/1)
  std::string source;    // where the range comes from, or why it was chosen
};

struct UnknownsConfig {
  std::vector<UnknownRange> ranges;  // empty when the file has no `unknowns` section
  std::vector<std::string> free;     // what `collide calibrate --free` fits by default
  // named parameter sets the full explanation (`collide --explain full`) fits, one candidate
  // explanation each, leave-one-row-out; file order
  std::vector<std::pair<std::string, std::vector<std::string>>> candidates;
};

struct ExperimentConfig {
  std::string source;  // file it came from (for messages)
  std::map<std::string, Eigen::VectorXd> postures;
  std::map<std::string, double> scenario_velocity_mps;  // "I" -> 0.3
  std::vector<PaperRow> paper;
  RobotOptions robot;
  StrikeConfig strike;
  PendulumConfig pendulum;
  CoverConfig cover;
  SensorConfig sensor;
  ControllerConfig controller;
  RobotPhysicsConfig physics;  // optional section robot_physics; defaults: today's rigid robot
  ApproachConfig approach;
  SimConfig sim;
  PerturbConfig perturb;
  UnknownsConfig unknowns;  // optional section; sim/studies/unknowns.h applies it
  // optional section target: {kind, region}; default the pendulum. A body-region target
  // replaces the pendulum and its cover by the region (body_region.h), whose law
  // cover_law_params then returns
  TargetConfig target;
};

// Reads and validates an experiment file. Throws InputError naming the key.
ExperimentConfig load_experiment(const std::string& path);
// Same from YAML text (source names it in messages).
ExperimentConfig parse_experiment(const std::string& yaml_text, const std::string& source);

// Cover law parameters of the config (modulus from the hardness relation); for a
// body-region target the region's linear spring (body_region_law).
CoverLawParams cover_law_params(const ExperimentConfig& cfg);

const char* to_string(CoverLawKind k);
const char* to_string(HardnessRelation r);
const char* to_string(DirectionMode m);  // "tool_z", "vector"

}  // namespace mrms::collide
