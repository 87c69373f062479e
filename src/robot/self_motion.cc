#include "src/robot/self_motion.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "src/common/errors.h"

namespace mrms {
namespace {
constexpr double kPi = 3.14159265358979323846;
// DH vs. URDF agreement required to trust the closed form on this robot. The shipped URDF
// writes pi/2 to 17 digits, so the two agree to round-off (~1e-12); 1e-7 leaves room for
// URDFs printed with fewer digits (1.570796327 is 2e-10 rad off) and still rejects any
// real difference in geometry (a different arm or TCP differs by millimetres)
constexpr double kModelTol = 1e-7;
}  // namespace

PandaSelfMotion::PandaSelfMotion(const Robot& robot, const SelfMotionOptions& options) : options_(options) {
  if (options_.q7_samples < 2) {
    throw InputError("q7 samples: expected an integer >= 2, got " + std::to_string(options_.q7_samples));
  }
  if (!(options_.duplicate_tol_rad >= 0.0)) throw InputError("duplicate tolerance: expected >= 0 rad");
  if (robot.dof() != 7 || robot.joints().size() != 7) {
    throw InputError("self-motion enumeration needs the 7-joint Panda, got a robot with " +
                     std::to_string(robot.dof()) + " degrees of freedom");
  }
  for (int i = 0; i < 7; ++i) {
    const JointInfo& j = robot.joints()[static_cast<size_t>(i)];
    if (j.prismatic) throw InputError("self-motion enumeration: joint '" + j.name + "' is prismatic, expected a hinge");
    lower_[i] = j.limited ? j.lower : -kPi;
    upper_[i] = j.limited ? j.upper : kPi;
  }
  tcp_offset_F_ = robot.options().tcp_offset_F;
  // the closed form is the Panda's: check the robot against it at a few postures
  RobotKinematics kin(robot);
  const PointOfInterest flange = robot.point("flange");
  const double test_q[3][7] = {{0, 0, 0, -1.5, 0, 1.5, 0},
                               {1.81, -1.76, -0.75, -2.43, -2.35, 1.86, -2.27},
                               {-0.7, 0.4, 1.1, -0.9, 2.0, 0.3, 1.2}};
  for (const auto& row : test_q) {
    const Vector7d q = Eigen::Map<const Vector7d>(row);
    kin.set_posture(q);
    const PoseError e = pose_error(kin.link_pose_W(flange), panda_flange_pose_W(dh_, q));
    if (e.position_m > kModelTol || e.rotation_rad > kModelTol) {
      throw InputError("self-motion enumeration: the robot's flange pose differs from the Panda DH model by " +
                       std::to_string(e.position_m) + " m / " + std::to_string(e.rotation_rad) +
                       " rad (more than 1e-7); the closed-form inverse kinematics supports the Panda only");
    }
  }
}

double PandaSelfMotion::q7_at(int index) const {
  const int n = options_.q7_samples;
  return lower_[6] + (upper_[6] - lower_[6]) * static_cast<double>(index) / static_cast<double>(n - 1);
}

Eigen::Isometry3d PandaSelfMotion::flange_pose_W(const EndEffectorPose& pose) const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = pose.R_WF;
  T.translation() = pose.p_tcp_W - pose.R_WF * tcp_offset_F_;
  return T;
}

bool PandaSelfMotion::fit_to_limits(Vector7d* q) const {
  for (int i = 0; i < 7; ++i) {
    bool found = false;
    for (const double shift : {0.0, 2.0 * kPi, -2.0 * kPi}) {
      const double v = (*q)[i] + shift;
      if (v >= lower_[i] && v <= upper_[i]) {
        (*q)[i] = v;
        found = true;
        break;
      }
    }
    if (!found) return false;
  }
  return true;
}

std::vector<SelfMotionConfiguration> PandaSelfMotion::solve_at_q7(const EndEffectorPose& pose, double q7) const {
  std::vector<SelfMotionConfiguration> out;
  for (const PandaIkSolution& s : panda_ik_fixed_q7(dh_, flange_pose_W(pose), q7)) {
    SelfMotionConfiguration c;
    c.q = s.q;
    c.branch = s.branch;
    if (!fit_to_limits(&c.q)) continue;
    bool duplicate = false;
    for (const auto& o : out) duplicate = duplicate || (o.q - c.q).cwiseAbs().maxCoeff() <= options_.duplicate_tol_rad;
    if (!duplicate) out.push_back(c);
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.branch < b.branch; });
  return out;
}

std::vector<SelfMotionConfiguration> PandaSelfMotion::enumerate(const EndEffectorPose& pose) const {
  std::vector<SelfMotionConfiguration> out;
  for (int i = 0; i < options_.q7_samples; ++i) {
    for (SelfMotionConfiguration& c : solve_at_q7(pose, q7_at(i))) {
      c.q7_index = i;
      out.push_back(c);
    }
  }
  return out;
}

EndEffectorPose end_effector_pose(RobotKinematics& kin, const Eigen::VectorXd& q) {
  const Robot& robot = kin.robot();
  const PointOfInterest tcp = robot.point("tcp");
  kin.set_posture(q);
  EndEffectorPose pose;
  pose.p_tcp_W = kin.point_position_W(tcp);
  pose.R_WF = kin.link_pose_W(tcp).linear();
  return pose;
}

}  // namespace mrms
