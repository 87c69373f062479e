#pragma once
// The body-region rig: the robot and one ISO/TS 15066 body region (body_region.h) in one
// scene, the region's surface at the striking point at the contact posture with its normal
// along the direction of motion. The same Rig as the pendulum's (rig.h), so the
// Table I replay (replay.h) drives it unchanged: same controller, approach, robot physics.
//
// What differs from the pendulum: the target body is the region (its mass on a slide along
// u, or fixed when clamped), the law is the region's linear spring k_H, and the
// impactor spheres are not drawn (they take no MuJoCo contact in either rig; the contact
// is the law's, applied between the striking link and the region).

#include <Eigen/Core>

#include "sim/collide/experiment_config.h"
#include "sim/collide/rig.h"
#include "src/robot/robot.h"

namespace mrms::collide {

// Builds and compiles the rig for cfg.target (a body-region kind) at q_contact.
// Throws InputError for an unknown region or point.
Rig build_body_region_rig(const ExperimentConfig& cfg, const Robot& robot, const Eigen::VectorXd& q_contact);

}  // namespace mrms::collide
