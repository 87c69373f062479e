#include "src/metrics/collision_force.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace mrms {
namespace {

TEST(CollisionForceTest, Eq16ByHand) {
  // 4 kg on 4 kg: mu = 2 kg; k = 1.8e5 N/m; v = 0.3 m/s -> sqrt(3.6e5) * 0.3 = 180 N
  EXPECT_NEAR(collision_force_N(4.0, 4.0, 1.8e5, 0.3), 180.0, 1e-12);
  // the paper's head example with a 2 kg reflected mass: mu = 9/6.5 kg
  const double mu = 2.0 * 4.5 / 6.5;
  EXPECT_NEAR(collision_force_N(2.0, PaperHeadExample::m_kg, PaperHeadExample::k_N_per_m, 1.0),
              std::sqrt(mu * 1e6), 1e-9);
  EXPECT_NEAR(collision_force_N(INFINITY, 3.0, 100.0, 1.0), std::sqrt(300.0), 1e-12);
  EXPECT_THROW(collision_force_N(1.0, 1.0, -1.0, 1.0), std::invalid_argument);
  EXPECT_THROW(collision_force_N(0.0, 1.0, 1.0, 1.0), std::invalid_argument);
}

TEST(CollisionForceTest, MeanOverDirectionsIsotropic) {
  const double f = collision_force_N(3.0, 4.5, 1e6, 1.0);
  EXPECT_NEAR(mean_collision_force_N(Eigen::Vector3d(3, 3, 3), 4.5, 1e6, 1.0), f, 1e-10 * f);
}

TEST(CollisionForceTest, MeanOverDirectionsMatchesMonteCarlo) {
  std::mt19937_64 rng(17);
  std::normal_distribution<double> g;
  const Eigen::Vector3d m(0.8, 2.5, 30.0);
  double sum = 0.0, sum2 = 0.0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d u = Eigen::Vector3d(g(rng), g(rng), g(rng)).normalized();
    const double m_u = 1.0 / m.cwiseInverse().dot(u.cwiseProduct(u));
    const double f = collision_force_N(m_u, 4.5, 1e6, 1.0);
    sum += f;
    sum2 += f * f;
  }
  const double mean = sum / n, se = std::sqrt((sum2 / n - mean * mean) / n);
  EXPECT_NEAR(mean_collision_force_N(m, 4.5, 1e6, 1.0), mean, 5.0 * se);  // 5 sigma
  // an unbounded principal mass (singular axis) still gives a finite mean force
  EXPECT_TRUE(std::isfinite(mean_collision_force_N(Eigen::Vector3d(1, 2, INFINITY), 4.5, 1e6, 1.0)));
}

}  // namespace
}  // namespace mrms
