#include "sim/motion/motion_strikes.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "src/common/errors.h"
#include "src/metrics/collision_force.h"
#include "src/robot/posture_metrics.h"

namespace mrms::motion {
namespace {

struct Candidate {
  Eigen::Index sample{-1};
  int point{-1};
  double ratio{0.0};
};

// the point with the highest speed / limit at a logged sample (fast enough to strike)
Candidate best_at(const ExecutionResult& ex, Eigen::Index c, double min_speed) {
  Candidate best;
  for (size_t p = 0; p < ex.points.size(); ++p) {
    const ExecutedPoint& ep = ex.points[p];
    const size_t k = static_cast<size_t>(c);
    if (ep.speed_mps[k] < min_speed || !std::isfinite(ep.limit_mps[k]) || !(ep.limit_mps[k] > 0.0)) continue;
    const double ratio = ep.speed_mps[k] / ep.limit_mps[k];
    if (ratio > best.ratio) best = {c, static_cast<int>(p), ratio};
  }
  return best;
}

}  // namespace

std::vector<MotionStrike> strike_motion(const collide::ExperimentConfig& cfg, const Robot& robot, const MotionPlan& plan,
                                        const ExecutionResult& ex, const StrikeSelection& sel) {
  // the instants: the tightest margins first, then evenly spaced ones, none closer than the
  // separation to one chosen before
  std::vector<std::pair<Candidate, std::string>> chosen;
  const auto far_enough = [&](Eigen::Index c) {
    for (const auto& [o, why] : chosen)
      if (std::abs(ex.t_s[static_cast<size_t>(c)] - ex.t_s[static_cast<size_t>(o.sample)]) < sel.min_separation_s)
        return false;
    return true;
  };
  std::vector<Candidate> all;
  for (Eigen::Index c = 0; c < static_cast<Eigen::Index>(ex.t_s.size()); ++c) {
    const Candidate b = best_at(ex, c, sel.min_speed_mps);
    if (b.point >= 0) all.push_back(b);
  }
  std::vector<Candidate> by_ratio = all;
  std::stable_sort(by_ratio.begin(), by_ratio.end(), [](const Candidate& a, const Candidate& b) { return a.ratio > b.ratio; });
  for (const Candidate& c : by_ratio) {
    if (static_cast<int>(chosen.size()) >= sel.tightest) break;
    if (far_enough(c.sample)) chosen.push_back({c, "tightest margin"});
  }
  const double T = ex.t_s.empty() ? 0.0 : ex.t_s.back();
  for (int k = 0; k < sel.evenly_spaced && !all.empty(); ++k) {
    const double t_want = T * (k + 0.5) / sel.evenly_spaced;
    const Candidate* near = nullptr;
    for (const Candidate& c : all)
      if (!near || std::abs(ex.t_s[static_cast<size_t>(c.sample)] - t_want) < std::abs(ex.t_s[static_cast<size_t>(near->sample)] - t_want))
        near = &c;
    if (near && far_enough(near->sample)) chosen.push_back({*near, "evenly spaced"});
  }
  std::sort(chosen.begin(), chosen.end(), [](const auto& a, const auto& b) { return a.first.sample < b.first.sample; });

  std::vector<MotionStrike> out;
  RobotKinematics kin(robot);
  Matrix3Xd J_v, J_w;
  for (const auto& [c, why] : chosen) {
    MotionStrike st;
    st.why = why;
    const size_t k = static_cast<size_t>(c.sample);
    st.t_s = ex.t_s[k];
    st.point = c.point;
    st.region = ex.points[static_cast<size_t>(c.point)].region[k];
    st.q = ex.q.col(c.sample);
    const PointOfInterest& poi = plan.limits.points[static_cast<size_t>(c.point)];
    const PostureMetrics pm = posture_metrics(kin, st.q, poi);
    kin.point_jacobian(poi, &J_v, &J_w);
    const Eigen::Vector3d v = J_v * ex.qd.col(c.sample);
    st.u_W = v.normalized();
    st.robot_speed_mps = v.norm();
    st.strike_speed_mps = st.robot_speed_mps + plan.limits.human_speed_mps;
    st.plan_limit_mps = ex.points[static_cast<size_t>(c.point)].limit_mps[k];
    const BodyRegion& region = *plan.limits.regions[static_cast<size_t>(st.region)];
    // the rig: the experiment's replay, this point and direction, the region as the target
    collide::ExperimentConfig rig = cfg;
    rig.strike.point = plan.point_labels[static_cast<size_t>(c.point)];
    rig.strike.direction_mode = collide::DirectionMode::kVector;
    rig.strike.direction_W = st.u_W;
    rig.target.kind = collide::TargetKind::kBodyRegion;
    rig.target.region = std::string(region.key);
    safety::StrikeCase sc;
    char label[32];
    std::snprintf(label, sizeof label, "t=%.3fs", st.t_s);
    sc.posture = label;
    sc.q_contact = st.q;
    sc.v_mps = st.strike_speed_mps;
    try {
      st.check = safety::check_region(rig, robot, sc, std::string(region.key));
      st.struck = true;
    } catch (const InputError& e) {
      st.skipped = e.what();  // e.g. the straight approach to this posture leaves the limits
      out.push_back(std::move(st));
      continue;
    }
    const double m_u = reflected_mass(pm.Lambda_v_inv, st.u_W);
    st.eq16_safe = collision_force_N(m_u, region.m_kg, region.k_N_per_m, st.strike_speed_mps) <= region.f_transient_N();
    st.finding = st.eq16_safe && !st.check.pass;
    if (st.finding && sel.vmax_for_findings) {
      try {
        safety::VmaxOptions vo;
        vo.max_speed_mps = std::max(2.0 * st.strike_speed_mps, 0.1);
        st.vmax = safety::find_vmax(rig, robot, sc, std::string(region.key), vo);
        st.have_vmax = true;
        const double v_eq16 = *transient_speed_limit_mps(region, m_u);
        st.needed_fraction = st.vmax.v_sim_mps / v_eq16;
      } catch (const InputError&) {
        st.have_vmax = false;
      }
    }
    out.push_back(std::move(st));
  }
  return out;
}

}  // namespace mrms::motion
