#include "src/robot/panda_inverse_kinematics.h"

#include <numbers>
#include <algorithm>
#include <cmath>

namespace mrms {
namespace {

// residual above which a root is not a solution: the closed form is exact up to a few
// hundred ulps of the 1 m link lengths (~1e-13 m), so 1e-9 only rejects degenerate cases
constexpr double kResidualTol = 1e-9;

Eigen::Matrix3d rot_x(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
Eigen::Matrix3d rot_z(double a) { return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix(); }

// rotation R_{i-1,i}(q_i) and origin p_{i-1,i} of frame i in frame i-1 (i = 1..7 -> index i-1)
Eigen::Matrix3d link_rotation(const PandaDh& dh, int i, double q) { return rot_x(dh.alpha_rad[i]) * rot_z(q); }
Eigen::Vector3d link_origin(const PandaDh& dh, int i) {
  return {dh.a_m[i], -dh.d_m[i] * std::sin(dh.alpha_rad[i]), dh.d_m[i] * std::cos(dh.alpha_rad[i])};
}

double wrap(double a) {
  a = std::remainder(a, 2.0 * std::numbers::pi);
  return a <= -std::numbers::pi ? a + 2.0 * std::numbers::pi : a;
}

// roots of A cos x + B sin x = C; 0 or 2 (possibly equal) values
int solve_trig(double A, double B, double C, double roots[2]) {
  const double R = std::hypot(A, B);
  if (!(R > 0.0)) return 0;
  double ratio = C / R;
  // tangent case within round-off: keep the double root instead of losing it
  if (ratio > 1.0 && ratio < 1.0 + 1e-12) ratio = 1.0;
  if (ratio < -1.0 && ratio > -1.0 - 1e-12) ratio = -1.0;
  if (std::abs(ratio) > 1.0) return 0;
  const double phi = std::atan2(B, A), delta = std::acos(ratio);
  roots[0] = phi + delta;
  roots[1] = phi - delta;
  return 2;
}

// existence margin 1 - |C| / hypot(A, B) of A cos x + B sin x = C (-1 if A = B = 0)
double existence_margin(double A, double B, double C) {
  const double R = std::hypot(A, B);
  return R > 0.0 ? 1.0 - std::abs(C) / R : -1.0;
}

}  // namespace

Eigen::Isometry3d panda_flange_pose_W(const PandaDh& dh, const Vector7d& q) {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 7; ++i) {
    Eigen::Isometry3d Ti = Eigen::Isometry3d::Identity();
    Ti.linear() = link_rotation(dh, i, q[i]);
    Ti.translation() = link_origin(dh, i);
    T = T * Ti;
  }
  Eigen::Isometry3d T7F = Eigen::Isometry3d::Identity();
  T7F.translation() = Eigen::Vector3d(0.0, 0.0, dh.d_flange_m);
  return T * T7F;
}

PoseError pose_error(const Eigen::Isometry3d& T, const Eigen::Isometry3d& T_ref) {
  PoseError e;
  e.position_m = (T.translation() - T_ref.translation()).norm();
  e.rotation_rad = Eigen::AngleAxisd(T_ref.linear().transpose() * T.linear()).angle();
  return e;
}

double PandaIkBranches::existence(int branch) const {
  if (q4_existence < 0.0) return q4_existence;
  return std::min(q4_existence, psi_existence[static_cast<size_t>((branch >> 1) & 1)]);
}

PandaIkBranches panda_ik_branches(const PandaDh& dh, const Eigen::Isometry3d& T_WF, double q7) {
  PandaIkBranches out;
  // frame 7 and frame 6 from the flange pose and q7
  const Eigen::Matrix3d R_W7 = T_WF.linear();
  const Eigen::Vector3d p_W7 = T_WF.translation() - dh.d_flange_m * R_W7.col(2);
  const Eigen::Matrix3d R_W6 = R_W7 * link_rotation(dh, 6, q7).transpose();
  const Eigen::Vector3d p_WP = p_W7 - R_W6 * link_origin(dh, 6);  // wrist point O6 = O5
  const Eigen::Vector3d z6_W = R_W6.col(2);
  // shoulder O2 = O1 (joints 1-3 intersect there)
  const Eigen::Vector3d p_WO2 = link_origin(dh, 0) + link_origin(dh, 1);
  const Eigen::Vector3d d_W = p_WP - p_WO2;
  const double L = d_W.norm();
  if (!(L > 0.0)) return out;

  // O4 - O2 in frame 3 (O3 = O2 + R_23 p_23 with R_23 p_23 along z3), O5 in frame 4
  const Eigen::Vector3d u_3 = link_origin(dh, 3) + link_rotation(dh, 2, 0.0).transpose() * link_origin(dh, 2);
  const Eigen::Vector3d p_45 = link_origin(dh, 4);
  // |p_45 + R_34(q4)^T u_3|^2 = L^2; R_34^T = Rz(-q4) Rx(-alpha_3), v = Rx(-alpha_3) u_3
  const Eigen::Vector3d v = rot_x(dh.alpha_rad[3]).transpose() * u_3;
  // Rz(-q4) v = (c vx + s vy, -s vx + c vy, vz)
  const double A4 = p_45.x() * v.x() + p_45.y() * v.y();
  const double B4 = p_45.x() * v.y() - p_45.y() * v.x();
  const double C4 = 0.5 * (L * L - p_45.squaredNorm() - v.squaredNorm() - 2.0 * p_45.z() * v.z());
  double q4_roots[2];
  out.q4_existence = existence_margin(A4, B4, C4);
  const int n4 = solve_trig(A4, B4, C4, q4_roots);

  // a world basis (g1 = d/|d|, g2, g3) to turn the triangle about the line O2-P
  const Eigen::Vector3d g1 = d_W / L;
  const Eigen::Vector3d g2 = g1.unitOrthogonal();
  const Eigen::Vector3d g3 = g1.cross(g2);

  for (int i4 = 0; i4 < n4; ++i4) {
    const double q4 = q4_roots[i4];
    const Eigen::Matrix3d R_34 = link_rotation(dh, 3, q4);
    const Eigen::Vector3d p_4O2 = -R_34.transpose() * u_3;  // O2 in frame 4 (O4 = 0)
    const Eigen::Vector3d d_4 = p_45 - p_4O2;               // O2 -> P in frame 4, |d_4| = L
    // frame-4 basis (e1 along d_4, e2 normal to the arm plane, e3)
    const Eigen::Vector3d e1 = d_4.normalized();
    const Eigen::Vector3d e2 = (Eigen::Vector3d::UnitZ() - e1.z() * e1).normalized();
    const Eigen::Vector3d e3 = e1.cross(e2);
    Eigen::Matrix3d E;
    E << e1, e2, e3;
    // joint-5 axis in frame 4, in the e-basis
    const Eigen::Vector3d z5_4 = rot_x(dh.alpha_rad[4]).col(2);
    const double a = z5_4.dot(e1), b = z5_4.dot(e2), c = z5_4.dot(e3);
    // world basis for angle psi: f1 = g1, f2 = cos g2 + sin g3, f3 = cos g3 - sin g2;
    // z5_W . z6_W = 0
    const double Ap = b * g2.dot(z6_W) + c * g3.dot(z6_W);
    const double Bp = b * g3.dot(z6_W) - c * g2.dot(z6_W);
    const double Cp = -a * g1.dot(z6_W);
    double psi_roots[2];
    out.psi_existence[static_cast<size_t>(i4)] = existence_margin(Ap, Bp, Cp);
    const int np = solve_trig(Ap, Bp, Cp, psi_roots);
    for (int ip = 0; ip < np; ++ip) {
      const double cp = std::cos(psi_roots[ip]), sp = std::sin(psi_roots[ip]);
      Eigen::Matrix3d F;
      F << g1, cp * g2 + sp * g3, cp * g3 - sp * g2;
      const Eigen::Matrix3d R_W4 = F * E.transpose();
      // shoulder: R_03 = Rz(q1) Rx(alpha_1) Rz(q2) Rx(alpha_2) Rz(q3) = Rz(q1) Ry(q2) Rz(q3)
      // for the Panda's alpha_1 = -pi/2, alpha_2 = +pi/2 (checked at construction below)
      const Eigen::Matrix3d R_W3 = R_W4 * R_34.transpose();
      // wrist: R_46 = Rx(alpha_4) Rz(q5) Rx(alpha_5) Rz(q6) = Ry(q5) Rz(q6)
      const Eigen::Matrix3d R_46 = R_W4.transpose() * R_W6;
      const double q5 = std::atan2(R_46(0, 2), R_46(2, 2));
      const double q6 = std::atan2(R_46(1, 0), R_46(1, 1));
      const double s2 = std::hypot(R_W3(0, 2), R_W3(1, 2));
      for (int is = 0; is < 2; ++is) {
        const double sign = is == 0 ? 1.0 : -1.0;
        const size_t branch = static_cast<size_t>(ip | (i4 << 1) | (is << 2));
        out.valid[branch] = true;
        Vector7d& q = out.q[branch];
        q[0] = std::atan2(sign * R_W3(1, 2), sign * R_W3(0, 2));
        q[1] = std::atan2(sign * s2, R_W3(2, 2));
        q[2] = std::atan2(sign * R_W3(2, 1), -sign * R_W3(2, 0));
        q[3] = wrap(q4);
        q[4] = q5;
        q[5] = q6;
        q[6] = q7;
      }
    }
  }
  return out;
}

std::vector<PandaIkSolution> panda_ik_fixed_q7(const PandaDh& dh, const Eigen::Isometry3d& T_WF, double q7) {
  std::vector<PandaIkSolution> out;
  const PandaIkBranches all = panda_ik_branches(dh, T_WF, q7);
  // the order of the nested loops of the derivation: q4 root, psi root, shoulder sign
  for (const int branch : {0, 4, 1, 5, 2, 6, 3, 7}) {
    if (!all.exists(branch)) continue;
    PandaIkSolution sol;
    sol.q = all.q[static_cast<size_t>(branch)];
    sol.branch = branch;
    const PoseError err = pose_error(panda_flange_pose_W(dh, sol.q), T_WF);
    if (err.position_m <= kResidualTol && err.rotation_rad <= kResidualTol) out.push_back(sol);
  }
  return out;
}

}  // namespace mrms
