#pragma once
// Mass properties of rigid parts fixed in one body, and their combination: the one place
// where welded URDF links (urdf_to_mjcf.h) and a scene's composite bodies (the pendulum
// rig's plate and cover) get their mass, centre of mass and inertia.

#include <Eigen/Core>
#include <vector>

namespace mrms {

struct MassPart {
  double mass_kg{0.0};
  Eigen::Vector3d com_B{Eigen::Vector3d::Zero()};              // centre of mass in the body frame B [m]
  Eigen::Matrix3d inertia_B{Eigen::Matrix3d::Zero()};          // about com_B, axes of B [kg m^2]
};

// The parts as one: total mass, common centre of mass, inertia about it by the
// parallel-axis theorem (Featherstone 2008, sec. 2.13). One part is returned as it is (no
// round trip through the sums). Expects at least one part of positive total mass.
MassPart combine_mass_parts(const std::vector<MassPart>& parts);

// Principal moments of a symmetric inertia tensor, ascending [kg m^2].
Eigen::Vector3d principal_moments(const Eigen::Matrix3d& inertia);

// True when ascending principal moments m are those of a body: m1 >= 0 and the triangle
// inequality m1 + m2 >= m3, each to `tolerance` of their sum (rounded data sits on the
// boundary of a thin rod or a flat plate). Both robot routes (URDF and MJCF) check every
// inertia they are given with it.
bool is_body_inertia(const Eigen::Vector3d& m_ascending, double tolerance);

}  // namespace mrms
