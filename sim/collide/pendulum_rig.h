#pragma once
// The pendulum rig: an MJCF scene of the robot and a free pendulum (pivot, arm, additional
// load, 6-DoF F/T sensor body, collision plate with the cover), placed so that the striking
// point of the robot touches the cover's surface centre, with the plate normal along the
// direction of motion, exactly at the contact posture.
//
// Frames: W the robot base = world; P the pendulum frame (origin at the pivot, x_P the
// horizontal part of the direction of motion u_W, y_P = z_W x x_P the hinge axis, z_P = z_W);
// L the plate frame (origin at the cover surface centre, z_L = -u_W out of the cover).
//
// Contacts: the impactor/cover pair acts only through the cover law (cover_contact.h); the
// plate and cover geoms take no MuJoCo contact. The pendulum's arm, load and sensor geoms
// (contype 1, conaffinity 2) still collide with robot geoms (contype 2, conaffinity 1), and
// the replay reports any such contact.

#include <Eigen/Core>

#include "sim/collide/experiment_config.h"
#include "sim/collide/rig.h"
#include "src/robot/robot.h"

namespace mrms::collide {

// Builds and compiles the pendulum rig for the robot at q_contact (validated by the
// caller). Throws InputError for a direction of motion that is (nearly) vertical or an
// unknown point.
Rig build_pendulum_rig(const ExperimentConfig& cfg, const Robot& robot, const Eigen::VectorXd& q_contact);

}  // namespace mrms::collide
