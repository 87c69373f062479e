#include "sim/collide/joint_impedance.h"

#include <algorithm>
#include <cmath>

#include "src/common/errors.h"

namespace mrms::collide {

JointImpedanceParams rigid_impedance_params(const ControllerConfig& c, const Robot& robot, const Eigen::MatrixXd& M) {
  const int n = robot.dof();
  if (static_cast<int>(c.stiffness_Nm_per_rad.size()) != n)
    throw InputError("controller.stiffness_Nm_per_rad: expected " + std::to_string(n) + " values (one per joint), got " +
                     std::to_string(c.stiffness_Nm_per_rad.size()));
  JointImpedanceParams jp;
  jp.K_Nm_per_rad = Eigen::Map<const Eigen::VectorXd>(c.stiffness_Nm_per_rad.data(), n);
  jp.D_Nms_per_rad.resize(n);
  jp.tau_max_Nm = Eigen::VectorXd::Zero(n);
  for (int i = 0; i < n; ++i) {
    jp.D_Nms_per_rad[i] = 2.0 * c.damping_ratio * std::sqrt(jp.K_Nm_per_rad[i] * M(i, i));
    if (c.clamp_torque) jp.tau_max_Nm[i] = robot.joints()[static_cast<size_t>(i)].effort_limit;
  }
  jp.feedforward = c.feedforward;
  return jp;
}

bool JointImpedance::compute(const mjModel* m, const mjData* d, const JointReference& ref, Eigen::VectorXd* tau_Nm) {
  const int n = static_cast<int>(p_.K_Nm_per_rad.size());
  if (static_cast<int>(vec_.size()) != m->nv) {
    vec_.assign(m->nv, 0.0);
    res_.assign(m->nv, 0.0);
  }
  if (p_.feedforward) {
    // M qdd_d on the robot block (the robot, the pendulum and the rotors are separate
    // trees: M is block diagonal, the rotor rows stay zero)
    std::fill(vec_.begin(), vec_.end(), 0.0);
    for (int i = 0; i < n; ++i) vec_[i] = ref.qdd[i];
    mj_mulM(m, d, res_.data(), vec_.data());
  }
  tau_Nm->resize(n);
  bool clamped = false;
  const bool el = elastic();
  for (int i = 0; i < n; ++i) {
    double tau;
    if (!el) {
      tau = p_.K_Nm_per_rad[i] * (ref.q[i] - d->qpos[i]) + p_.D_Nms_per_rad[i] * (ref.qd[i] - d->qvel[i]);
      if (p_.feedforward) tau += res_[i] + d->qfrc_bias[i];
    } else {
      const double ff_link = p_.feedforward ? res_[i] + d->qfrc_bias[i] : 0.0;
      const double theta_d = ref.q[i] + ff_link / p_.joint_stiffness_Nm_per_rad[i];
      tau = p_.K_Nm_per_rad[i] * (theta_d - d->qpos[p_.rotor_qpos[i]]) +
            p_.D_Nms_per_rad[i] * (ref.qd[i] - d->qvel[p_.rotor_dof[i]]) + ff_link;
      if (p_.feedforward) tau += p_.rotor_inertia_kgm2[i] * ref.qdd[i];
    }
    if (p_.tau_max_Nm.size() == n && p_.tau_max_Nm[i] > 0.0 && std::abs(tau) > p_.tau_max_Nm[i]) {
      tau = std::clamp(tau, -p_.tau_max_Nm[i], p_.tau_max_Nm[i]);
      clamped = true;
    }
    (*tau_Nm)[i] = tau;
  }
  return clamped;
}

void JointImpedance::write(mjData* d, const Eigen::VectorXd& tau_Nm) const {
  const int n = static_cast<int>(tau_Nm.size());
  for (int i = 0; i < n; ++i) d->qfrc_applied[elastic() ? p_.rotor_dof[i] : i] = tau_Nm[i];
}

bool JointImpedance::apply(const mjModel* m, mjData* d, const JointReference& ref) {
  const bool clamped = compute(m, d, ref, &tau_);
  write(d, tau_);
  return clamped;
}

}  // namespace mrms::collide
