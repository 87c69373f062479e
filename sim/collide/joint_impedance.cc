#include "sim/collide/joint_impedance.h"

#include <algorithm>

namespace mrms::collide {

bool JointImpedance::apply(const mjModel* m, mjData* d, const JointReference& ref) {
  const int n = static_cast<int>(p_.K_Nm_per_rad.size());
  if (static_cast<int>(vec_.size()) != m->nv) {
    vec_.assign(m->nv, 0.0);
    res_.assign(m->nv, 0.0);
  }
  if (p_.feedforward) {
    // M qdd_d on the robot block (the robot and the pendulum are separate trees: M is block diagonal)
    std::fill(vec_.begin(), vec_.end(), 0.0);
    for (int i = 0; i < n; ++i) vec_[i] = ref.qdd[i];
    mj_mulM(m, d, res_.data(), vec_.data());
  }
  bool clamped = false;
  for (int i = 0; i < n; ++i) {
    double tau = p_.K_Nm_per_rad[i] * (ref.q[i] - d->qpos[i]) + p_.D_Nms_per_rad[i] * (ref.qd[i] - d->qvel[i]);
    if (p_.feedforward) tau += res_[i] + d->qfrc_bias[i];
    if (p_.tau_max_Nm.size() == n && p_.tau_max_Nm[i] > 0.0 && std::abs(tau) > p_.tau_max_Nm[i]) {
      tau = std::clamp(tau, -p_.tau_max_Nm[i], p_.tau_max_Nm[i]);
      clamped = true;
    }
    d->qfrc_applied[i] = tau;
  }
  return clamped;
}

}  // namespace mrms::collide
