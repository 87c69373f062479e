#include "src/metrics/mass_properties.h"

#include <algorithm>
#include <cmath>

#include "src/common/errors.h"
#include "src/metrics/symmetric_eigen3.h"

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

Eigen::Vector3d principal_moments(const Eigen::Matrix3d& inertia) {
  Eigen::Vector3d m;
  Eigen::Matrix3d V;
  symmetric_eigen_3x3(0.5 * (inertia + inertia.transpose()), &m, &V);
  std::sort(m.data(), m.data() + 3);
  return m;
}

bool is_body_inertia(const Eigen::Vector3d& m, double tolerance) {
  const double tol = tolerance * std::abs(m.sum());
  return m.allFinite() && m[0] >= -tol && m[0] + m[1] >= m[2] - tol;
}

}  // namespace mrms
