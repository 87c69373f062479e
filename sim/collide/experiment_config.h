#pragma once
// The experiment file (experiments/table1.yaml): every parameter of the Table I replay as a
// plain struct with a documented default. The YAML comments of the shipped file carry the
// justification of each default; sim/collide/README.md summarises them.
//
// Loading is strict: unknown keys, wrong types and missing required fields throw
// InputError naming the key path (e.g. "rig.cover.thickness_m").

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "sim/collide/cover_law.h"
#include "src/robot/robot.h"

namespace mrms::collide {

// One measured row of the paper's Table I.
struct PaperRow {
  std::string scenario;       // "I" or "II"
  std::string configuration;  // posture name, "q_min" or "q_max"
  double force_N{0.0};        // mean peak force of 3 repetitions
  double sd_N{0.0};           // their standard deviation
};

struct StrikeConfig {
  std::string point{"tcp"};   // Robot::point spec of the striking point
  // "tool_z": the striking body's z axis at the contact posture (the flange z axis, +x0 at
  // q_min/q_max), or an explicit unit vector in the base frame.
  std::string direction_mode{"tool_z"};
  Eigen::Vector3d direction_W{1.0, 0.0, 0.0};  // used when direction_mode == "vector"
  double impactor_radius_m{0.0125};             // rigid sphere whose front touches at the point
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
// strictly; the parameters themselves are the registry of sim/collide/unknowns.h.
struct UnknownRange {
  std::string name;      // registry name, e.g. "pendulum.length_m"
  double low{0}, high{0};
  std::string scale;     // "linear", "log" (sampled in log space) or "boolean" (0/1)
  std::string source;    // where the range comes from, or why it was chosen
};

struct UnknownsConfig {
  std::vector<UnknownRange> ranges;  // empty when the file has no `unknowns` section
  std::vector<std::string> free;     // what `collide calibrate --free` fits by default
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
  ApproachConfig approach;
  SimConfig sim;
  PerturbConfig perturb;
  UnknownsConfig unknowns;  // optional section; sim/collide/unknowns.h applies it
};

// Reads and validates an experiment file. Throws InputError naming the key.
ExperimentConfig load_experiment(const std::string& path);
// Same from YAML text (source names it in messages).
ExperimentConfig parse_experiment(const std::string& yaml_text, const std::string& source);

// Cover law parameters of the config (modulus from the hardness relation).
CoverLawParams cover_law_params(const ExperimentConfig& cfg);

const char* to_string(CoverLawKind k);
const char* to_string(HardnessRelation r);

}  // namespace mrms::collide
