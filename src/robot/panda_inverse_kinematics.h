#pragma once
// Closed-form inverse kinematics of the Franka Emika Panda with q7 as the free (redundancy)
// parameter: for a flange pose and a value of q7, all (up to 8) solutions q1..q6.
//
// Kinematics: modified (Craig) DH table of Gaz et al. 2019: T_{i-1,i} = Rx(alpha_{i-1})
// Tx(a_{i-1}) Rz(q_i) Tz(d_i), flange F = frame 7 + 0.107 m along z7. Geometry used (own
// derivation, same idea as He & Liu 2021, "Analytical inverse kinematics for Franka Emika
// Panda - a geometrical solver for 7-DOF manipulators with unconventional design"):
//  - q7 and the flange pose fix frame 6, hence the wrist point P = O6 = O5 and the joint-6
//    axis z6;
//  - joints 1-3 form a spherical shoulder at O2; O2, O4 and P all lie in the plane normal to
//    the joint-4 axis, so |P - O2| depends on q4 only: A cos q4 + B sin q4 = C (2 roots);
//  - the triangle O2-O4-P may turn about the line O2-P by an angle psi; the joint-5 axis
//    (in that plane) must be normal to z6: a cos psi + b sin psi = c (2 roots);
//  - frame 4 then gives q1..q3 (Z-Y-Z Euler angles, 2 branches) and q5, q6 (unique).
// So 2 x 2 x 2 = 8 branches, each with a fixed branch index. Pure math, no MuJoCo.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace mrms {

// Modified DH parameters of the Panda arm [m, rad] (Gaz et al. 2019; the URDF joint origins).
struct PandaDh {
  std::array<double, 7> a_m{0.0, 0.0, 0.0, 0.0825, -0.0825, 0.0, 0.088};      // a_{i-1}
  std::array<double, 7> d_m{0.333, 0.0, 0.316, 0.0, 0.384, 0.0, 0.0};          // d_i
  std::array<double, 7> alpha_rad{0.0, -1.5707963267948966, 1.5707963267948966, 1.5707963267948966,
                                  -1.5707963267948966, 1.5707963267948966, 1.5707963267948966};  // alpha_{i-1}
  double d_flange_m{0.107};  // frame 7 to flange F along z7, no rotation
};

using Vector7d = Eigen::Matrix<double, 7, 1>;

// Flange pose T_WF from the DH table (base frame W = link0).
Eigen::Isometry3d panda_flange_pose_W(const PandaDh& dh, const Vector7d& q);

// One IK solution: q (q7 as given; q1..q6 wrapped into (-pi, pi]) and its branch index
// 0..7 (bit 0: psi root, bit 1: q4 root, bit 2: shoulder sign of sin q2).
struct PandaIkSolution {
  Vector7d q{Vector7d::Zero()};
  int branch{0};
};

// The 8 branches at one q7 before any filtering: each branch's configuration and how far
// its two trigonometric equations are from losing their roots. The existence margin of
// an equation A cos x + B sin x = C is 1 - |C| / hypot(A, B): its two roots exist (and
// coincide at 0) where it is >= 0; margins within -1e-12 of 0 count as a double root.
struct PandaIkBranches {
  double q4_existence{-1.0};                 // q4's equation (all branches)
  std::array<double, 2> psi_existence{-1.0, -1.0};  // psi's, per q4 root (bit 1 of the branch)
  std::array<Vector7d, 8> q{};               // valid where exists(branch); q1..q6 in (-pi, pi]
  std::array<bool, 8> valid{};               // the branch's roots were computed
  // Existence margin of one branch: q4's where it is negative, else min(q4's, psi's).
  double existence(int branch) const;
  bool exists(int branch) const { return valid[static_cast<size_t>(branch)]; }
};
PandaIkBranches panda_ik_branches(const PandaDh& dh, const Eigen::Isometry3d& T_WF, double q7_rad);

// All real solutions for the flange pose T_WF at the given q7, not checked against joint
// limits, not deduplicated (coinciding roots appear twice). Solutions whose DH forward
// kinematics misses the pose by more than 1e-9 m / 1e-9 rad (only at the shoulder
// singularity sin q2 = 0, where q1 and q3 are not separable) are dropped.
std::vector<PandaIkSolution> panda_ik_fixed_q7(const PandaDh& dh, const Eigen::Isometry3d& T_WF, double q7_rad);

// Pose error of T against T_ref: translation [m] and rotation angle [rad].
struct PoseError {
  double position_m{0.0};
  double rotation_rad{0.0};
};
PoseError pose_error(const Eigen::Isometry3d& T, const Eigen::Isometry3d& T_ref);

}  // namespace mrms
