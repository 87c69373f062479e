#include "sim/studies/direction_map.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>

#include "sim/collide/rig.h"
#include "sim/collide/posture_pair.h"
#include "sim/collide/replay.h"
#include "src/common/errors.h"
#include "src/common/parallel_for.h"
#include "src/common/sharded_table.h"
#include "src/metrics/collision_force.h"
#include "src/metrics/reflected_mass.h"
#include "src/robot/posture_metrics.h"

namespace mrms::studies {

using namespace collide;  // the rig, replay and Table I this runs

namespace {

constexpr double kDeg = M_PI / 180.0;

// ---- geometry of the leading-point check --------------------------------------------------

// front-most point along u of a geom (MuJoCo sizes), and how far along u it lies
struct Support {
  Eigen::Vector3d p;
  double h;
};
Support support(int type, const Eigen::Vector3d& c, const Eigen::Matrix3d& R, const Eigen::Vector3d& s,
                const Eigen::Vector3d& u) {
  Eigen::Vector3d p = c;
  switch (type) {
    case mjGEOM_SPHERE: p += s[0] * u; break;
    case mjGEOM_CAPSULE: {
      const Eigen::Vector3d a = R.col(2);
      p += (a.dot(u) >= 0 ? 1.0 : -1.0) * s[1] * a + s[0] * u;
      break;
    }
    case mjGEOM_CYLINDER: {
      const Eigen::Vector3d a = R.col(2);
      p += (a.dot(u) >= 0 ? 1.0 : -1.0) * s[1] * a;
      const Eigen::Vector3d radial = u - u.dot(a) * a;
      if (radial.norm() > 1e-12) p += s[0] * radial.normalized();
      break;
    }
    default:  // box; an ellipsoid as its bounding box (conservative)
      for (int i = 0; i < 3; ++i) p += (R.col(i).dot(u) >= 0 ? 1.0 : -1.0) * s[i] * R.col(i);
      break;
  }
  return {p, p.dot(u)};
}

// the cover's energy-equivalent peak force of eq. (16) as a function of the reduced mass, per
// speed: exact (predict_eq16) at log-spaced nodes, interpolated linearly in log-log between.
// ln F is within 1e-5 of a straight line in ln mu over a node spacing of 1/200 of the range
// (F ~ mu^0.6 for Hertz, the layer correction bends it slowly), so the table is exact to
// ~1e-6 relative; the test compares it with predict_eq16 directly.
class ForceTable {
 public:
  ForceTable(const CoverLaw& law, double v_mps, double mu_lo, double mu_hi) {
    ln_lo_ = std::log(mu_lo * 0.999);
    const double ln_hi = std::log(mu_hi * 1.001);
    step_ = (ln_hi - ln_lo_) / (kNodes - 1);
    for (int i = 0; i < kNodes; ++i) {
      const double mu = std::exp(ln_lo_ + i * step_);
      ln_f_[i] = std::log(linearise_energy_equivalent(law, mu, v_mps).peak_force_N);
    }
  }
  double force_N(double mu_kg) const {
    const double x = (std::log(mu_kg) - ln_lo_) / step_;
    MRMS_CHECK(x >= 0 && x <= kNodes - 1, "force table queried outside its range");
    const int i = std::min(static_cast<int>(x), kNodes - 2);
    const double t = x - i;
    return std::exp((1 - t) * ln_f_[i] + t * ln_f_[i + 1]);
  }

 private:
  static constexpr int kNodes = 201;
  double ln_lo_{0}, step_{1};
  double ln_f_[kNodes]{};
};

ExperimentConfig with_strike(const ExperimentConfig& cfg, const std::string& point, const Eigen::Vector3d& u) {
  ExperimentConfig c = cfg;
  c.strike.point = point;
  c.strike.direction_mode = DirectionMode::kVector;
  c.strike.direction_W = u.normalized();
  return c;
}

const Eigen::VectorXd& posture(const ExperimentConfig& cfg, const std::string& name) {
  const auto it = cfg.postures.find(name);
  if (it == cfg.postures.end())
    throw InputError(cfg.source + ": postures: collide map needs a posture named '" + name + "'");
  return it->second;
}

bool rig_accepts(const Eigen::Vector3d& u, double max_elevation_deg) {
  // the same test as build_rig's, and the configured band inside it
  const double lat = std::asin(std::clamp(u.z(), -1.0, 1.0)) / kDeg;
  return std::abs(lat) <= max_elevation_deg + 1e-9 && std::hypot(u.x(), u.y()) >= 0.5;
}

}  // namespace

// ---- grids --------------------------------------------------------------------------------

Eigen::Vector3d direction_from_lat_lon_deg(double lat_deg, double lon_deg) {
  const double la = lat_deg * kDeg, lo = lon_deg * kDeg;
  return {std::cos(la) * std::cos(lo), std::cos(la) * std::sin(lo), std::sin(la)};
}

namespace {
std::vector<MapDirection> grid(int n_lat, int n_lon, double lat_lo, double lat_hi) {
  if (n_lat < 1 || n_lon < 1) throw InputError("map grid: expected at least one latitude and one longitude");
  std::vector<MapDirection> d;
  d.reserve(static_cast<size_t>(n_lat) * n_lon);
  for (int i = 0; i < n_lat; ++i) {
    double lat = lat_lo + (i + 0.5) * (lat_hi - lat_lo) / n_lat;
    if (std::abs(lat) < 1e-12) lat = 0.0;
    for (int j = 0; j < n_lon; ++j) {
      const double lon = -180.0 + j * 360.0 / n_lon;
      d.push_back({static_cast<int>(d.size()), lat, lon, direction_from_lat_lon_deg(lat, lon)});
    }
  }
  return d;
}
}  // namespace

std::vector<MapDirection> sphere_grid(int n_lat, int n_lon) { return grid(n_lat, n_lon, -90.0, 90.0); }
std::vector<MapDirection> band_grid(int n_lat, int n_lon, double max_lat_deg) {
  return grid(n_lat, n_lon, -max_lat_deg, max_lat_deg);
}

RatioRows ratio_rows(const ExperimentConfig& cfg) {
  const std::vector<PosturePair> pairs = posture_pairs(cfg);
  if (pairs.empty())
    throw InputError(cfg.source + ": paper: expected a scenario with two postures of different MRM in its rows (the force "
                     "ratio the direction map compares)");
  RatioRows r;
  r.low = pairs.front().low;
  r.high = pairs.front().high;
  for (const PosturePair& p : pairs) {
    // one pair of postures for the whole map: its directions and leading points are theirs
    if (p.low != r.low || p.high != r.high)
      throw InputError(cfg.source + ": paper: the direction map compares one pair of postures in every scenario, but scenario " +
                       pairs.front().scenario + " compares " + pairs.front().label() + " and scenario " + p.scenario +
                       " compares " + p.label());
    r.scenarios.push_back(p.scenario);
    r.velocity_mps.push_back(p.velocity_mps);
    r.paper_ratio.push_back(p.paper_ratio());
  }
  return r;
}

// ---- leading-point check ----------------------------------------------------------------

LeadingGeometry::LeadingGeometry(const ExperimentConfig& cfg, const Robot& robot, const Eigen::VectorXd& q,
                                 const std::string& point) {
  const ExperimentConfig c = with_strike(cfg, point, Eigen::Vector3d::UnitX());
  const Rig rig = build_rig(c, robot, q);
  const mjModel* m = rig.model.get();
  MjDataPtr data = make_data(m);
  for (int i = 0; i < rig.robot_dof; ++i) data->qpos[i] = q[i];
  mj_kinematics(m, data.get());
  p_W_ = rig.p_contact_W;
  footprint_m_ = std::sqrt(0.5) * cfg.pendulum.plate_side_m;
  const int impactor = mj_name2id(m, mjOBJ_GEOM, "impactor");
  for (int gid = 0; gid < m->ngeom; ++gid) {
    // robot geoms carry contype 2 (urdf_to_mjcf.h); the impactor is the named point itself
    if (gid == impactor || m->geom_contype[gid] != 2) continue;
    Box b;
    b.type = m->geom_type[gid];
    b.c = Eigen::Map<const Eigen::Vector3d>(data->geom_xpos + 3 * gid);
    b.R = Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(data->geom_xmat + 9 * gid);
    b.size = Eigen::Map<const Eigen::Vector3d>(m->geom_size + 3 * gid);
    geoms_.push_back(b);
  }
}

LeadCheck LeadingGeometry::check(const Eigen::Vector3d& u, double tolerance_m) const {
  LeadCheck r;
  r.lead_gap_m = -INFINITY;
  const double h0 = p_W_.dot(u);
  for (const Box& b : geoms_) {
    const Support s = support(b.type, b.c, b.R, b.size, u);
    // only geometry in front of the plate can touch it first (the support point as its proxy)
    const Eigen::Vector3d d = s.p - p_W_;
    if ((d - d.dot(u) * u).norm() > footprint_m_) continue;
    if (s.h - h0 > r.lead_gap_m) {
      r.lead_gap_m = s.h - h0;
      r.lead_offset_m = d.norm();
    }
  }
  if (!std::isfinite(r.lead_gap_m)) r.lead_gap_m = -1.0;  // nothing in the footprint at all
  r.ok = r.lead_gap_m <= tolerance_m;
  return r;
}

// ---- eq. (16) map ---------------------------------------------------------------------------

Eq16Map compute_eq16_map(const ExperimentConfig& cfg, const Robot& robot, const MapPoint& point,
                         const std::vector<MapDirection>& dirs, double max_elevation_deg, double leading_tolerance_m) {
  const auto t0 = std::chrono::steady_clock::now();
  Eq16Map map;
  map.point = point;
  map.rows = ratio_rows(cfg);
  const Eigen::VectorXd& q_min = posture(cfg, map.rows.low);
  const Eigen::VectorXd& q_max = posture(cfg, map.rows.high);
  robot.check_posture(q_min, false);
  robot.check_posture(q_max, false);
  const PointOfInterest poi = robot.point(point.point);
  RobotKinematics kin(robot);
  const PostureMetrics pm_min = posture_metrics(kin, q_min, poi), pm_max = posture_metrics(kin, q_max, poi);
  if (pm_min.status == MetricsStatus::kSingular || pm_max.status == MetricsStatus::kSingular)
    throw InputError("point '" + point.point + "': a posture is singular there");
  const LeadingGeometry lead_min(cfg, robot, q_min, point.point), lead_max(cfg, robot, q_max, point.point);

  // the pendulum's effective mass depends on the rig's orientation only through the latitude
  // (the device turns about the vertical with the azimuth): one rig per latitude row
  std::map<double, double> m_pend_at_lat;
  auto m_pendulum = [&](const MapDirection& d) {
    const auto it = m_pend_at_lat.find(d.lat_deg);
    if (it != m_pend_at_lat.end()) return it->second;
    const double m = build_rig(with_strike(cfg, point.point, d.u_W), robot, q_min).pendulum_effective_mass_kg;
    ++map.rig_builds;
    m_pend_at_lat[d.lat_deg] = m;
    return m;
  };
  map.m_pendulum_x0_kg = build_rig(with_strike(cfg, point.point, Eigen::Vector3d::UnitX()), robot, q_min).pendulum_effective_mass_kg;
  ++map.rig_builds;

  map.cells.resize(dirs.size());
  double mu_lo = INFINITY, mu_hi = 0.0;
  for (size_t i = 0; i < dirs.size(); ++i) {
    Eq16MapRow& c = map.cells[i];
    c.dir = dirs[i];
    const Eigen::Vector3d& u = dirs[i].u_W;
    c.rig_ok = rig_accepts(u, max_elevation_deg);
    c.lead_min = lead_min.check(u, leading_tolerance_m);
    c.lead_max = lead_max.check(u, leading_tolerance_m);
    c.m_u_min_kg = reflected_mass(pm_min.Lambda_v_inv, u);
    c.m_u_max_kg = reflected_mass(pm_max.Lambda_v_inv, u);
    c.m_pendulum_kg = c.rig_ok ? m_pendulum(dirs[i]) : NAN;
    const double mp = map.m_pendulum_x0_kg;
    c.linear_ratio_fixed = std::sqrt(reduced_mass_kg(c.m_u_max_kg, mp) / reduced_mass_kg(c.m_u_min_kg, mp));
    if (c.rig_ok) {
      for (double m_r : {c.m_u_min_kg, c.m_u_max_kg}) {
        const double mu = reduced_mass_kg(m_r, c.m_pendulum_kg);
        mu_lo = std::min(mu_lo, mu);
        mu_hi = std::max(mu_hi, mu);
      }
    }
  }
  const CoverLaw law(cover_law_params(cfg));
  std::vector<ForceTable> tables;
  if (mu_hi > 0.0)
    for (double v : map.rows.velocity_mps) tables.emplace_back(law, v, mu_lo, mu_hi);
  for (Eq16MapRow& c : map.cells) {
    c.ratio.assign(map.rows.scenarios.size(), NAN);
    if (!c.rig_ok) continue;
    const double mu_min = reduced_mass_kg(c.m_u_min_kg, c.m_pendulum_kg);
    const double mu_max = reduced_mass_kg(c.m_u_max_kg, c.m_pendulum_kg);
    for (size_t s = 0; s < tables.size(); ++s) c.ratio[s] = tables[s].force_N(mu_max) / tables[s].force_N(mu_min);
  }
  map.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return map;
}

// ---- simulated map ----------------------------------------------------------------------

std::vector<SimMapRow> compute_sim_map(const ExperimentConfig& cfg, const Robot& robot, const DirectionMapConfig& mc,
                                       const std::vector<MapDirection>& dirs, const SimMapOptions& o) {
  if (o.threads < 1) throw InputError("--threads: expected a count >= 1, got " + std::to_string(o.threads));
  const ShardRange range = shard_range(static_cast<int>(dirs.size()), o.shard, o.shard_count);
  const RatioRows rr = ratio_rows(cfg);
  const auto pit = std::find_if(mc.points.begin(), mc.points.end(), [&](const MapPoint& p) { return p.name == mc.sim_point; });
  MRMS_CHECK(pit != mc.points.end(), "sim_point is validated by the config loader");
  const std::string point = pit->point;
  const Eigen::VectorXd& q_min = posture(cfg, rr.low);
  const Eigen::VectorXd& q_max = posture(cfg, rr.high);
  const LeadingGeometry lead_min(cfg, robot, q_min, point), lead_max(cfg, robot, q_max, point);
  const int n = range.end - range.begin;
  const int n_sc = static_cast<int>(rr.scenarios.size());
  std::vector<SimMapRow> rows(static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    SimMapRow& r = rows[static_cast<size_t>(i)];
    r.dir = dirs[static_cast<size_t>(range.begin + i)];
    r.rig_ok = rig_accepts(r.dir.u_W, mc.max_elevation_deg);
    r.lead_min = lead_min.check(r.dir.u_W, mc.leading_tolerance_m);
    r.lead_max = lead_max.check(r.dir.u_W, mc.leading_tolerance_m);
    r.q_min.resize(static_cast<size_t>(n_sc));
    r.q_max.resize(static_cast<size_t>(n_sc));
  }
  // one job per replay (direction x posture x scenario)
  const int tasks = n * 2 * n_sc;
  ReplayOptions ro;
  ro.log_series = false;
  ro.log_states = false;
  ParallelHooks hooks;
  if (o.progress)
    hooks.progress = [](int d, int total) {
      std::fprintf(stderr, "\rcollide map: %d / %d replays", d, total);
      if (d == total) std::fprintf(stderr, "\n");
    };
  parallel_for(
      tasks, o.threads,
      [&](int t, int) {
        const int i = t / (2 * n_sc), k = t % (2 * n_sc), s = k / 2;
        const bool high = k % 2 == 1;
        SimMapRow& row = rows[static_cast<size_t>(i)];
        SimCell& cell = high ? row.q_max[static_cast<size_t>(s)] : row.q_min[static_cast<size_t>(s)];
        if (!row.rig_ok) {
          cell.status = "outside the rig's band";
          return;
        }
        try {
          const ReplayResult r = run_replay(with_strike(cfg, point, row.dir.u_W), robot, high ? q_max : q_min,
                                            rr.velocity_mps[static_cast<size_t>(s)], ro);
          cell.ran = true;
          cell.peak_300hz_N = r.peak_sensor_300hz_N;
          cell.peak_full_N = r.peak_force_N;
          cell.predicted_mu_N = r.predicted_mu.force_N;
          cell.m_u_kg = r.reflected_mass_normal_kg;
          cell.m_pendulum_kg = r.pendulum_effective_mass_kg;
          cell.ok = strike_outcome(r).struck;
          cell.status = cell.ok ? "ok" : (r.warnings.empty() ? "checks failed" : r.warnings.front());
        } catch (const InputError& e) {
          cell.status = std::string("refused: ") + e.what();
        }
      },
      hooks);
  return rows;
}

// ---- verdict ------------------------------------------------------------------------------

MapVerdict map_verdict(const std::string& what, const std::vector<MapDirection>& dirs,
                       const std::vector<std::vector<double>>& values, const std::vector<bool>& feasible,
                       const RatioRows& rr, double tol) {
  MRMS_CHECK(values.size() == dirs.size() && feasible.size() == dirs.size(), "one value row per direction");
  MapVerdict v;
  v.what = what;
  const size_t n_sc = rr.scenarios.size();
  v.max_ratio.assign(n_sc, NAN);
  v.argmax.resize(n_sc);
  v.ratio_at_x0.assign(n_sc, NAN);
  for (size_t i = 0; i < dirs.size(); ++i) {
    if (dirs[i].lat_deg == 0.0 && dirs[i].lon_deg == 0.0)
      for (size_t s = 0; s < n_sc; ++s) v.ratio_at_x0[s] = values[i][s];
    if (!feasible[i]) continue;
    bool all_finite = true;
    for (size_t s = 0; s < n_sc; ++s) all_finite = all_finite && std::isfinite(values[i][s]);
    if (!all_finite) continue;
    ++v.directions;
    bool match = true;
    for (size_t s = 0; s < n_sc; ++s) {
      const double x = values[i][s];
      if (!(x <= v.max_ratio[s])) {
        v.max_ratio[s] = x;
        v.argmax[s] = dirs[i];
      }
      match = match && std::abs(x - rr.paper_ratio[s]) <= tol;
    }
    if (match) v.matches.push_back(dirs[i]);
  }
  return v;
}

}  // namespace mrms::studies