#pragma once
// The commanded motion: a straight Cartesian approach of the striking point along u_W at
// constant orientation, with a minimum-jerk (quintic) speed ramp from rest to v_r, a cruise
// at v_r, first contact at t_contact (path coordinate s = 0, joint posture exactly
// q_contact) and the same straight motion continued after contact (the commanded path goes
// on into the plate, as a position-controlled robot's would).
//
// The joint path q(s) is found by differential inverse kinematics on the 6-D point Jacobian,
// integrated with RK4 from s = 0 (q = q_contact) backwards to the start and forwards past
// contact, with a null-space term k_null (q_contact - q) that holds the self-motion at the
// contact posture:  dq/ds = J^+ [u; 0] + (I - J^+ J) k_null (q_contact - q), with J^+ the
// pseudoinverse weighted away from joint limits (q_min has joint 2 at 2.8 mrad from its
// limit, and the plain pseudoinverse drives it through the limit within 1 mm of approach).

#include <Eigen/Core>
#include <vector>

#include "src/robot/robot.h"

namespace mrms::collide {

struct ApproachParams {
  double v_mps{0.3};                 // cruise speed v_r
  double acceleration_time_s{0.2};   // ramp 0 -> v_r
  double cruise_time_s{0.1};         // at v_r before contact
  double after_contact_s{0.06};      // commanded beyond first contact
  double ik_step_m{1e-4};            // RK4 step in s
  double null_gain_per_m{20.0};      // k_null
  double limit_margin_rad{0.05};     // joint-limit weighting of the pseudoinverse
};

struct JointReference {
  Eigen::VectorXd q, qd, qdd;  // [rad], [rad/s], [rad/s^2]
  double s_m{0.0}, v_mps{0.0}, a_mps2{0.0};
};

class ApproachTrajectory {
 public:
  // Precomputes the joint path. Throws InputError if the path meets a singularity (the 6-D
  // Jacobian loses rank) or leaves the joint limits.
  ApproachTrajectory(const Robot& robot, const PointOfInterest& poi, const Eigen::VectorXd& q_contact,
                     const Eigen::Vector3d& u_W, const ApproachParams& p);

  double contact_time_s() const { return t_contact_; }
  double end_time_s() const { return t_contact_ + p_.after_contact_s; }
  double start_distance_m() const { return -s0_; }
  // Path coordinate, speed and acceleration along u at time t [m, m/s, m/s^2].
  void path(double t, double* s, double* v, double* a) const;
  // Joint reference at time t (clamped to [0, end_time_s()]).
  void reference(double t, JointReference* out) const;
  // Largest deviation of the IK path from the straight line [m] (a check of the integration).
  double max_path_error_m() const { return max_path_error_m_; }

 private:
  ApproachParams p_;
  double t_contact_{0.0}, s0_{0.0}, s_end_{0.0};
  int n_{0};
  std::vector<Eigen::VectorXd> q_, dq_, ddq_;  // on the grid s_k = s0 + k h
  double max_path_error_m_{0.0};
};

}  // namespace mrms::collide
