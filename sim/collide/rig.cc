#include "sim/collide/rig.h"

#include "sim/collide/body_region_rig.h"
#include "sim/collide/pendulum_rig.h"

namespace mrms::collide {

Rig build_rig(const ExperimentConfig& cfg, const Robot& robot, const Eigen::VectorXd& q_contact) {
  return is_body_region(cfg.target.kind) ? build_body_region_rig(cfg, robot, q_contact)
                                         : build_pendulum_rig(cfg, robot, q_contact);
}

StrikeFrame strike_frame(const ExperimentConfig& cfg, const Robot& robot, const Eigen::VectorXd& q_contact) {
  StrikeFrame f;
  f.poi = robot.point(cfg.strike.point);
  RobotKinematics kin(robot);
  kin.set_posture(q_contact);
  f.p_W = kin.point_position_W(f.poi);
  f.R_WL = kin.link_pose_W(f.poi).linear();
  f.u_W = cfg.strike.direction_mode == DirectionMode::kToolZ ? Eigen::Vector3d(f.R_WL.col(2)) : cfg.strike.direction_W;
  f.u_W.normalize();
  return f;
}

}  // namespace mrms::collide
