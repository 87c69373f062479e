#include "src/robot/mrm_gradient.h"

#include <gtest/gtest.h>

#include <random>
#include <string>

namespace mrms {
namespace {

// dMRM/dq at q against central differences of the MRM. h = 1e-5 rad; MRM ~ 1-10 kg:
// truncation ~1e-10 * |MRM'''|, round-off ~1e-11, so 1e-6 relative has a wide margin.
void expect_gradient_matches_central_differences(RobotKinematics& kin, const Eigen::VectorXd& q,
                                                 const PointOfInterest& poi, const std::string& label) {
  const MrmGradient g = mrm_gradient(kin, q, poi);
  ASSERT_EQ(g.dmrm_dq.size(), q.size()) << label;
  for (int k = 0; k < q.size(); ++k) {
    const double h = 1e-5;
    Eigen::VectorXd qp = q, qm = q;
    qp[k] += h;
    qm[k] -= h;
    const double fd = (posture_metrics(kin, qp, poi).mrm_kg - posture_metrics(kin, qm, poi).mrm_kg) / (2 * h);
    EXPECT_NEAR(g.dmrm_dq[k], fd, 1e-6 * (1.0 + std::abs(fd))) << label << " k=" << k;
  }
}

TEST(MrmGradientTest, MatchesCentralDifferencesOfTheMrm) {
  const Robot robot(RobotOptions{});
  RobotKinematics kin(robot);
  std::mt19937_64 rng(9);
  for (const char* point : {"tcp", "flange", "panda_link6:0.05,0,0"}) {
    const PointOfInterest poi = robot.point(point);
    for (int trial = 0; trial < 10; ++trial) {
      Eigen::VectorXd q(7);
      for (int i = 0; i < 7; ++i) {
        const auto& j = robot.joints()[i];
        q[i] = std::uniform_real_distribution<double>(j.lower + 0.1, j.upper - 0.1)(rng);
      }
      if (posture_metrics(kin, q, poi).status != MetricsStatus::kOk) continue;
      expect_gradient_matches_central_differences(kin, q, poi, point);
    }
  }
}

TEST(MrmGradientTest, ArmatureAndNoHandModels) {
  for (const bool hand : {true, false}) {
    RobotOptions o;
    o.hand = hand;
    o.armature_kgm2 = 0.1;
    const Robot robot(o);
    RobotKinematics kin(robot);
    const PointOfInterest poi = robot.point("tcp");
    const Eigen::VectorXd q = (Eigen::VectorXd(7) << 1.06, -0.98, -0.78, -2.30, -2.08, 2.63, -1.70).finished();
    expect_gradient_matches_central_differences(kin, q, poi, hand ? "hand" : "no hand");
  }
}

TEST(MrmGradientTest, DirectionalDerivativesAreTheGradientAlongTheDirections) {
  // dMRM/dq . v by the one-pass route against the full gradient (itself checked against
  // central differences above) and against a central difference along v itself
  const Robot robot(RobotOptions{});
  RobotKinematics kin(robot);
  std::mt19937_64 rng(21);
  for (const char* point : {"tcp", "panda_link4:0,0,0.05"}) {
    const PointOfInterest poi = robot.point(point);
    for (int trial = 0; trial < 8; ++trial) {
      Eigen::VectorXd q(7);
      for (int i = 0; i < 7; ++i) {
        const auto& j = robot.joints()[i];
        q[i] = std::uniform_real_distribution<double>(j.lower + 0.1, j.upper - 0.1)(rng);
      }
      if (posture_metrics(kin, q, poi).status != MetricsStatus::kOk) continue;
      Eigen::MatrixXd V(7, 2);
      for (int i = 0; i < 14; ++i) V(i % 7, i / 7) = std::uniform_real_distribution<double>(-1.0, 1.0)(rng);
      const MrmGradient g = mrm_gradient(kin, q, poi);
      PostureMetrics m;
      const Eigen::VectorXd d = mrm_directional_derivatives(kin, q, poi, V, &m);
      ASSERT_EQ(d.size(), 2);
      EXPECT_EQ(m.mrm_kg, g.metrics.mrm_kg);
      for (int c = 0; c < 2; ++c) {
        const double full = g.dmrm_dq.dot(V.col(c));
        // the same terms summed in another order: round-off of ~100 products
        EXPECT_NEAR(d[c], full, 1e-12 * (1.0 + g.dmrm_dq.cwiseAbs().sum())) << point;
        const double h = 1e-5;
        const double fd = (posture_metrics(kin, q + h * V.col(c), poi).mrm_kg -
                           posture_metrics(kin, q - h * V.col(c), poi).mrm_kg) / (2 * h);
        EXPECT_NEAR(d[c], fd, 1e-6 * (1.0 + std::abs(fd))) << point;
      }
    }
  }
}

}  // namespace
}  // namespace mrms
