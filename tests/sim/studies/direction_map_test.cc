// The direction map against independent routes: reflected masses from a dense solve of
// J M^-1 J^T, the pendulum's effective mass from its bodies' inertias about the hinge, the
// force table against the exact linearisation, a replayed direction against eq. (16), the
// grids, the strict map file, and a split simulated map merged back byte for byte.

#include "sim/studies/direction_map.h"
#include "sim/studies/direction_map_files.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "sim/collide/rig.h"
#include "sim/collide/replay.h"
#include "src/common/data_path.h"
#include "src/common/errors.h"
#include "src/metrics/collision_force.h"

namespace mrms::studies {
using namespace collide;
namespace {

const ExperimentConfig& shipped() {
  static const ExperimentConfig c = load_experiment(default_experiment_path());
  return c;
}
const Robot& robot() {
  static const Robot r(shipped().robot);
  return r;
}
const DirectionMapConfig& shipped_map() {
  static const DirectionMapConfig c = load_direction_map_config(default_direction_map_path());
  return c;
}

// m_u by a dense route: M and J from the kinematics, M^-1 J^T by an LDLT solve
double dense_m_u(const Eigen::VectorXd& q, const std::string& point, const Eigen::Vector3d& u) {
  RobotKinematics kin(robot());
  kin.set_posture(q);
  Matrix3Xd J_v, J_w;
  kin.point_jacobian(robot().point(point), &J_v, &J_w);
  const Eigen::MatrixXd M = kin.mass_matrix();
  const Eigen::Matrix3d A = J_v * M.ldlt().solve(J_v.transpose());
  return 1.0 / u.dot(A * u);
}

// the pendulum's effective mass at the contact point along u from rigid-body mechanics:
// I_a / ((a x r) . u)^2, with I_a the moment of inertia of the bodies below the hinge about
// its axis (parallel axes from each body's com and inertia) and r from the pivot to the point
double analytic_pendulum_mass(const Rig& rig, const Eigen::VectorXd& q) {
  const mjModel* m = rig.model.get();
  MjDataPtr d = make_data(m);
  for (int i = 0; i < rig.robot_dof; ++i) d->qpos[i] = q[i];
  mj_forward(m, d.get());
  const int hinge = mj_name2id(m, mjOBJ_JOINT, "pendulum_hinge");
  const int arm = m->jnt_bodyid[hinge];
  const Eigen::Vector3d a = Eigen::Map<const Eigen::Vector3d>(d->xaxis + 3 * hinge).normalized();
  const Eigen::Vector3d pivot = Eigen::Map<const Eigen::Vector3d>(d->xanchor + 3 * hinge);
  double I_a = 0.0;
  for (int b = arm; b < m->nbody; ++b) {
    // bodies of the pendulum's subtree (the arm and its descendants)
    int p = b;
    while (p != 0 && p != arm) p = m->body_parentid[p];
    if (p != arm) continue;
    const Eigen::Vector3d c = Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * b);
    const Eigen::Matrix3d R = Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(d->ximat + 9 * b);
    const Eigen::Vector3d I_diag = Eigen::Map<const Eigen::Vector3d>(m->body_inertia + 3 * b);
    const Eigen::Matrix3d I_W = R * I_diag.asDiagonal() * R.transpose();
    const Eigen::Vector3d r = c - pivot;
    I_a += a.dot(I_W * a) + m->body_mass[b] * (r - r.dot(a) * a).squaredNorm();
  }
  const double lever = a.cross(rig.p_contact_W - pivot).dot(rig.u_W);
  return I_a / (lever * lever);
}

ExperimentConfig struck_along(const Eigen::Vector3d& u) {
  ExperimentConfig c = shipped();
  c.strike.direction_mode = DirectionMode::kVector;
  c.strike.direction_W = u.normalized();
  return c;
}

TEST(DirectionMapTest, GridsCoverTheSphereAndContainTheDefaultDirection) {
  const auto s = sphere_grid(91, 180);
  ASSERT_EQ(s.size(), 16380u);
  bool has_x0 = false;
  for (const auto& d : s) {
    EXPECT_NEAR(d.u_W.norm(), 1.0, 1e-12);
    EXPECT_LT(std::abs(d.lat_deg), 90.0);
    if (d.lat_deg == 0.0 && d.lon_deg == 0.0) {
      has_x0 = true;
      EXPECT_NEAR((d.u_W - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-15);
    }
  }
  EXPECT_TRUE(has_x0);
  const auto b = band_grid(9, 24, 60.0);
  ASSERT_EQ(b.size(), 216u);
  for (const auto& d : b) EXPECT_LE(std::abs(d.lat_deg), 60.0 - 60.0 / 9 + 1e-9);
  EXPECT_DOUBLE_EQ(direction_from_lat_lon_deg(90, 0).z(), 1.0);
  EXPECT_NEAR(direction_from_lat_lon_deg(0, 90).y(), 1.0, 1e-15);
}

TEST(DirectionMapTest, ReflectedMassesMatchADenseSolve) {
  const auto dirs = sphere_grid(7, 8);
  const MapPoint tcp{"tcp", "tcp", ""};
  const Eq16Map map = compute_eq16_map(shipped(), robot(), tcp, dirs, 60.0, 0.002);
  // MuJoCo's sparse half solve vs an Eigen LDLT of the dense M: both exact up to rounding of
  // a well-conditioned 7x7 system (cond(M) < 1e4 here), so 1e-9 relative
  for (const auto& c : map.cells) {
    EXPECT_NEAR(c.m_u_min_kg / dense_m_u(shipped().postures.at("q_min"), "tcp", c.dir.u_W), 1.0, 1e-9);
    EXPECT_NEAR(c.m_u_max_kg / dense_m_u(shipped().postures.at("q_max"), "tcp", c.dir.u_W), 1.0, 1e-9);
    // m_u is even in u
    EXPECT_NEAR(dense_m_u(shipped().postures.at("q_min"), "tcp", -c.dir.u_W) / c.m_u_min_kg, 1.0, 1e-9);
  }
}

TEST(DirectionMapTest, PendulumMassMatchesRigidBodyMechanics) {
  const Eigen::VectorXd& q = shipped().postures.at("q_min");
  for (const double lat : {0.0, 30.0, -50.0}) {
    const Eigen::Vector3d u = direction_from_lat_lon_deg(lat, 35.0);
    const Rig rig = build_rig(struck_along(u), robot(), q);
    // mj_jac + mj_fullM (the rig's route) vs inertias about the hinge: both exact, 1e-9
    EXPECT_NEAR(rig.pendulum_effective_mass_kg / analytic_pendulum_mass(rig, q), 1.0, 1e-9) << "lat " << lat;
  }
  // limiting case: along the horizontal, the lever is the pendulum length less the plate's
  // tilt; the struck mass grows as the strike steepens (lever ~ cos lat)
  const double m0 = build_rig(struck_along(direction_from_lat_lon_deg(0, 0)), robot(), q).pendulum_effective_mass_kg;
  const double m40 = build_rig(struck_along(direction_from_lat_lon_deg(40, 0)), robot(), q).pendulum_effective_mass_kg;
  EXPECT_GT(m40, m0);
}

TEST(DirectionMapTest, Eq16RatiosMatchTheExactLinearisation) {
  const std::vector<MapDirection> dirs = {{0, 0.0, 0.0, Eigen::Vector3d::UnitX()},
                                          {1, 20.0, 30.0, direction_from_lat_lon_deg(20, 30)},
                                          {2, -45.0, -120.0, direction_from_lat_lon_deg(-45, -120)},
                                          {3, 70.0, 10.0, direction_from_lat_lon_deg(70, 10)}};
  const Eq16Map map = compute_eq16_map(shipped(), robot(), {"tcp", "tcp", ""}, dirs, 60.0, 0.002);
  const CoverLaw law(cover_law_params(shipped()));
  for (size_t i = 0; i < 3; ++i) {
    const auto& c = map.cells[i];
    ASSERT_TRUE(c.rig_ok);
    const double m_p = build_rig(struck_along(c.dir.u_W), robot(), shipped().postures.at("q_min")).pendulum_effective_mass_kg;
    EXPECT_NEAR(c.m_pendulum_kg / m_p, 1.0, 1e-12);
    for (size_t s = 0; s < map.rows.scenarios.size(); ++s) {
      const double v = map.rows.velocity_mps[s];
      const double exact = predict_eq16(law, c.m_u_max_kg, m_p, v).force_N / predict_eq16(law, c.m_u_min_kg, m_p, v).force_N;
      // log-log interpolation of a table of 201 exact nodes: error ~1e-6 (see ForceTable)
      EXPECT_NEAR(c.ratio[s] / exact, 1.0, 1e-5);
    }
  }
  EXPECT_FALSE(map.cells[3].rig_ok);  // 70 deg: outside the rig's band
  EXPECT_TRUE(std::isnan(map.cells[3].ratio[0]));
}

TEST(DirectionMapTest, DefaultDirectionReproducesTheIssuesMasses) {
  // an independent model quoted 4.43 / 5.38 kg along +x0 and a maximum m_u ratio of ~2.3
  // near the axis [0.91, 0.40, -0.10]; the map's grid is 2 deg, so the maximum is found
  // within 2 deg (cos 2 deg = 0.9994) of that axis and within 1 % of 2.3
  const Eq16Map map = compute_eq16_map(shipped(), robot(), {"tcp", "tcp", ""}, sphere_grid(91, 180), 60.0, 0.002);
  const Eq16MapRow* x0 = nullptr;
  const Eq16MapRow* best = nullptr;
  double lin_max = 0.0;
  for (const auto& c : map.cells) {
    if (c.dir.lat_deg == 0.0 && c.dir.lon_deg == 0.0) x0 = &c;
    if (!best || c.m_u_max_kg / c.m_u_min_kg > best->m_u_max_kg / best->m_u_min_kg) best = &c;
    lin_max = std::max(lin_max, c.linear_ratio_fixed);
  }
  ASSERT_NE(x0, nullptr);
  EXPECT_NEAR(x0->m_u_min_kg, 4.43, 0.005);
  EXPECT_NEAR(x0->m_u_max_kg, 5.38, 0.005);
  EXPECT_NEAR(best->m_u_max_kg / best->m_u_min_kg, 2.3, 0.023);
  EXPECT_GT(std::abs(best->dir.u_W.dot(Eigen::Vector3d(0.91, 0.40, -0.10).normalized())), std::cos(3.0 * M_PI / 180));
  EXPECT_LT(lin_max, 1.19 + 0.005);  // "stays below ~1.19" with the 1.75 kg pendulum
  EXPECT_NEAR(map.m_pendulum_x0_kg, 1.75, 0.005);
  EXPECT_TRUE(x0->lead_min.ok && x0->lead_max.ok) << "along the tool axis the fingertips are flush with the TCP";
}

TEST(DirectionMapTest, ReplayedDirectionAgreesWithEq16) {
  // a direction other than the default, inside the TCP's leading cone
  const Eigen::Vector3d u = direction_from_lat_lon_deg(-4.0, 4.0);
  const ExperimentConfig c = struck_along(u);
  const double v = shipped().scenario_velocity_mps.at("I");
  const ReplayResult r = run_replay(c, robot(), shipped().postures.at("q_min"), v, {false, false});
  ASSERT_TRUE(r.contact && r.velocity_ok && r.posture_ok) << (r.warnings.empty() ? "" : r.warnings.front());
  // eq. (16) is the undamped point-mass limit. Hunt-Crossley damping dissipates about
  // (2/3) alpha v of the impact energy by maximum compression (integral of F_el alpha
  // delta_dot with delta_dot ~ v sqrt(1 - (delta/delta_max)^2.5)), and the peak force goes
  // as energy^0.6 for Hertz: 0.6 (2/3) alpha v; the controlled multibody robot is not a point
  // mass: 3 % (the README's measured agreement at +x0)
  const double tol = 0.6 * (2.0 / 3.0) * c.cover.damping_s_per_m * v + 0.03;
  EXPECT_NEAR(r.peak_force_N / r.predicted_mu.force_N, 1.0, tol);
  const Eq16Map map = compute_eq16_map(shipped(), robot(), {"tcp", "tcp", ""}, {{0, -4.0, 4.0, u}}, 60.0, 0.002);
  EXPECT_NEAR(map.cells[0].m_u_min_kg / r.reflected_mass_normal_kg, 1.0, 1e-9);
  EXPECT_NEAR(map.cells[0].m_pendulum_kg / r.pendulum_effective_mass_kg, 1.0, 1e-12);
}

TEST(DirectionMapTest, ShippedFileLoadsAndTheLoaderIsStrict) {
  const DirectionMapConfig& m = shipped_map();
  EXPECT_EQ(m.eq16_latitudes * m.eq16_longitudes, 16380);
  EXPECT_GE(m.sim_latitudes * m.sim_longitudes, 200);
  EXPECT_EQ(m.sim_point, "tcp");
  const std::string ok =
      "eq16_grid: {latitudes: 5, longitudes: 8}\nsim_grid: {latitudes: 2, longitudes: 2}\nmax_elevation_deg: 60\n"
      "leading_tolerance_m: 0.002\nmatch_tolerance: 0.05\npoints:\n  - {name: tcp, point: tcp, note: x}\nsim_point: tcp\n";
  EXPECT_NO_THROW(parse_direction_map_config(ok, "t.yaml"));
  auto error_of = [](const std::string& text) {
    try {
      parse_direction_map_config(text, "t.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of(ok + "extra: 1\n").find("extra: unknown key"), std::string::npos) << error_of(ok + "extra: 1\n");
  std::string bad = ok;
  bad.replace(bad.find("sim_point: tcp"), 14, "sim_point: hand");
  EXPECT_NE(error_of(bad).find("sim_point"), std::string::npos);
  bad = ok;
  bad.replace(bad.find("max_elevation_deg: 60"), 21, "max_elevation_deg: 75");
  EXPECT_NE(error_of(bad).find("max_elevation_deg: expected a value in [0, 60]"), std::string::npos) << error_of(bad);
  bad = ok;
  bad.replace(bad.find("latitudes: 5"), 12, "latitudes: 2.5");
  EXPECT_NE(error_of(bad).find("eq16_grid.latitudes"), std::string::npos) << error_of(bad);
  // the document checks of every settings file: a duplicate key is an error, not the first one
  EXPECT_NE(error_of(ok + "sim_point: tcp\n").find("sim_point: duplicate key"), std::string::npos)
      << error_of(ok + "sim_point: tcp\n");
  EXPECT_NE(error_of(ok + "match_tolerance: 0.5\n").find("duplicate key"), std::string::npos);
  bad = ok;  // a missing key names what was not read
  bad.replace(bad.find("sim_point: tcp"), 14, "sim_pont: tcp");
  EXPECT_NE(error_of(bad).find("sim_point: missing (required); not yet read here: sim_pont"), std::string::npos)
      << error_of(bad);
  bad = ok;  // a single band cannot be drawn as the heat map (was an internal error at the plot)
  bad.replace(bad.find("sim_grid: {latitudes: 2"), 23, "sim_grid: {latitudes: 1");
  EXPECT_NE(error_of(bad).find("sim_grid.latitudes: expected an integer in [2, 1000], got 1"), std::string::npos)
      << error_of(bad);
  bad = ok;
  bad.replace(bad.find("name: tcp"), 9, "name: T/CP");
  EXPECT_NE(error_of(bad).find("points[0].name"), std::string::npos) << error_of(bad);
}

TEST(DirectionMapTest, SplitSimulatedMapMergesToTheSingleRun) {
  DirectionMapConfig mc = shipped_map();
  const std::vector<MapDirection> dirs = band_grid(1, 3, 60.0);  // lat 0: lon -180, -60, 60
  const RatioRows rr = ratio_rows(shipped());
  SimMapOptions o;
  o.threads = 2;
  const auto all = compute_sim_map(shipped(), robot(), mc, dirs, o);
  const std::string single = sim_map_csv(all, rr, "{}", 3);
  std::vector<SimMapCsv> parts;
  for (int k = 1; k <= 2; ++k) {
    SimMapOptions ok = o;
    ok.threads = 1;
    ok.shard = k;
    ok.shard_count = 2;
    const auto rows = compute_sim_map(shipped(), robot(), mc, dirs, ok);
    parts.push_back(parse_sim_map_csv(sim_map_csv(rows, rr, "{}", 3, k, 2), "part"));
  }
  EXPECT_EQ(sim_map_csv_text(merge_sim_map_parts({parts[1], parts[0]})), single);
  EXPECT_THROW(merge_sim_map_parts({parts[0]}), InputError);             // a shard missing
  EXPECT_THROW(merge_sim_map_parts({parts[0], parts[0]}), InputError);   // given twice
  SimMapCsv other = parts[1];
  other.header_json = "{\"other\":1}";
  EXPECT_THROW(merge_sim_map_parts({parts[0], other}), InputError);      // another map
  EXPECT_THROW(parse_sim_map_csv("index,lat_deg\n", "x.csv"), InputError);  // no format line
}

}  // namespace
}  // namespace mrms::studies
