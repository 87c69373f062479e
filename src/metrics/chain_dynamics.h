#pragma once
// Joint-space inertia, point Jacobians and their derivatives with respect to q for a
// kinematic tree of hinge and slide joints, from a snapshot of the tree at a posture.
//
// This is the second route to M(q) and J(q) (the first is MuJoCo's CRB), and the route to
// dM/dq and dJ/dq that the MRM gradient needs. It uses the classical identities
// (e.g. Featherstone 2008, ch. 2; Siciliano et al. 2009, sec. 3.1):
//   M = sum_b m_b Jc_b^T Jc_b + Jw_b^T I_b Jw_b + diag(armature),
//   dz_j/dq_k = z_k x z_j, do_j/dq_k = z_k x (o_j - o_k) for a hinge k that is a strict
//   ancestor of j, and dp/dq_k = z_k x (p - o_k) for a point p moved by hinge k.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

namespace mrms {

using Matrix3Xd = Eigen::Matrix<double, 3, Eigen::Dynamic>;

// The tree at one posture, all in the world frame W.
struct ChainSnapshot {
  struct Dof {
    Eigen::Vector3d axis_W;    // unit joint axis
    Eigen::Vector3d anchor_W;  // a point on the axis [m]
    bool prismatic{false};
    int parent{-1};            // parent dof in the tree, -1 at the root
    double armature{0.0};      // rotor inertia [kg m^2] or [kg]
  };
  struct Body {
    double mass_kg{0.0};
    Eigen::Vector3d com_W;           // centre of mass [m]
    Eigen::Matrix3d inertia_W;       // about the com, world axes [kg m^2]
    int last_dof{-1};                // innermost dof that moves the body (-1: fixed)
  };
  std::vector<Dof> dofs;
  std::vector<Body> bodies;

  // True if dof k moves dof j's frame or is j itself (k is an ancestor-or-self of j).
  bool moves(int k, int j) const;
};

// Translational and rotational Jacobian (3 x n each) of a point p_W fixed in a body whose
// innermost dof is last_dof.
void chain_point_jacobian(const ChainSnapshot& c, int last_dof, const Eigen::Vector3d& p_W, Matrix3Xd* J_v,
                          Matrix3Xd* J_w);

// d J_v / d q_k and d J_w / d q_k for the same point.
void chain_point_jacobian_derivative(const ChainSnapshot& c, int last_dof, const Eigen::Vector3d& p_W, int k,
                                     Matrix3Xd* dJ_v, Matrix3Xd* dJ_w);

// Joint-space inertia M (n x n).
Eigen::MatrixXd chain_mass_matrix(const ChainSnapshot& c);

// d M / d q_k (n x n).
Eigen::MatrixXd chain_mass_matrix_derivative(const ChainSnapshot& c, int k);

// Directional derivatives along a joint-space direction v (n values): sum_k v_k d/dq_k, i.e.
// the time derivatives Jdot and Mdot for qdot = v, in one pass instead of n (each joint
// axis turns with its parent frame's angular velocity omega: dz_j = omega x z_j; the anchor
// and the point move with their frames' velocities).
void chain_point_jacobian_directional_derivative(const ChainSnapshot& c, int last_dof, const Eigen::Vector3d& p_W,
                                                 const Eigen::VectorXd& v, Matrix3Xd* dJ_v, Matrix3Xd* dJ_w);
Eigen::MatrixXd chain_mass_matrix_directional_derivative(const ChainSnapshot& c, const Eigen::VectorXd& v);
// P^T dM[v] P (k x k) for P (n x k), summed body by body without forming the n x n matrix:
// the MRM's derivative needs W^T dM W with W = M^-1 J_v^T (n x 3).
Eigen::MatrixXd chain_mass_matrix_directional_derivative(const ChainSnapshot& c, const Eigen::VectorXd& v,
                                                         const Eigen::MatrixXd& P);

}  // namespace mrms
