#include "sim/collide/elastic_joints.h"

#include <algorithm>
#include <cmath>

namespace mrms::collide {

double ElasticJoints::apply(mjData* d) const {
  double max_deflection = 0.0;
  for (size_t i = 0; i < link_dof.size(); ++i) {
    const double deflection = d->qpos[rotor_qpos[i]] - d->qpos[link_qpos[i]];
    const double tau_s =
        stiffness_Nm_per_rad[i] * deflection + damping_Nms_per_rad[i] * (d->qvel[rotor_dof[i]] - d->qvel[link_dof[i]]);
    d->qfrc_applied[link_dof[i]] = tau_s;
    d->qfrc_applied[rotor_dof[i]] -= tau_s;
    max_deflection = std::max(max_deflection, std::abs(deflection));
  }
  return max_deflection;
}

}  // namespace mrms::collide
