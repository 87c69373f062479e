#include "src/metrics/chain_dynamics.h"

namespace mrms {
namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& w) {
  Eigen::Matrix3d S;
  S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return S;
}

// velocity of a point p fixed in the frame of dof j's child, per unit q_k
Eigen::Vector3d point_rate(const ChainSnapshot& c, int k, const Eigen::Vector3d& p) {
  const auto& dk = c.dofs[k];
  return dk.prismatic ? dk.axis_W : Eigen::Vector3d(dk.axis_W.cross(p - dk.anchor_W));
}

}  // namespace

bool ChainSnapshot::moves(int k, int j) const {
  for (int a = j; a >= 0; a = dofs[a].parent) {
    if (a == k) return true;
  }
  return false;
}

void chain_point_jacobian(const ChainSnapshot& c, int last_dof, const Eigen::Vector3d& p_W, Matrix3Xd* J_v,
                          Matrix3Xd* J_w) {
  const int n = static_cast<int>(c.dofs.size());
  J_v->setZero(3, n);
  J_w->setZero(3, n);
  for (int j = last_dof; j >= 0; j = c.dofs[j].parent) {
    J_v->col(j) = point_rate(c, j, p_W);
    if (!c.dofs[j].prismatic) J_w->col(j) = c.dofs[j].axis_W;
  }
}

void chain_point_jacobian_derivative(const ChainSnapshot& c, int last_dof, const Eigen::Vector3d& p_W, int k,
                                     Matrix3Xd* dJ_v, Matrix3Xd* dJ_w) {
  const int n = static_cast<int>(c.dofs.size());
  dJ_v->setZero(3, n);
  dJ_w->setZero(3, n);
  if (last_dof < 0 || !c.moves(k, last_dof)) return;  // q_k does not move the point
  const auto& dk = c.dofs[k];
  const Eigen::Vector3d dp = point_rate(c, k, p_W);
  for (int j = last_dof; j >= 0; j = c.dofs[j].parent) {
    const auto& dj = c.dofs[j];
    // q_k rotates/translates dof j's axis and anchor only if k is a strict ancestor of j
    const bool strict = j != k && c.moves(k, j);
    Eigen::Vector3d dz = Eigen::Vector3d::Zero(), danchor = Eigen::Vector3d::Zero();
    if (strict) {
      if (!dk.prismatic) dz = dk.axis_W.cross(dj.axis_W);
      danchor = point_rate(c, k, dj.anchor_W);
    }
    if (dj.prismatic) {
      dJ_v->col(j) = dz;
    } else {
      dJ_v->col(j) = dz.cross(p_W - dj.anchor_W) + dj.axis_W.cross(dp - danchor);
      dJ_w->col(j) = dz;
    }
  }
}

Eigen::MatrixXd chain_mass_matrix(const ChainSnapshot& c) {
  const int n = static_cast<int>(c.dofs.size());
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  Matrix3Xd Jc, Jw;
  for (const auto& b : c.bodies) {
    if (b.last_dof < 0) continue;
    chain_point_jacobian(c, b.last_dof, b.com_W, &Jc, &Jw);
    M += b.mass_kg * Jc.transpose() * Jc + Jw.transpose() * b.inertia_W * Jw;
  }
  for (int j = 0; j < n; ++j) M(j, j) += c.dofs[j].armature;
  return M;
}

Eigen::MatrixXd chain_mass_matrix_derivative(const ChainSnapshot& c, int k) {
  const int n = static_cast<int>(c.dofs.size());
  Eigen::MatrixXd dM = Eigen::MatrixXd::Zero(n, n);
  Matrix3Xd Jc, Jw, dJc, dJw;
  for (const auto& b : c.bodies) {
    if (b.last_dof < 0 || !c.moves(k, b.last_dof)) continue;
    chain_point_jacobian(c, b.last_dof, b.com_W, &Jc, &Jw);
    chain_point_jacobian_derivative(c, b.last_dof, b.com_W, k, &dJc, &dJw);
    const Eigen::MatrixXd t = b.mass_kg * dJc.transpose() * Jc + dJw.transpose() * b.inertia_W * Jw;
    dM += t + t.transpose();
    // a hinge k rotates the body: d(R I R^T)/dq_k = [z_k]x I - I [z_k]x
    if (!c.dofs[k].prismatic) {
      const Eigen::Matrix3d S = skew(c.dofs[k].axis_W);
      dM += Jw.transpose() * (S * b.inertia_W - b.inertia_W * S) * Jw;
    }
  }
  return dM;
}

namespace {

// velocity of a point p that dof j's parent frame carries (moved by j's strict ancestors),
// for joint velocities v
Eigen::Vector3d carried_velocity(const ChainSnapshot& c, int j, const Eigen::Vector3d& p, const Eigen::VectorXd& v) {
  Eigen::Vector3d vel = Eigen::Vector3d::Zero();
  for (int k = c.dofs[j].parent; k >= 0; k = c.dofs[k].parent) vel += v[k] * point_rate(c, k, p);
  return vel;
}

// angular velocity of dof j's parent frame for joint velocities v
Eigen::Vector3d carried_rotation(const ChainSnapshot& c, int j, const Eigen::VectorXd& v) {
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  for (int k = c.dofs[j].parent; k >= 0; k = c.dofs[k].parent)
    if (!c.dofs[k].prismatic) w += v[k] * c.dofs[k].axis_W;
  return w;
}

}  // namespace

void chain_point_jacobian_directional_derivative(const ChainSnapshot& c, int last_dof, const Eigen::Vector3d& p_W,
                                                 const Eigen::VectorXd& v, Matrix3Xd* dJ_v, Matrix3Xd* dJ_w) {
  const int n = static_cast<int>(c.dofs.size());
  dJ_v->setZero(3, n);
  dJ_w->setZero(3, n);
  if (last_dof < 0) return;
  // the point's own velocity: every dof from last_dof to the root moves it
  Eigen::Vector3d dp = Eigen::Vector3d::Zero();
  for (int k = last_dof; k >= 0; k = c.dofs[k].parent) dp += v[k] * point_rate(c, k, p_W);
  for (int j = last_dof; j >= 0; j = c.dofs[j].parent) {
    const auto& dj = c.dofs[j];
    const Eigen::Vector3d dz = carried_rotation(c, j, v).cross(dj.axis_W);
    if (dj.prismatic) {
      dJ_v->col(j) = dz;
    } else {
      const Eigen::Vector3d danchor = carried_velocity(c, j, dj.anchor_W, v);
      dJ_v->col(j) = dz.cross(p_W - dj.anchor_W) + dj.axis_W.cross(dp - danchor);
      dJ_w->col(j) = dz;
    }
  }
}

Eigen::MatrixXd chain_mass_matrix_directional_derivative(const ChainSnapshot& c, const Eigen::VectorXd& v) {
  const int n = static_cast<int>(c.dofs.size());
  return chain_mass_matrix_directional_derivative(c, v, Eigen::MatrixXd::Identity(n, n));
}

Eigen::MatrixXd chain_mass_matrix_directional_derivative(const ChainSnapshot& c, const Eigen::VectorXd& v,
                                                         const Eigen::MatrixXd& P) {
  const Eigen::Index k = P.cols();
  Eigen::MatrixXd dM = Eigen::MatrixXd::Zero(k, k);
  Matrix3Xd Jc, Jw, dJc, dJw;
  for (const auto& b : c.bodies) {
    if (b.last_dof < 0) continue;
    chain_point_jacobian(c, b.last_dof, b.com_W, &Jc, &Jw);
    chain_point_jacobian_directional_derivative(c, b.last_dof, b.com_W, v, &dJc, &dJw);
    // M = sum m Jc^T Jc + Jw^T I Jw, seen through P: A = Jc P, B = Jw P (3 x k each)
    const Eigen::Matrix3Xd A = Jc * P, dA = dJc * P, B = Jw * P, dB = dJw * P;
    const Eigen::MatrixXd t = b.mass_kg * dA.transpose() * A + dB.transpose() * b.inertia_W * B;
    dM += t + t.transpose();
    // the body turns with omega = J_w v: d(R I R^T) = [omega]x I - I [omega]x
    const Eigen::Matrix3d S = skew(Jw * v);
    dM += B.transpose() * (S * b.inertia_W - b.inertia_W * S) * B;
  }
  return dM;
}

}  // namespace mrms
