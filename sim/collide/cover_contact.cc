#include "sim/collide/cover_contact.h"

namespace mrms::collide {
namespace {

using RowMat3 = Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>;

Eigen::Vector3d body_pos(const mjData* d, int b) { return Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * b); }
Eigen::Matrix3d body_rot(const mjData* d, int b) { return Eigen::Map<const RowMat3>(d->xmat + 9 * b); }

void add_wrench(mjData* d, int b, const Eigen::Vector3d& f_W, const Eigen::Vector3d& p_W) {
  // xfrc_applied acts at the body's centre of mass (xipos): move the force there
  const Eigen::Vector3d c = Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * b);
  const Eigen::Vector3d t = (p_W - c).cross(f_W);
  for (int i = 0; i < 3; ++i) {
    d->xfrc_applied[6 * b + i] += f_W[i];
    d->xfrc_applied[6 * b + 3 + i] += t[i];
  }
}

}  // namespace

Eigen::Vector3d point_velocity_W(const mjModel* m, const mjData* d, int body, const Eigen::Vector3d& p_W) {
  mjtNum v6[6];
  mj_objectVelocity(m, d, mjOBJ_BODY, body, v6, 0);  // [omega; v] at xpos, world axes
  const Eigen::Vector3d w(v6[0], v6[1], v6[2]), v(v6[3], v6[4], v6[5]);
  return v + w.cross(p_W - body_pos(d, body));
}

CoverContactState CoverContact::update(const mjModel* m, mjData* d) const {
  for (int i = 0; i < 6; ++i) {
    d->xfrc_applied[6 * g_.impactor_body + i] = 0.0;
    d->xfrc_applied[6 * g_.plate_body + i] = 0.0;
  }
  return accumulate(m, d);
}

CoverContactState CoverContactSet::update(const mjModel* m, mjData* d) {
  for (const auto& p : parts_) {
    for (int i = 0; i < 6; ++i) {
      d->xfrc_applied[6 * p.geometry().impactor_body + i] = 0.0;
      d->xfrc_applied[6 * p.geometry().plate_body + i] = 0.0;
    }
  }
  states_.resize(parts_.size());
  CoverContactState total;
  for (size_t k = 0; k < parts_.size(); ++k) {
    states_[k] = parts_[k].accumulate(m, d);
    const CoverContactState& s = states_[k];
    if (k == 0 || s.delta_m > total.delta_m) {
      const double f = total.force_N;
      const bool out = total.outside_cover;
      total = s;
      total.force_N = f;
      total.outside_cover = out;
    }
    total.force_N += s.force_N;
    total.outside_cover = total.outside_cover || s.outside_cover;
  }
  return total;
}

CoverContactState CoverContact::accumulate(const mjModel* m, mjData* d) const {
  CoverContactState s;
  const Eigen::Matrix3d R_P = body_rot(d, g_.plate_body);
  const Eigen::Vector3d n_W = R_P * g_.normal_out_P;
  const Eigen::Vector3d c_W = body_pos(d, g_.plate_body) + R_P * g_.surface_point_P;
  const Eigen::Vector3d s_W = body_pos(d, g_.impactor_body) + body_rot(d, g_.impactor_body) * g_.sphere_centre_B;
  const double height = (s_W - c_W).dot(n_W);  // sphere centre above the cover surface
  s.normal_out_W = n_W;
  s.delta_m = g_.sphere_radius_m - height;
  const Eigen::Vector3d lateral = (s_W - c_W) - height * n_W;
  s.point_W = s_W - height * n_W;  // foot of the centre on the surface
  if (s.delta_m <= 0.0) return s;
  // the cover is square in the plate's x-y plane (normal_out_P is the plate z axis)
  const Eigen::Vector3d lat_P = R_P.transpose() * lateral;
  if (std::abs(lat_P.x()) > g_.half_side_m || std::abs(lat_P.y()) > g_.half_side_m) {
    s.outside_cover = true;
    return s;
  }
  const Eigen::Vector3d v_rel = point_velocity_W(m, d, g_.impactor_body, s.point_W) -
                                point_velocity_W(m, d, g_.plate_body, s.point_W);
  s.delta_dot_mps = -v_rel.dot(n_W);
  s.force_N = law_.force_N(s.delta_m, s.delta_dot_mps);
  if (s.force_N > 0.0) {
    add_wrench(d, g_.plate_body, -s.force_N * n_W, s.point_W);
    add_wrench(d, g_.impactor_body, s.force_N * n_W, s.point_W);
  }
  return s;
}

}  // namespace mrms::collide
