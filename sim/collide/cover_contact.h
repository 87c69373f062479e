#pragma once
// Applies the cover law between a spherical impactor and the cover's plane inside a MuJoCo
// simulation, in place of MuJoCo's (acceleration-normalised) soft contact.
//
// Use between mj_step1 (positions and velocities are current) and mj_step2: update()
// measures the penetration of the sphere into the cover plane geometrically, evaluates the
// law, and writes equal and opposite wrenches into xfrc_applied of the two bodies (at
// their centres of mass, with the moment of the contact point). Forces in xfrc_applied enter
// cfrc_ext, so MuJoCo force/torque sensors see them like a real sensor does.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <mujoco/mujoco.h>

#include <vector>

#include "sim/collide/cover_law.h"

namespace mrms::collide {

struct CoverContactGeometry {
  int impactor_body{-1};
  Eigen::Vector3d sphere_centre_B{Eigen::Vector3d::Zero()};  // in the impactor body frame [m]
  double sphere_radius_m{0.0125};
  int plate_body{-1};
  Eigen::Vector3d surface_point_P{Eigen::Vector3d::Zero()};   // cover surface centre, plate frame [m]
  Eigen::Vector3d normal_out_P{0.0, 0.0, 1.0};               // unit, out of the cover: the plate z axis
  double half_side_m{0.05};                                   // square cover in the plate x-y plane [m]
};

struct CoverContactState {
  double delta_m{0.0};         // penetration (> 0 in contact)
  double delta_dot_mps{0.0};   // penetration rate (> 0 compressing)
  double force_N{0.0};         // law output, pushes the plate along -normal_out
  bool outside_cover{false};   // the sphere is over the plate but laterally off the cover
  Eigen::Vector3d point_W{Eigen::Vector3d::Zero()};
  Eigen::Vector3d normal_out_W{Eigen::Vector3d::Zero()};
};

class CoverContact {
 public:
  CoverContact(const CoverLaw& law, const CoverContactGeometry& g) : law_(law), g_(g) {}
  // Computes the contact and adds its wrenches to d->xfrc_applied (clears those two rows
  // first). Needs d->xpos, xmat, xipos and cvel current (after mj_step1 / mj_forward).
  CoverContactState update(const mjModel* m, mjData* d) const;
  // Same without clearing: adds to what is in xfrc_applied (several impactors on one body).
  CoverContactState accumulate(const mjModel* m, mjData* d) const;
  const CoverLaw& law() const { return law_; }
  const CoverContactGeometry& geometry() const { return g_; }

 private:
  CoverLaw law_;
  CoverContactGeometry g_;
};

// Several impactor spheres (fingertips, hand body) of one robot body against one cover,
// each with its own law (the law depends on the sphere radius). The wrenches add up.
class CoverContactSet {
 public:
  CoverContactSet() = default;
  void add(const CoverLaw& law, const CoverContactGeometry& g) { parts_.emplace_back(law, g); }
  // Clears the rows of the bodies involved, then applies every part. The summary state has
  // the total force, the deepest part's penetration, rate and foot point, and
  // outside_cover if any part is off the cover; per-part states in parts_state().
  CoverContactState update(const mjModel* m, mjData* d);
  const std::vector<CoverContactState>& parts_state() const { return states_; }
  const std::vector<CoverContact>& parts() const { return parts_; }

 private:
  std::vector<CoverContact> parts_;
  std::vector<CoverContactState> states_;
};

// Velocity [m/s] in world of the point p_W fixed to body b (needs cvel current).
Eigen::Vector3d point_velocity_W(const mjModel* m, const mjData* d, int body, const Eigen::Vector3d& p_W);

}  // namespace mrms::collide
