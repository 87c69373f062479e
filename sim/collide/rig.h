#pragma once
// A rig: one compiled MuJoCo scene of the robot and what it strikes, placed so that the
// striking point touches the target's surface at the contact posture, with the target's
// normal along the direction of motion. The replay (replay.h) drives any rig alike: the
// pendulum of Table I (pendulum_rig.h) or an ISO/TS 15066 body region (body_region_rig.h);
// build_rig picks the one the experiment's target names.
//
// Frames: W the robot base = world; L the target's surface frame (origin at the surface
// point the striking point touches, z_L = -u_W out of the target).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/collide/cover_contact.h"
#include "sim/collide/experiment_config.h"
#include "src/robot/mujoco_adapter.h"
#include "src/robot/robot.h"

namespace mrms::collide {

struct Rig {
  std::string mjcf;              // the complete scene document
  MjModelPtr model;
  int robot_dof{0};              // robot joints are dofs 0..robot_dof-1 (qpos = qvel layout)
  int pendulum_dof{-1};          // the hinge's dof (qvel) index
  int pendulum_qpos{-1};
  int ft_force_adr{-1}, ft_torque_adr{-1};  // sensordata addresses (site frame = plate frame)
  CoverContactGeometry contact;  // impactor sphere and cover plane (the first of contacts)
  // every striking sphere (one: the impactor; or strike.primitives) with its radius
  std::vector<CoverContactGeometry> contacts;
  // elastic joints (robot_physics.joint_elasticity): the rotor of joint i is a hinge of its
  // own (anchored in the world, so that its inertia J_m enters only its joint: the reduced
  // model of Spong 1987) at dof rotor_dof[i]; empty for rigid joints
  std::vector<int> rotor_dof, rotor_qpos;
  PointOfInterest poi;           // the striking point, in the robot's metrics model
  int strike_body{-1};           // scene body of the striking link (poi.link)
  Eigen::Vector3d strike_point_B{Eigen::Vector3d::Zero()};  // the striking point in that body [m]
  Eigen::Vector3d p_contact_W{Eigen::Vector3d::Zero()};  // striking point at the contact posture
  Eigen::Vector3d u_W{Eigen::Vector3d::UnitX()};         // direction of motion (unit)
  Eigen::Vector3d pivot_W{Eigen::Vector3d::Zero()};
  double pendulum_total_mass_kg{0.0};     // every body below the hinge and the arm
  double pendulum_effective_mass_kg{0.0};  // 1 / (u^T J M^-1 J^T u) at the contact point
};

// Builds and compiles the rig of cfg.target (the pendulum, or a body region) for the robot
// at q_contact (validated by the caller). Throws InputError for a direction of motion the
// target cannot take (the pendulum: nearly vertical) or an unknown point or region.
Rig build_rig(const ExperimentConfig& cfg, const Robot& robot, const Eigen::VectorXd& q_contact);

// Striking point, direction and contact posture quantities, from the robot alone.
struct StrikeFrame {
  PointOfInterest poi;
  Eigen::Vector3d p_W{Eigen::Vector3d::Zero()};
  Eigen::Vector3d u_W{Eigen::Vector3d::UnitX()};
  Eigen::Matrix3d R_WL{Eigen::Matrix3d::Identity()};  // orientation of the striking link
};
StrikeFrame strike_frame(const ExperimentConfig& cfg, const Robot& robot, const Eigen::VectorXd& q_contact);

}  // namespace mrms::collide
