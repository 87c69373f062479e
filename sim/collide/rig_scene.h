#pragma once
// The scene every collide rig shares, built from structured parts (mjcf_element.h): the
// robot's compiler settings, the simulation options, the off-screen buffer and headlight,
// one light, the robot's body tree (with what the rig adds to it), the rotors of elastic
// joints and the F/T sensor at the target's site "ft_site". A rig supplies its target's
// elements (the pendulum, a body region) and says whether the scene has the checker floor.
//
// Worldbody order (body ids follow it): light, robot bodies, floor, target, rotors.

#include <string>
#include <vector>

#include "sim/collide/experiment_config.h"
#include "sim/collide/rig.h"
#include "src/robot/mjcf_element.h"
#include "src/robot/urdf_to_mjcf.h"

namespace mrms::collide {

// Gravity of every rig [m/s^2], along -z_W.
inline constexpr double kRigGravity_mps2 = 9.81;

struct RigSceneParts {
  std::string model_name;                  // <mujoco model="...">
  double timestep_s{1e-3};                 // simulation.timestep_s
  bool floor{false};                       // checker floor and sky gradient (for renders)
  std::vector<MjcfElement> robot_bodies;   // the robot's body tree, with the rig's additions
  std::vector<MjcfElement> target;         // worldbody elements of the struck target
  std::vector<MjcfElement> rotors;         // elastic_rotor_bodies()
  std::vector<MjcfElement> after_worldbody;  // elements between </worldbody> and <sensor>
  // the F/T sensor at the target's site "ft_site" (false: a scene without a target, e.g. the
  // robot alone executing a motion, sim/motion/motion_execution.h)
  bool ft_sensor{true};
};

// An element of a scene: tag, attributes in writing order, children.
MjcfElement scene_element(const std::string& tag, std::vector<std::pair<std::string, std::string>> attributes,
                          std::vector<MjcfElement> children = {});

// The complete scene document of the parts.
MjcfElement rig_scene(const RigSceneParts& parts);
// rig_scene as MJCF text.
std::string rig_scene_mjcf(const RigSceneParts& parts);

// The robot's body tree as elements (an MJCF robot's, read back from its text).
std::vector<MjcfElement> robot_body_elements(const RobotMjcf& robot);

// Rotor bodies of the elastic joints (robot_physics.joint_elasticity), hinges rotor_1..
// rotor_n; none for rigid joints.
std::vector<MjcfElement> elastic_rotor_bodies(const ExperimentConfig& cfg, int n);

// Where the striking point meets the target's surface at the contact posture: the striking
// point itself, or, with several striking spheres, the front-most sphere's front point
// along u (laterally at the striking point).
Eigen::Vector3d struck_surface_point_W(const ExperimentConfig& cfg, const StrikeFrame& sf);

// The addresses every rig's compiled scene has: the rotor dofs of elastic joints, the F/T
// sensor's data, the striking body and point. Sets rig->robot_dof to robot_dof.
void find_scene_addresses(const ExperimentConfig& cfg, const StrikeFrame& sf, int robot_dof, Rig* rig);

}  // namespace mrms::collide
