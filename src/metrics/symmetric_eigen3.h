#pragma once
// Eigen-decomposition of a symmetric 3x3 matrix to high relative accuracy.

#include <Eigen/Core>

namespace mrms {

// Cyclic Jacobi: A = V diag(eigenvalues) V^T, V orthogonal (columns: eigenvectors; not
// sorted). Chosen over Eigen's closed-form 3x3 solver, whose eigenvalues carry an absolute
// error of ~1e-16 |A| (a relative error of 1e-16 cond on the small ones; 1e-9 was seen at
// cond 1e7), and over MuJoCo's mju_eig3 (stops at 1e-12, which leaves axes of nearly
// equal principal moments off by ~1e-6 rad). The stopping rule |a_pq| <= eps
// sqrt(|a_pp a_qq|) determines every eigenvalue of a positive definite matrix to high
// relative accuracy (Demmel & Veselic 1992); 3-5 sweeps.
void symmetric_eigen_3x3(const Eigen::Matrix3d& A, Eigen::Vector3d* eigenvalues, Eigen::Matrix3d* V);

}  // namespace mrms
