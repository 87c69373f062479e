#include "src/metrics/chain_dynamics.h"

#include <gtest/gtest.h>

#include <random>

#include "src/robot/robot.h"

// chain_dynamics is pure math; the snapshots come from the Panda model so that the test
// exercises a real tree. Routes compared: the chain's M(q) and J(q) against MuJoCo's CRB
// and mj_jac, and the chain's dM/dq, dJ/dq against central differences of MuJoCo's.

namespace mrms {
namespace {

Eigen::VectorXd random_posture(const Robot& robot, std::mt19937_64& rng) {
  Eigen::VectorXd q(robot.dof());
  for (int i = 0; i < robot.dof(); ++i) {
    const auto& j = robot.joints()[i];
    q[i] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
  }
  return q;
}

TEST(ChainDynamicsTest, MassMatrixAndJacobianMatchMujoco) {
  RobotOptions o;
  o.armature_kgm2 = 0.1;  // exercise the armature term too
  const Robot robot(o);
  RobotKinematics kin(robot);
  const PointOfInterest tcp = robot.point("tcp");
  std::mt19937_64 rng(2);
  for (int trial = 0; trial < 20; ++trial) {
    const Eigen::VectorXd q = random_posture(robot, rng);
    kin.set_posture(q);
    const ChainSnapshot c = kin.chain_snapshot();
    const Eigen::MatrixXd M = kin.mass_matrix();
    // two summation orders of the same rigid-body sums: agreement to ~1e-15 * |M|
    EXPECT_LT((chain_mass_matrix(c) - M).cwiseAbs().maxCoeff(), 1e-12);
    Matrix3Xd Jv, Jw, Jv_c, Jw_c;
    kin.point_jacobian(tcp, &Jv, &Jw);
    chain_point_jacobian(c, robot.last_dof(tcp.body_id), kin.point_position_W(tcp), &Jv_c, &Jw_c);
    EXPECT_LT((Jv - Jv_c).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_LT((Jw - Jw_c).cwiseAbs().maxCoeff(), 1e-13);
  }
}

TEST(ChainDynamicsTest, DerivativesMatchCentralDifferences) {
  const Robot robot(RobotOptions{});
  RobotKinematics kin(robot);
  const PointOfInterest tcp = robot.point("tcp");
  const int last = robot.last_dof(tcp.body_id);
  std::mt19937_64 rng(4);
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = random_posture(robot, rng);
    kin.set_posture(q);
    const ChainSnapshot c = kin.chain_snapshot();
    for (int k = 0; k < robot.dof(); ++k) {
      const Eigen::MatrixXd dM = chain_mass_matrix_derivative(c, k);
      Matrix3Xd dJv, dJw;
      chain_point_jacobian_derivative(c, last, kin.point_position_W(tcp), k, &dJv, &dJw);
      // h = 1e-5 rad: truncation h^2/6 |f'''| ~ 1e-11 (|M| ~ 1), round-off 1e-16/1e-5 = 1e-11
      const double h = 1e-5;
      Eigen::VectorXd qp = q, qm = q;
      qp[k] += h;
      qm[k] -= h;
      Matrix3Xd Jvp, Jwp, Jvm, Jwm;
      kin.set_posture(qp);
      const Eigen::MatrixXd Mp = kin.mass_matrix();
      kin.point_jacobian(tcp, &Jvp, &Jwp);
      kin.set_posture(qm);
      const Eigen::MatrixXd Mm = kin.mass_matrix();
      kin.point_jacobian(tcp, &Jvm, &Jwm);
      EXPECT_LT((dM - (Mp - Mm) / (2 * h)).cwiseAbs().maxCoeff(), 1e-8) << "k=" << k;
      EXPECT_LT((dJv - (Jvp - Jvm) / (2 * h)).cwiseAbs().maxCoeff(), 1e-8) << "k=" << k;
      EXPECT_LT((dJw - (Jwp - Jwm) / (2 * h)).cwiseAbs().maxCoeff(), 1e-8) << "k=" << k;
      kin.set_posture(q);
    }
  }
}

TEST(ChainDynamicsTest, DirectionalDerivativesAreTheSumsOfThePartials) {
  // sum_k v_k d/dq_k by the per-joint routes (themselves checked against central
  // differences above) against the one-pass directional route: the same terms summed in
  // another order, ~1e-15 relative
  RobotOptions o;
  o.armature_kgm2 = 0.1;
  const Robot robot(o);
  RobotKinematics kin(robot);
  const PointOfInterest tcp = robot.point("tcp");
  const int last = robot.last_dof(tcp.body_id);
  std::mt19937_64 rng(11);
  for (int trial = 0; trial < 10; ++trial) {
    const Eigen::VectorXd q = random_posture(robot, rng);
    Eigen::VectorXd v(robot.dof());
    for (int i = 0; i < robot.dof(); ++i) v[i] = std::uniform_real_distribution<double>(-2.0, 2.0)(rng);
    kin.set_posture(q);
    const ChainSnapshot c = kin.chain_snapshot();
    const Eigen::Vector3d p = kin.point_position_W(tcp);
    Eigen::MatrixXd dM_sum = Eigen::MatrixXd::Zero(robot.dof(), robot.dof());
    Matrix3Xd dJv_sum = Matrix3Xd::Zero(3, robot.dof()), dJw_sum = Matrix3Xd::Zero(3, robot.dof()), dJv, dJw;
    for (int k = 0; k < robot.dof(); ++k) {
      dM_sum += v[k] * chain_mass_matrix_derivative(c, k);
      chain_point_jacobian_derivative(c, last, p, k, &dJv, &dJw);
      dJv_sum += v[k] * dJv;
      dJw_sum += v[k] * dJw;
    }
    chain_point_jacobian_directional_derivative(c, last, p, v, &dJv, &dJw);
    EXPECT_LT((dJv - dJv_sum).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_LT((dJw - dJw_sum).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_LT((chain_mass_matrix_directional_derivative(c, v) - dM_sum).cwiseAbs().maxCoeff(), 1e-13);
    // seen through a projection: P^T dM P without the n x n matrix
    Eigen::MatrixXd P(robot.dof(), 3);
    for (int i = 0; i < P.size(); ++i) P(i % robot.dof(), i / robot.dof()) = std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
    EXPECT_LT((chain_mass_matrix_directional_derivative(c, v, P) - P.transpose() * dM_sum * P).cwiseAbs().maxCoeff(), 1e-13);
  }
}

}  // namespace
}  // namespace mrms
