#include "src/metrics/mass_properties.h"

#include "src/common/errors.h"

namespace mrms {

MassPart combine_mass_parts(const std::vector<MassPart>& parts) {
  MRMS_CHECK(!parts.empty(), "combine_mass_parts: no parts");
  if (parts.size() == 1) return parts[0];
  MassPart t;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const MassPart& p : parts) {
    t.mass_kg += p.mass_kg;
    moment += p.mass_kg * p.com_B;
  }
  MRMS_CHECK(t.mass_kg > 0.0, "combine_mass_parts: total mass must be positive");
  t.com_B = moment / t.mass_kg;
  for (const MassPart& p : parts) {
    const Eigen::Vector3d d = p.com_B - t.com_B;
    t.inertia_B += p.inertia_B;
    t.inertia_B += p.mass_kg * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  }
  return t;
}

}  // namespace mrms
