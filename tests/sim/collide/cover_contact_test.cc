// Tests sim/collide/cover_contact.h: free-mass impacts through the cover in MuJoCo,
// against eq. (16), momentum conservation, and the mass independence of the cover law.
#include "sim/collide/cover_contact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sim/collide/experiment_config.h"
#include "src/metrics/collision_force.h"
#include "src/robot/mujoco_adapter.h"

namespace mrms::collide {
namespace {

constexpr double kRadius = 0.0125;

// A striker sphere (slide along x) moving at v towards a cover plate (free on a slide, or
// fixed) whose surface starts 0.1 mm ahead of the sphere. Plate frame z points along -x
// (its slide axis, local -z, is world +x).
struct Impact {
  std::vector<double> t, delta, force_law, force_striker;  // force_striker = -m_a qacc_a (MuJoCo dynamics)
  double p_before{0}, p_after{0};
};

// spheres_y: empty, the single CoverContact; else a CoverContactSet of spheres at these
// lateral offsets (plate y) on the striker
Impact simulate(double m_a, double m_b, bool plate_free, double v, const CoverLaw& law, double dt,
                const std::vector<double>& spheres_y = {}) {
  const std::string plate_joint = plate_free ? "<joint name=\"pb\" type=\"slide\" axis=\"0 0 -1\"/>" : "";
  const std::string xml =
      "<mujoco><compiler angle=\"radian\" inertiafromgeom=\"false\"/>"
      "<option timestep=\"" + std::to_string(dt) + "\" integrator=\"Euler\" gravity=\"0 0 0\"/><worldbody>"
      "<body name=\"striker\"><joint name=\"pa\" type=\"slide\" axis=\"1 0 0\"/>"
      "<inertial pos=\"0 0 0\" mass=\"" + std::to_string(m_a) + "\" diaginertia=\"1e-3 1e-3 1e-3\"/>"
      "<geom type=\"sphere\" size=\"0.0125\" contype=\"0\" conaffinity=\"0\"/></body>"
      "<body name=\"plate\" pos=\"" + std::to_string(kRadius + 1e-4) + " 0 0\" xyaxes=\"0 0 1 0 1 0\">" + plate_joint +
      "<inertial pos=\"0 0 -0.005\" mass=\"" + std::to_string(m_b) + "\" diaginertia=\"1e-3 1e-3 1e-3\"/>"
      "<geom type=\"box\" size=\"0.05 0.05 0.005\" pos=\"0 0 -0.005\" contype=\"0\" conaffinity=\"0\"/></body>"
      "</worldbody></mujoco>";
  MjModelPtr m = load_model_from_xml(xml);
  MjDataPtr d = make_data(m.get());
  CoverContactGeometry g;
  g.impactor_body = mj_name2id(m.get(), mjOBJ_BODY, "striker");
  g.plate_body = mj_name2id(m.get(), mjOBJ_BODY, "plate");
  g.sphere_radius_m = kRadius;
  const CoverContact single(law, g);
  CoverContactSet set;
  for (double y : spheres_y) {
    CoverContactGeometry gy = g;
    gy.sphere_centre_B = Eigen::Vector3d(0, y, 0);
    set.add(law, gy);
  }
  d->qvel[0] = v;
  Impact out;
  // the plate's slide axis is its local -z = world +x
  auto momentum = [&] { return m_a * d->qvel[0] + (plate_free ? m_b * d->qvel[1] : 0.0); };
  out.p_before = momentum();
  bool touched = false;
  for (int k = 0; k < static_cast<int>(0.2 / dt); ++k) {
    mj_step1(m.get(), d.get());
    const CoverContactState s = spheres_y.empty() ? single.update(m.get(), d.get()) : set.update(m.get(), d.get());
    mj_step2(m.get(), d.get());
    if (s.force_N > 0) touched = true;
    if (touched && s.delta_m <= 0 && s.force_N == 0 && d->qvel[0] < (plate_free ? d->qvel[1] : 0.0)) break;
    if (s.force_N > 0) {
      out.t.push_back(d->time);
      out.delta.push_back(s.delta_m);
      out.force_law.push_back(s.force_N);
      out.force_striker.push_back(-m_a * d->qacc[0]);
    }
  }
  out.p_after = momentum();
  return out;
}

double peak(const std::vector<double>& x) {
  double p = 0;
  for (double v : x) p = std::max(p, v);
  return p;
}

TEST(CoverContactTest, TwoFreeMassesThroughLinearCoverMatchEq16) {
  CoverLawParams p;
  p.kind = CoverLawKind::kLinear;
  p.k_power = 1.0e5;  // N/m; contact half-period pi sqrt(mu/k) = 8.9 ms, shorter than the rig's
  const CoverLaw law(p);
  const double m_a = 4.0, m_b = 1.0, v = 0.3;
  const Impact i = simulate(m_a, m_b, true, v, law, 1e-4);
  const double analytic = collision_force_N(m_a, m_b, p.k_power, v);  // v sqrt(mu k)
  // 1 %: the replay's tolerance; symplectic Euler at omega dt = 0.035 errs by ~omega dt / 2
  // in the amplitude envelope at worst, the sampling of the peak by < (omega dt)^2 / 8
  EXPECT_NEAR(peak(i.force_striker), analytic, 0.01 * analytic);
  EXPECT_NEAR(peak(i.force_law), analytic, 0.01 * analytic);
}

TEST(CoverContactTest, MomentumIsConservedThroughDampedNonlinearCover) {
  CoverLawParams p;  // the shipped hertz_layer cover with damping
  p.damping_s_per_m = 0.5;
  const CoverLaw law(p);
  const Impact i = simulate(2.0, 1.5, true, 0.3, law, 1e-4);
  ASSERT_FALSE(i.force_law.empty());
  // equal and opposite wrenches: exact up to round-off; 1 % is the replay's bound
  EXPECT_NEAR(i.p_after, i.p_before, 0.01 * std::abs(i.p_before));
}

// The same cover struck by 0.5 kg and 5 kg at the same speed: the force at equal
// penetration must coincide (a solref-only cover would scale it with the mass, x10).
// With spheres_y, several spheres strike at once; force_scale multiplies the heavy curve
// (1: the same law; 1/N: N spheres against one).
void expect_same_curve(const CoverLaw& law, bool normalise_damping, const std::vector<double>& light_y = {},
                       const std::vector<double>& heavy_y = {}, double heavy_scale = 1.0) {
  const Impact light = simulate(0.5, 1.0, false, 0.3, law, 1e-5, light_y);
  const Impact heavy = simulate(5.0, 1.0, false, 0.3, law, 1e-5, heavy_y);
  ASSERT_GT(light.delta.size(), 20u);
  const double alpha = law.params().damping_s_per_m;
  // rate of penetration from the logged penetration itself (central differences)
  auto elastic = [&](const Impact& x, size_t k) {
    const size_t a = k ? k - 1 : 0, b = std::min(k + 1, x.delta.size() - 1);
    const double rate = (x.delta[b] - x.delta[a]) / (x.t[b] - x.t[a]);
    return normalise_damping ? x.force_striker[k] / (1.0 + alpha * rate) : x.force_striker[k];
  };
  int compared = 0;
  for (size_t k = 1; k + 1 < light.delta.size(); ++k) {
    if (light.delta[k] < light.delta[k - 1] || light.delta[k] < 0.1 * peak(light.delta)) continue;  // loading branch
    // heavy curve at the same penetration (linear interpolation on its loading branch)
    for (size_t j = 1; j + 1 < heavy.delta.size(); ++j) {
      if (heavy.delta[j - 1] <= light.delta[k] && heavy.delta[j] > light.delta[k]) {
        const double w = (light.delta[k] - heavy.delta[j - 1]) / (heavy.delta[j] - heavy.delta[j - 1]);
        const double f_heavy = heavy_scale * ((1 - w) * elastic(heavy, j - 1) + w * elastic(heavy, j));
        // 1 %: interpolation over 3 um steps of a smooth curve and O(dt) differences
        EXPECT_NEAR(elastic(light, k), f_heavy, 0.01 * f_heavy) << "delta = " << light.delta[k];
        ++compared;
        break;
      }
    }
  }
  EXPECT_GT(compared, 10);
}

TEST(CoverContactTest, ForcePenetrationCurveIndependentOfStrikingMassElastic) {
  CoverLawParams p;
  p.damping_s_per_m = 0.0;
  expect_same_curve(CoverLaw(p), false);
}

TEST(CoverContactTest, ForcePenetrationCurveIndependentOfStrikingMassDamped) {
  CoverLawParams p;
  p.damping_s_per_m = 0.5;
  expect_same_curve(CoverLaw(p), true);
}

TEST(CoverContactTest, OneSphereSetIsTheSingleContact) {
  CoverLawParams p;
  p.damping_s_per_m = 0.5;
  const CoverLaw law(p);
  const Impact a = simulate(2.0, 1.5, true, 0.3, law, 1e-4);
  const Impact b = simulate(2.0, 1.5, true, 0.3, law, 1e-4, {0.0});
  ASSERT_FALSE(a.force_law.empty());
  EXPECT_EQ(a.force_law, b.force_law);  // the same arithmetic: bit for bit
  EXPECT_EQ(a.delta, b.delta);
}

TEST(CoverContactTest, ForcePenetrationCurveOfTwoSpheresIndependentOfStrikingMass) {
  // two fingertip-like spheres 40 mm apart strike together: light and heavy strikers feel
  // the same force at equal penetration (the cover law, not the striking mass, sets it)
  CoverLawParams p;
  p.damping_s_per_m = 0.0;
  const CoverLaw law(p);
  expect_same_curve(law, false, {-0.02, 0.02}, {-0.02, 0.02});
  // and twice the single sphere's force: the light pair against the heavy single sphere
  expect_same_curve(law, false, {-0.02, 0.02}, {}, 2.0);
}

TEST(CoverContactTest, ForcePenetrationCurveOfTwoDampedSpheresIndependentOfStrikingMass) {
  CoverLawParams p;
  p.damping_s_per_m = 0.5;
  expect_same_curve(CoverLaw(p), true, {-0.02, 0.02}, {-0.02, 0.02});
}

}  // namespace
}  // namespace mrms::collide
