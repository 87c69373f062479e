#pragma once
// Closing the loop, route 2: the planned motion executed in MuJoCo by the shipped joint
// impedance controller (sim/collide/joint_impedance.h, the gains of experiments/table1.yaml's
// controller section: K from libfranka's defaults, per-joint critical damping on M_ii at the
// start posture, feed-forward M qdd_d + c + g of the simulated robot, torques clamped at the
// URDF's effort limits), on the robot alone in the collide rigs' scene (same compiler,
// integrator and gravity). Reported: the tracking error (joints; TCP position) and each
// point's executed speed against its ISO/TS 15066 limit recomputed at the executed posture
// and direction of motion (the plan's mass mode, regions and human speed).
//
// The reference is motion_state_at (speed_scaling.h) at every physics step; the state is
// logged every log_interval_s. The simulation runs settle_s beyond the plan's end (the
// robot at rest on its last posture).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/collide/experiment_config.h"
#include "sim/motion/motion_planner.h"
#include "src/robot/mujoco_adapter.h"
#include "src/robot/robot.h"

namespace mrms::motion {

struct ExecutionOptions {
  double log_interval_s{1e-3};  // 1 kHz, the Panda's control rate
  double settle_s{0.1};         // simulated after the plan ends [s]
};

struct ExecutedPoint {
  std::vector<double> speed_mps;  // |J_v(q) qd| executed
  std::vector<double> limit_mps;  // strictest region's limit at the executed posture and direction (inf: at rest)
  std::vector<int> region;        // that region (index into the plan's regions; -1 at rest)
  std::vector<double> mass_kg;    // the mass mode's mass there
};

struct ExecutionResult {
  std::vector<double> t_s;        // logged times
  Eigen::MatrixXd q, qd, q_ref, qd_ref;  // n x logged samples
  std::vector<double> tcp_error_m;      // |p_tcp(q) - p_tcp(q_ref)|
  std::vector<ExecutedPoint> points;    // per point of interest
  double max_joint_error_rad{0.0}, rms_joint_error_rad{0.0};
  int max_joint_error_joint{-1};
  double max_joint_error_t_s{0.0};
  double max_tcp_error_m{0.0};
  double worst_ratio{0.0};  // max over samples and points of speed / limit
  double worst_t_s{0.0};
  int worst_point{-1}, worst_region{-1};
  double plan_worst_ratio{0.0};  // the plan's own at its samples, for comparison
  int torque_clamped_steps{0}, steps{0};
  int mujoco_instabilities{0};
  double timestep_s{0.0};
  std::vector<std::vector<double>> qpos;  // the scene's qpos at each logged sample (for the clip)
  std::string scene_mjcf;                 // the scene it ran in (the clip renders it)
};

// The scene: the robot alone (scene form, its geoms), a floor drawn only.
std::string motion_scene_mjcf(const Robot& robot, const collide::ExperimentConfig& cfg);

// Executes a planned strategy (sp.ok()). cfg supplies the controller and the timestep
// (simulation.timestep_s) and its robot_physics must be off (elastic joints, control-loop
// rates and the reflex belong to the strike replays; InputError otherwise).
ExecutionResult execute_motion(const Robot& robot, const collide::ExperimentConfig& cfg, const MotionPlan& plan,
                               const StrategyPlan& sp, const ExecutionOptions& options = {});

}  // namespace mrms::motion
