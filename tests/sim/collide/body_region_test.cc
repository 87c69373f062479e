// Tests sim/collide/body_region.h: the ISO/TS 15066 two-body model in MuJoCo struck by a
// free mass (no robot, no controller): the peak of a free region against eq. (16), the
// clamped peak against v sqrt(m k), momentum, the law's independence of the striker, and
// that a free region at rest stays at rest (its weight held along a tilted slide).
#include "sim/collide/body_region.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "sim/collide/experiment_config.h"
#include "src/common/errors.h"
#include "src/robot/mujoco_adapter.h"
#include "tests/support/experiment_text.h"

namespace mrms::collide {
namespace {

constexpr double kRadius = 0.0125;
constexpr double kGap = 1e-4;  // the striker starts this far from the surface

struct Strike {
  double peak_N{0.0};
  std::vector<double> delta, force;
  double p_before{0.0}, p_after{0.0};
  double v_striker_after{0.0}, v_region_after{0.0};
};

// A striker sphere of mass m_r on a slide along x at speed v strikes the region, whose
// surface lies at x = radius + gap with its normal along -x (u = +x).
Strike strike(const BodyRegion& region, bool clamped, double m_r, double v, double dt) {
  const Eigen::Vector3d u(1, 0, 0), surface(kRadius + kGap, 0, 0);
  const std::string xml = "<mujoco><compiler angle=\"radian\" inertiafromgeom=\"false\"/><option timestep=\"" +
                          std::to_string(dt) + "\" integrator=\"Euler\" gravity=\"0 0 -9.81\"/><worldbody>"
                          "<body name=\"striker\"><joint name=\"s\" type=\"slide\" axis=\"1 0 0\"/>"
                          "<inertial pos=\"0 0 0\" mass=\"" + std::to_string(m_r) + "\" diaginertia=\"1e-3 1e-3 1e-3\"/>"
                          "</body>\n" + body_region_body_xml(region, clamped, surface, u) + "</worldbody>" +
                          body_region_weight_xml(region, clamped, u, 9.81) + "</mujoco>";
  MjModelPtr m = load_model_from_xml(xml);
  MjDataPtr d = make_data(m.get());
  const int striker = mj_name2id(m.get(), mjOBJ_BODY, "striker"), body = mj_name2id(m.get(), mjOBJ_BODY, "body_region");
  const CoverContact contact(CoverLaw(body_region_law(region)), body_region_contact(striker, Eigen::Vector3d::Zero(), kRadius, body));
  d->qvel[0] = v;
  Strike out;
  auto momentum = [&] { return m_r * d->qvel[0] + (clamped ? 0.0 : region.m_kg * d->qvel[1]); };
  out.p_before = momentum();
  bool touched = false;
  for (int k = 0; k < static_cast<int>(0.5 / dt); ++k) {
    mj_step1(m.get(), d.get());
    const CoverContactState s = contact.update(m.get(), d.get());
    mj_step2(m.get(), d.get());
    if (s.force_N > 0.0) {
      touched = true;
      out.peak_N = std::max(out.peak_N, s.force_N);
      out.delta.push_back(s.delta_m);
      out.force.push_back(s.force_N);
    } else if (touched) {
      break;  // separated
    }
  }
  out.p_after = momentum();
  out.v_striker_after = d->qvel[0];
  out.v_region_after = clamped ? 0.0 : d->qvel[1];
  return out;
}

// Symplectic Euler resolves the contact's oscillation (omega = sqrt(k / mu) at most
// ~420 rad/s here: the hand) with omega dt <= 0.042 at dt = 1e-4 s: its frequency error
// (omega dt)^2 / 24 < 1e-4 and the peak, sampled once per step, is missed by at most
// 1 - cos(omega dt / 2) < 3e-4. 1 % (the target) is far above both.
constexpr double kDt = 1e-4;
constexpr double kTol = 0.01;

TEST(BodyRegionTest, FreeRegionStruckByFreeMassReproducesEq16) {
  for (const char* key : {"hand", "lower_arm", "chest", "abdomen", "thigh"}) {
    const BodyRegion& r = iso15066_body_region(key);
    for (double m_r : {1.0, 4.0}) {
      const double v = 0.3;
      const double mu = m_r * r.m_kg / (m_r + r.m_kg);
      const double expected = v * std::sqrt(mu * r.k_N_per_m);  // eq. (16), written out
      const Strike s = strike(r, false, m_r, v, kDt);
      EXPECT_NEAR(s.peak_N / expected, 1.0, kTol) << key << " m_r = " << m_r;
      EXPECT_NEAR(body_region_peak_free_N(r, m_r, v), expected, 1e-12 * expected);
    }
  }
}

TEST(BodyRegionTest, ClampedRegionPeakIsTheFreeMassOnTheSpring) {
  for (const char* key : {"hand", "chest", "skull"}) {
    const BodyRegion& r = iso15066_body_region(key);
    const double m_r = 2.0, v = 0.25;
    const double expected = v * std::sqrt(m_r * r.k_N_per_m);  // energy: m v^2 / 2 = F^2 / (2 k)
    const Strike s = strike(r, true, m_r, v, kDt);
    EXPECT_NEAR(s.peak_N / expected, 1.0, kTol) << key;
    EXPECT_NEAR(body_region_peak_clamped_N(r, m_r, v), expected, 1e-12 * expected);
    // undamped spring on a wall: the striker leaves at the speed it came with
    EXPECT_NEAR(s.v_striker_after, -v, 0.01 * v) << key;
  }
}

TEST(BodyRegionTest, FreeStrikeConservesMomentumAndEnergyLikeAnElasticCollision) {
  const BodyRegion& r = iso15066_body_region("upper_arm");
  const double m_r = 2.0, v = 0.3;
  const Strike s = strike(r, false, m_r, v, kDt);
  // equal and opposite forces through xfrc_applied: momentum exact up to rounding
  EXPECT_NEAR(s.p_after, s.p_before, 1e-9);
  // elastic two-body collision: v_r' = (m_r - m_H) / (m_r + m_H) v, v_H' = 2 m_r / (m_r + m_H) v,
  // to the integrator's energy error over a contact (~(omega dt)^2)
  EXPECT_NEAR(s.v_striker_after, (m_r - r.m_kg) / (m_r + r.m_kg) * v, 0.01 * v);
  EXPECT_NEAR(s.v_region_after, 2 * m_r / (m_r + r.m_kg) * v, 0.01 * v);
}

TEST(BodyRegionTest, LawIsTheRegionSpringWhateverStrikes) {
  // the force at each penetration is k_H delta, for a light and a heavy striker alike (the
  // posture-independence the cover law was tested for)
  const BodyRegion& r = iso15066_body_region("neck");
  for (double m_r : {0.5, 20.0}) {
    const Strike s = strike(r, false, m_r, 0.2, kDt);
    ASSERT_GT(s.force.size(), 10u);
    for (size_t i = 0; i < s.force.size(); ++i) EXPECT_NEAR(s.force[i], r.k_N_per_m * s.delta[i], 1e-9 * s.force[i] + 1e-12);
  }
}

TEST(BodyRegionTest, FreeRegionOnATiltedSlideStaysAtRest) {
  const BodyRegion& r = iso15066_body_region("chest");
  const Eigen::Vector3d u = Eigen::Vector3d(1, 0, -1).normalized();
  const std::string xml = "<mujoco><option timestep=\"0.001\" gravity=\"0 0 -9.81\"/><worldbody>" +
                          body_region_body_xml(r, false, Eigen::Vector3d(0.5, 0, 0.5), u) + "</worldbody>" +
                          body_region_weight_xml(r, false, u, 9.81) + "</mujoco>";
  MjModelPtr m = load_model_from_xml(xml);
  MjDataPtr d = make_data(m.get());
  for (int k = 0; k < 500; ++k) mj_step(m.get(), d.get());
  // without the weight force the region would slide 0.5 g sin(45 deg) t^2 = 0.87 m in 0.5 s
  EXPECT_NEAR(d->qpos[0], 0.0, 1e-9);
  // and the slide carries exactly m_H along u
  EXPECT_NEAR(m->body_mass[1], r.m_kg, 1e-12);
}

TEST(BodyRegionTest, TargetSectionIsReadStrictly) {
  const std::string base = mrms::testing::shipped_experiment_text();
  const ExperimentConfig c = parse_experiment(base + "\ntarget: {kind: body_region_clamped, region: hand}\n", "t.yaml");
  EXPECT_EQ(c.target.kind, TargetKind::kBodyRegionClamped);
  EXPECT_EQ(c.target.region, "hand");
  const CoverLawParams p = cover_law_params(c);
  EXPECT_EQ(p.kind, CoverLawKind::kLinear);
  EXPECT_EQ(p.k_power, 75e3);
  EXPECT_EQ(p.damping_s_per_m, 0.0);
  EXPECT_EQ(parse_experiment(base, "t.yaml").target.kind, TargetKind::kPendulum);
  EXPECT_EQ(mrms::testing::experiment_error(base + "\ntarget: {kind: body_region, region: knee}\n"),
            "test.yaml: target.region: unknown body region 'knee'; expected one of: " + iso15066_region_keys());
  EXPECT_NE(mrms::testing::experiment_error(base + "\ntarget: {kind: wall}\n").find("target.kind: expected one of pendulum"),
            std::string::npos);
  EXPECT_NE(mrms::testing::experiment_error(base + "\ntarget: {kind: body_region, region: hand, mass_kg: 3}\n")
                .find("target.mass_kg: unknown key"),
            std::string::npos);
  EXPECT_NE(mrms::testing::experiment_error(base + "\ntarget: {kind: body_region}\n").find("target.region: missing"),
            std::string::npos);
}

}  // namespace
}  // namespace mrms::collide
