#pragma once
// Eigen-decomposition of a symmetric 3x3 matrix to high relative accuracy.

#include <Eigen/Core>

namespace mrms {

// A = V diag(eigenvalues) V^T, V orthogonal (columns: eigenvectors; not sorted).
// Eigen's closed-form 3x3 solver alone loses digits on the small eigenvalues of
// ill-conditioned matrices (relative error 1e-8 seen at condition 1e5, far above the
// 1e-16 * cond that the data allow) and MuJoCo's mju_eig3 stops at 1e-12 (axes of nearly
// equal principal moments ~1e-6 rad off). So: closed-form axes V0, then cyclic Jacobi on
// V0^T A V0 with the stopping rule |a_pq| <= eps sqrt(|a_pp a_qq|) (Demmel & Veselic
// 1992), which converges in one or two sweeps from there. Eigenvalues end accurate to
// ~1e-16 * cond relative, axes to round-off.
void symmetric_eigen_3x3(const Eigen::Matrix3d& A, Eigen::Vector3d* eigenvalues, Eigen::Matrix3d* V);

}  // namespace mrms
