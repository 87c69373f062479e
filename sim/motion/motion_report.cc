#include "sim/motion/motion_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>

#include "src/common/number_format.h"
#include "src/common/result_table.h"

namespace mrms::motion {
namespace {

using Json = nlohmann::ordered_json;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string fixed(double x, int decimals) {
  if (!std::isfinite(x)) return "-";
  char f[16];
  std::snprintf(f, sizeof f, "%%.%df", decimals);
  return formatted(f, x);
}
std::string percent(double fraction) { return std::isfinite(fraction) ? formatted("%+.1f %%", 100.0 * fraction) : "-"; }
double finite_or_nan(double x) { return std::isfinite(x) ? x : kNaN; }

const char* status_of(const StrategyPlan& sp) {
  if (!sp.run) return "not_run";
  if (!sp.resolved.complete) return "stopped";
  if (!sp.timed.feasible) return "no_time_scaling";
  return "ok";
}

// runs of consecutive samples with the same binding constraint
struct BindingRun {
  std::string label;
  size_t first{0}, last{0};
};
std::vector<BindingRun> binding_runs(const MotionPlan& plan, const Robot& robot, const StrategyPlan& sp) {
  std::vector<BindingRun> runs;
  const TimedMotion& tm = sp.timed;
  for (size_t i = 0; i < tm.binding.size(); ++i) {
    const std::string l = binding_label(tm.binding[i], plan.limits, robot, plan.point_labels);
    if (runs.empty() || runs.back().label != l) runs.push_back({l, i, i});
    else runs.back().last = i;
  }
  return runs;
}

// the share of the cycle time each constraint binds
std::vector<std::pair<std::string, double>> binding_shares(const MotionPlan& plan, const Robot& robot, const StrategyPlan& sp) {
  std::vector<std::pair<std::string, double>> shares;
  const TimedMotion& tm = sp.timed;
  for (const BindingRun& r : binding_runs(plan, robot, sp)) {
    // a run holds the time from its first sample to the next run's first
    const double t0 = tm.t_s[r.first], t1 = tm.t_s[std::min(r.last + 1, tm.t_s.size() - 1)];
    auto it = std::find_if(shares.begin(), shares.end(), [&](const auto& p) { return p.first == r.label; });
    if (it == shares.end()) shares.push_back({r.label, t1 - t0});
    else it->second += t1 - t0;
  }
  const double T = tm.cycle_time_s();
  for (auto& p : shares) p.second /= T;
  std::stable_sort(shares.begin(), shares.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  return shares;
}

std::string trajectory_csv(const Robot& robot, const TimedMotion& tm) {
  std::vector<std::string> header{"time"};
  for (const JointInfo& j : robot.joints()) header.push_back(csv_field(j.name));
  std::string out = csv_line(header);
  for (size_t i = 0; i < tm.t_s.size(); ++i) {
    std::vector<std::string> f{exact_number(tm.t_s[i])};
    for (Eigen::Index j = 0; j < tm.q.rows(); ++j) f.push_back(exact_number(tm.q(j, static_cast<Eigen::Index>(i))));
    out += csv_line(f);
  }
  return out;
}

std::string samples_csv(const MotionPlan& plan, const Robot& robot, const StrategyPlan& sp) {
  const TimedMotion& tm = sp.timed;
  using Col = TableColumn<size_t>;
  std::vector<Col> cols;
  const auto num = [](std::string key, std::function<double(size_t)> f) {
    return Col{std::move(key), [f](const size_t& i) { return Cell::number_or_empty(finite_or_nan(f(i))); }};
  };
  cols.push_back(num("s_m", [&](size_t i) { return tm.s_m[i]; }));
  cols.push_back(num("t_s", [&](size_t i) { return tm.t_s[i]; }));
  cols.push_back(num("sdot_mps", [&](size_t i) { return tm.sd[i]; }));
  cols.push_back(num("sddot_mps2", [&](size_t i) { return tm.sdd[i]; }));
  for (int j = 0; j < robot.dof(); ++j) {
    const std::string& name = robot.joints()[static_cast<size_t>(j)].name;
    cols.push_back(num("q_" + name + "_rad", [&, j](size_t i) { return tm.q(j, static_cast<Eigen::Index>(i)); }));
  }
  for (int j = 0; j < robot.dof(); ++j) {
    const std::string& name = robot.joints()[static_cast<size_t>(j)].name;
    cols.push_back(num("qd_" + name + "_rad_s", [&, j](size_t i) { return tm.qd(j, static_cast<Eigen::Index>(i)); }));
  }
  for (size_t p = 0; p < tm.points.size(); ++p) {
    const std::string& L = plan.point_labels[p];
    const PointTrack& pt = tm.points[p];
    cols.push_back(num("speed_" + L + "_mps", [&pt](size_t i) { return pt.speed_mps[i]; }));
    cols.push_back(num("limit_" + L + "_mps", [&pt](size_t i) { return pt.limit_mps[i]; }));
    cols.push_back(num("mass_" + L + "_kg", [&pt](size_t i) { return pt.mass_kg[i]; }));
    cols.push_back(num("m_u_" + L + "_kg", [&pt](size_t i) { return pt.m_u_kg[i]; }));
    cols.push_back(num("mrm_" + L + "_kg", [&pt](size_t i) { return pt.mrm_kg[i]; }));
    for (size_t r = 0; r < plan.limits.regions.size(); ++r)
      cols.push_back(num("limit_" + L + "_" + std::string(plan.limits.regions[r]->key) + "_mps",
                         [&pt, r](size_t i) { return pt.region_limit_mps[r][i]; }));
  }
  if (!sp.attractor_mrm_kg.empty())
    cols.push_back(num("attractor_mrm_kg", [&](size_t i) { return sp.attractor_mrm_kg[i]; }));
  cols.push_back(Col{"binding", [&](const size_t& i) {
                       return Cell::text(binding_label(tm.binding[i], plan.limits, robot, plan.point_labels));
                     }});
  std::vector<size_t> rows(tm.t_s.size());
  for (size_t i = 0; i < rows.size(); ++i) rows[i] = i;
  return ResultTable<size_t>(cols).csv(rows);
}

Json worst_json(const MotionPlan& plan, const WorstMargin& w) {
  if (w.sample < 0) return nullptr;
  return Json{{"margin_mps", w.margin_mps},
              {"speed_over_limit", w.ratio},
              {"s_m", w.s_m},
              {"t_s", w.t_s},
              {"point", plan.point_labels[static_cast<size_t>(w.point)]},
              {"region", std::string(plan.limits.regions[static_cast<size_t>(w.region)]->key)}};
}

Json strike_json(const MotionPlan& plan, const MotionStrike& s) {
  Json j{{"why", s.why},
         {"t_s", s.t_s},
         {"point", plan.point_labels[static_cast<size_t>(s.point)]},
         {"region", std::string(plan.limits.regions[static_cast<size_t>(s.region)]->key)},
         {"q_rad", std::vector<double>(s.q.data(), s.q.data() + s.q.size())},
         {"direction_W", {s.u_W.x(), s.u_W.y(), s.u_W.z()}},
         {"robot_speed_mps", s.robot_speed_mps},
         {"strike_speed_mps", s.strike_speed_mps},
         {"plan_limit_mps", finite_or_nan(s.plan_limit_mps)},
         {"struck", s.struck}};
  if (!s.struck) {
    j["skipped"] = s.skipped;
    return j;
  }
  j["m_u_kg"] = s.check.m_u_kg;
  j["mrm_kg"] = s.check.mrm_kg;
  j["peak_force_N"] = s.check.peak_force_N;
  j["eq16_mu_N"] = s.check.eq16_mu_N;
  j["limit_transient_N"] = s.check.limit_transient_N;
  j["verdict"] = s.check.verdict;
  j["eq16_safe"] = s.eq16_safe;
  j["finding"] = s.finding;
  j["warnings"] = s.check.warnings;
  if (s.have_vmax) {
    j["v_sim_safe_mps"] = s.vmax.v_sim_mps;
    j["v_sim_capped"] = s.vmax.capped;
    j["needed_fraction_of_eq16_limit"] = s.needed_fraction;
  }
  return j;
}

Json strategy_json(const MotionPlan& plan, const Robot& robot, const StrategyPlan& sp, const StrategyChecks* c) {
  Json j{{"strategy", to_string(sp.strategy)}, {"status", status_of(sp)}};
  if (!sp.ok()) {
    j["message"] = sp.failure();
    if (sp.run && !sp.resolved.complete) j["stopped_at_s_m"] = sp.resolved.s.back();
    j["notes"] = sp.resolved.notes;
    return j;
  }
  const TimedMotion& tm = sp.timed;
  j["cycle_time_s"] = tm.cycle_time_s();
  j["reduction_vs_baseline"] = finite_or_nan(cycle_time_reduction(plan, sp));
  j["start_posture_rad"] = std::vector<double>(sp.resolved.q_start.data(), sp.resolved.q_start.data() + sp.resolved.q_start.size());
  j["mean_mrm_kg"] = sp.mean_mrm_kg;
  j["max_mrm_kg"] = sp.max_mrm_kg;
  j["mean_mass_kg"] = sp.mean_mass_kg;
  j["mass"] = to_string(plan.limits.mass);
  j["worst_margin"] = worst_json(plan, sp.worst);
  Json shares = Json::object();
  for (const auto& [label, share] : binding_shares(plan, robot, sp)) shares[label] = share;
  j["binding_share_of_cycle_time"] = shares;
  Json runs = Json::array();
  for (const BindingRun& r : binding_runs(plan, robot, sp))
    runs.push_back({{"constraint", r.label},
                    {"from_s_m", tm.s_m[r.first]},
                    {"to_s_m", tm.s_m[r.last]},
                    {"from_t_s", tm.t_s[r.first]},
                    {"to_t_s", tm.t_s[r.last]},
                    {"samples", r.last - r.first + 1}});
  j["binding"] = runs;
  j["samples"] = tm.t_s.size();
  j["max_pose_error_m"] = sp.resolved.max_pose_error_m;
  j["max_pose_error_rad"] = sp.resolved.max_pose_error_rad;
  j["min_task_sigma"] = sp.resolved.min_sigma;
  j["notes"] = sp.resolved.notes;
  if (!c) return j;
  if (c->file.run)
    j["file_check"] = {{"point", c->file.point},
                       {"violations", c->file.violations},
                       {"worst_speed_over_limit", c->file.worst_ratio},
                       {"max_speed_difference_over_limit", c->file.max_speed_difference}};
  if (c->executed) {
    const ExecutionResult& e = c->execution;
    j["execution"] = {{"timestep_s", e.timestep_s},
                      {"max_joint_error_rad", e.max_joint_error_rad},
                      {"max_joint_error_joint", e.max_joint_error_joint >= 0 ? robot.joints()[static_cast<size_t>(e.max_joint_error_joint)].name : ""},
                      {"max_joint_error_t_s", e.max_joint_error_t_s},
                      {"rms_joint_error_rad", e.rms_joint_error_rad},
                      {"max_tcp_error_m", e.max_tcp_error_m},
                      {"worst_speed_over_limit", e.worst_ratio},
                      {"worst_t_s", e.worst_t_s},
                      {"plan_worst_speed_over_limit", e.plan_worst_ratio},
                      {"torque_clamped_steps", e.torque_clamped_steps},
                      {"steps", e.steps},
                      {"mujoco_instabilities", e.mujoco_instabilities}};
  }
  if (c->struck) {
    Json st = Json::array();
    for (const MotionStrike& s : c->strikes) st.push_back(strike_json(plan, s));
    j["strikes"] = st;
  }
  return j;
}

std::string execution_csv(const MotionPlan& plan, const Robot& robot, const ExecutionResult& e) {
  using Col = TableColumn<size_t>;
  std::vector<Col> cols;
  const auto num = [](std::string key, std::function<double(size_t)> f) {
    return Col{std::move(key), [f](const size_t& i) { return Cell::number_or_empty(finite_or_nan(f(i))); }};
  };
  cols.push_back(num("t_s", [&](size_t i) { return e.t_s[i]; }));
  for (int j = 0; j < robot.dof(); ++j) {
    const std::string& name = robot.joints()[static_cast<size_t>(j)].name;
    cols.push_back(num("q_" + name + "_rad", [&, j](size_t i) { return e.q(j, static_cast<Eigen::Index>(i)); }));
    cols.push_back(num("q_ref_" + name + "_rad", [&, j](size_t i) { return e.q_ref(j, static_cast<Eigen::Index>(i)); }));
  }
  cols.push_back(num("tcp_error_m", [&](size_t i) { return e.tcp_error_m[i]; }));
  for (size_t p = 0; p < e.points.size(); ++p) {
    const std::string& L = plan.point_labels[p];
    const ExecutedPoint& ep = e.points[p];
    cols.push_back(num("speed_" + L + "_mps", [&ep](size_t i) { return ep.speed_mps[i]; }));
    cols.push_back(num("limit_" + L + "_mps", [&ep](size_t i) { return ep.limit_mps[i]; }));
    cols.push_back(num("mass_" + L + "_kg", [&ep](size_t i) { return ep.mass_kg[i]; }));
  }
  std::vector<size_t> rows(e.t_s.size());
  for (size_t i = 0; i < rows.size(); ++i) rows[i] = i;
  return ResultTable<size_t>(cols).csv(rows);
}

std::string strikes_csv(const MotionPlan& plan, const std::vector<MotionStrike>& strikes) {
  using Col = TableColumn<MotionStrike>;
  const auto num = [](std::string key, std::function<double(const MotionStrike&)> f) {
    return Col{std::move(key), [f](const MotionStrike& s) { return Cell::number_or_empty(finite_or_nan(f(s))); }};
  };
  std::vector<Col> cols{
      Col{"why", [](const MotionStrike& s) { return Cell::text(s.why); }},
      num("t_s", [](const MotionStrike& s) { return s.t_s; }),
      Col{"point", [&](const MotionStrike& s) { return Cell::text(plan.point_labels[static_cast<size_t>(s.point)]); }},
      Col{"region",
          [&](const MotionStrike& s) { return Cell::text(std::string(plan.limits.regions[static_cast<size_t>(s.region)]->key)); }},
      num("strike_speed_mps", [](const MotionStrike& s) { return s.strike_speed_mps; }),
      num("plan_limit_mps", [](const MotionStrike& s) { return s.plan_limit_mps; }),
      num("m_u_kg", [](const MotionStrike& s) { return s.struck ? s.check.m_u_kg : kNaN; }),
      num("eq16_mu_N", [](const MotionStrike& s) { return s.struck ? s.check.eq16_mu_N : kNaN; }),
      num("peak_force_N", [](const MotionStrike& s) { return s.struck ? s.check.peak_force_N : kNaN; }),
      num("limit_transient_N", [](const MotionStrike& s) { return s.struck ? s.check.limit_transient_N : kNaN; }),
      Col{"verdict", [](const MotionStrike& s) { return Cell::text(s.struck ? s.check.verdict : "not struck: " + s.skipped); }},
      Col{"finding", [](const MotionStrike& s) { return Cell::flag(s.finding); }},
      num("v_sim_safe_mps", [](const MotionStrike& s) { return s.have_vmax ? s.vmax.v_sim_mps : kNaN; }),
      num("needed_fraction", [](const MotionStrike& s) { return s.have_vmax ? s.needed_fraction : kNaN; }),
  };
  return ResultTable<MotionStrike>(cols).csv(strikes);
}

std::vector<double> nan_above(std::vector<double> v, double cap) {
  for (double& x : v)
    if (!std::isfinite(x) || x > cap) x = kNaN;
  return v;
}

std::string point_name(const std::string& label) { return label == "tcp" ? "TCP" : label; }

}  // namespace

double cycle_time_reduction(const MotionPlan& plan, const StrategyPlan& s) {
  const StrategyPlan* b = plan.find(Strategy::kBaseline);
  if (!b || !b->ok() || !s.ok()) return kNaN;
  return (b->timed.cycle_time_s() - s.timed.cycle_time_s()) / b->timed.cycle_time_s();
}

std::vector<std::pair<std::string, std::string>> motion_result_files(const MotionPlan& plan, const Robot& robot,
                                                                     const std::vector<StrategyChecks>& checks,
                                                                     const std::string& robot_json) {
  std::vector<std::pair<std::string, std::string>> files;
  Json top;
  top["tool"] = "motion";
  const MotionTask& t = plan.task;
  Json wps = Json::array();
  for (const Waypoint& w : t.waypoints)
    wps.push_back({{"position_m", {w.p_tcp_W.x(), w.p_tcp_W.y(), w.p_tcp_W.z()}},
                   {"tool_axis", {w.tool_axis_W.x(), w.tool_axis_W.y(), w.tool_axis_W.z()}},
                   {"blend_m", w.blend_m}});
  top["task"] = {{"name", t.name},
                 {"description", t.description},
                 {"file", std::filesystem::path(t.source).filename().string()},
                 {"orientation", to_string(t.orientation)},
                 {"waypoints", wps},
                 {"path_length_m", plan.path.length_m()},
                 {"stops_m", plan.path.stops_m()},
                 {"samples", plan.grid.s.size()}};
  Json regions = Json::array();
  for (const BodyRegion* r : plan.limits.regions) regions.push_back(std::string(r->key));
  const JointLimits& l = t.limits;
  top["settings"] = {
      {"regions", regions},
      {"points", plan.point_labels},
      {"mass", to_string(plan.limits.mass)},
      {"human_speed_mps", plan.limits.human_speed_mps},
      {"speed_limit_fraction", kSpeedLimitFraction},
      {"limits",
       {{"joints", l.joints},
        {"lower_rad", std::vector<double>(l.lower_rad.data(), l.lower_rad.data() + l.lower_rad.size())},
        {"upper_rad", std::vector<double>(l.upper_rad.data(), l.upper_rad.data() + l.upper_rad.size())},
        {"velocity_rad_s", std::vector<double>(l.velocity_rad_s.data(), l.velocity_rad_s.data() + l.velocity_rad_s.size())},
        {"acceleration_rad_s2",
         std::vector<double>(l.acceleration_rad_s2.data(), l.acceleration_rad_s2.data() + l.acceleration_rad_s2.size())},
        {"position_source", l.position_source},
        {"velocity_source", l.velocity_source},
        {"acceleration_source", l.acceleration_source},
        {"effort", "the robot file's effort limits (the executing controller's torque clamp)"}}},
      {"redundancy",
       {{"local_gain", t.redundancy.local_gain},
        {"database_gain_per_m", t.redundancy.database_gain_per_m},
        {"database_knot_spacing_m", t.redundancy.database_knot_spacing_m},
        {"database_switch_fraction", t.redundancy.database_switch_fraction},
        {"limit_margin_rad", t.redundancy.limit_margin_rad},
        {"limit_gain_per_m", t.redundancy.limit_gain_per_m},
        {"max_null_rate_rad_per_m", t.redundancy.max_null_rate_rad_per_m}}}};
  top["robot"] = Json::parse(robot_json);
  top["closed_form_self_motion"] = plan.panda;
  Json strategies = Json::array();
  for (size_t i = 0; i < plan.strategies.size(); ++i) {
    const StrategyPlan& sp = plan.strategies[i];
    const StrategyChecks* c = i < checks.size() ? &checks[i] : nullptr;
    const std::string dir = to_string(sp.strategy);
    const Json sj = strategy_json(plan, robot, sp, c);
    Json brief = Json::object();
    for (const char* k : {"strategy", "status", "message", "cycle_time_s", "reduction_vs_baseline", "mean_mrm_kg",
                          "max_mrm_kg", "mean_mass_kg", "worst_margin"})
      if (sj.contains(k)) brief[k] = sj[k];
    strategies.push_back(brief);
    files.push_back({dir + "/summary.json", sj.dump(2) + "\n"});
    if (!sp.ok()) continue;
    files.push_back({dir + "/joint_trajectory.csv", trajectory_csv(robot, sp.timed)});
    files.push_back({dir + "/samples.csv", samples_csv(plan, robot, sp)});
    if (c && c->executed) files.push_back({dir + "/execution.csv", execution_csv(plan, robot, c->execution)});
    if (c && c->struck) files.push_back({dir + "/strikes.csv", strikes_csv(plan, c->strikes)});
  }
  top["strategies"] = strategies;
  files.insert(files.begin(), {"motion.json", top.dump(2) + "\n"});
  // the comparison as one CSV row per strategy
  using Col = TableColumn<StrategyPlan>;
  std::vector<Col> cols{
      Col{"strategy", [](const StrategyPlan& s) { return Cell::text(to_string(s.strategy)); }},
      Col{"status", [](const StrategyPlan& s) { return Cell::text(status_of(s)); }},
      Col{"cycle_time_s", [](const StrategyPlan& s) { return Cell::number_or_empty(s.ok() ? s.timed.cycle_time_s() : kNaN); }},
      Col{"reduction_vs_baseline", [&](const StrategyPlan& s) { return Cell::number_or_empty(cycle_time_reduction(plan, s)); }},
      Col{"mean_mrm_kg", [](const StrategyPlan& s) { return Cell::number_or_empty(s.ok() ? s.mean_mrm_kg : kNaN); }},
      Col{"max_mrm_kg", [](const StrategyPlan& s) { return Cell::number_or_empty(s.ok() ? s.max_mrm_kg : kNaN); }},
      Col{"mean_mass_kg", [](const StrategyPlan& s) { return Cell::number_or_empty(s.ok() ? s.mean_mass_kg : kNaN); }},
      Col{"worst_margin_mps", [](const StrategyPlan& s) { return Cell::number_or_empty(s.ok() ? finite_or_nan(s.worst.margin_mps) : kNaN); }},
      Col{"worst_margin_s_m", [](const StrategyPlan& s) { return Cell::number_or_empty(s.ok() && s.worst.sample >= 0 ? s.worst.s_m : kNaN); }},
  };
  files.insert(files.begin() + 1, {"comparison.csv", ResultTable<StrategyPlan>(cols).csv(plan.strategies)});
  return files;
}

std::vector<NamedPlot> motion_plots(const MotionPlan& plan, const Robot& robot, const std::vector<StrategyChecks>& checks) {
  std::vector<NamedPlot> out;
  const std::string P0 = point_name(plan.point_labels.front());
  // every strategy in one figure: the first point's speed and limit, and its MRM
  render::ForceTimePlot speed{plan.task.name + ": " + P0 + " speed and its ISO/TS 15066 limit (" + to_string(plan.limits.mass) + " mass)",
                              "path coordinate s [m]", "speed [m/s]", {}, {}, {}, {}, ""};
  render::ForceTimePlot mrm{plan.task.name + ": MRM at the " + P0 + " along the path", "path coordinate s [m]", "MRM [kg]",
                            {}, {}, {}, {}, ""};
  for (const StrategyPlan& sp : plan.strategies) {
    if (!sp.ok()) continue;
    const PointTrack& p0 = sp.timed.points.front();
    const std::string name = to_string(sp.strategy);
    speed.series.push_back({name + " speed", sp.timed.s_m, p0.speed_mps});
    speed.series.push_back({name + " limit", sp.timed.s_m, nan_above(p0.limit_mps, 1e9)});
    mrm.series.push_back({name, sp.timed.s_m, nan_above(p0.mrm_kg, 1e9)});
  }
  if (!speed.series.empty()) {
    out.push_back({"plots/compare_speed", speed});
    out.push_back({"plots/compare_mrm", mrm});
  }
  for (size_t i = 0; i < plan.strategies.size(); ++i) {
    const StrategyPlan& sp = plan.strategies[i];
    if (!sp.ok()) continue;
    const std::string dir = to_string(sp.strategy);
    const TimedMotion& tm = sp.timed;
    render::ForceTimePlot sv{plan.task.name + ", " + dir + ": speed of each point against its limit", "path coordinate s [m]",
                             "speed [m/s]", {}, {}, {}, {}, ""};
    for (size_t p = 0; p < tm.points.size(); ++p) {
      const std::string L = point_name(plan.point_labels[p]);
      sv.series.push_back({L + " speed", tm.s_m, tm.points[p].speed_mps});
      sv.series.push_back({L + " limit (strictest region)", tm.s_m, nan_above(tm.points[p].limit_mps, 1e9)});
    }
    out.push_back({dir + "/speed", sv});
    render::ForceTimePlot jp{plan.task.name + ", " + dir + ": joint trajectories", "time [s]", "joint angle [rad]", {}, {}, {}, {}, ""};
    for (int j = 0; j < robot.dof(); ++j) {
      std::vector<double> q(tm.t_s.size());
      for (size_t k = 0; k < q.size(); ++k) q[k] = tm.q(j, static_cast<Eigen::Index>(k));
      jp.series.push_back({robot.joints()[static_cast<size_t>(j)].name, tm.t_s, q});
    }
    out.push_back({dir + "/joints", jp});
    // the phase plane: the path speed and every limit curve (curves above 1.5 x the binding
    // envelope's largest value are cut off: an unbounded curve would squash the figure)
    render::ForceTimePlot ph{plan.task.name + ", " + dir + ": phase plane (path speed sdot against s) with the limit curves",
                             "path coordinate s [m]", "path speed sdot [m/s]", {}, {}, {}, {}, ""};
    std::vector<double> s, sd, sl, jv, al, kc;
    for (const PhasePlane& pp : tm.phase) {
      s.insert(s.end(), pp.s_m.begin(), pp.s_m.end());
      sd.insert(sd.end(), pp.sd.begin(), pp.sd.end());
      sl.insert(sl.end(), pp.speed_limit.begin(), pp.speed_limit.end());
      jv.insert(jv.end(), pp.joint_velocity_limit.begin(), pp.joint_velocity_limit.end());
      al.insert(al.end(), pp.acceleration_limit.begin(), pp.acceleration_limit.end());
      kc.insert(kc.end(), pp.controllable.begin(), pp.controllable.end());
    }
    double envelope = 0.0;
    for (size_t k = 0; k < s.size(); ++k) {
      const double e = std::min({sl[k], jv[k], al[k]});
      if (std::isfinite(e)) envelope = std::max(envelope, e);
    }
    const double cap = 1.5 * std::max(envelope, *std::max_element(sd.begin(), sd.end()));
    ph.series.push_back({"sdot (the time-optimal solution)", s, sd});
    ph.series.push_back({"speed limits of the points (ISO/TS 15066)", s, nan_above(sl, cap)});
    ph.series.push_back({"joint velocity limits", s, nan_above(jv, cap)});
    ph.series.push_back({"joint acceleration limit curve", s, nan_above(al, cap)});
    ph.series.push_back({"controllable set (backward pass)", s, nan_above(kc, cap)});
    out.push_back({dir + "/phase_plane", ph});
    if (i < checks.size() && checks[i].executed) {
      const ExecutionResult& e = checks[i].execution;
      const std::string L = point_name(plan.point_labels.front());
      render::ForceTimePlot ex{plan.task.name + ", " + dir + ": executed " + L + " speed (MuJoCo, joint impedance) and its limit",
                               "time [s]", "speed [m/s]", {}, {}, {}, {}, ""};
      ex.series.push_back({"executed speed", e.t_s, e.points.front().speed_mps});
      ex.series.push_back({"limit at the executed posture", e.t_s, nan_above(e.points.front().limit_mps, 1e9)});
      ex.series.push_back({"planned speed", tm.t_s, tm.points.front().speed_mps});
      out.push_back({dir + "/execution", ex});
    }
  }
  return out;
}

report::ReportDocument motion_report(const MotionPlan& plan, const Robot& robot, const std::vector<StrategyChecks>& checks,
                                     const ReportContext& ctx) {
  report::ReportDocument doc;
  const MotionTask& t = plan.task;
  const std::string P0 = point_name(plan.point_labels.front());
  doc.title = "Motion plan: " + t.name;
  doc.paragraph("Suite " + ctx.suite_version + ", MuJoCo " + ctx.mujoco_version + ".");
  for (const std::string& n : ctx.notes) doc.paragraph("Note: " + n);

  // ---- the task ----
  doc.heading("Task");
  if (!t.description.empty()) doc.paragraph(t.description + ".");
  std::string regions;
  for (const BodyRegion* r : plan.limits.regions) regions += (regions.empty() ? "" : ", ") + std::string(r->name);
  std::string points;
  for (const std::string& p : plan.point_labels) points += (points.empty() ? "" : ", ") + p;
  doc.table({{"quantity", "value"},
             {"task file", std::filesystem::path(t.source).filename().string()},
             {"waypoints", std::to_string(t.waypoints.size())},
             {"path length", fixed(plan.path.length_m(), 3) + " m (TCP arc length; " +
                                 std::to_string(plan.path.stops_m().size() - 2) + " stops between its ends)"},
             {"orientation", t.orientation == OrientationMode::kFixed ? "full tool orientation held (1-D self-motion)"
                                                                      : "tool axis held, the rotation about it free"},
             {"body regions", regions + (t.regions_spec == "all" ? " (all: the strictest at each sample)" : "")},
             {"points of interest", points + " (the MRM strategies minimise the MRM at " + plan.point_labels.front() + ")"},
             {"robot mass in the limit", std::string(to_string(plan.limits.mass)) +
                                             (plan.limits.mass == MassMode::kDirectional
                                                  ? " (m_u along each point's direction of motion)"
                                                  : plan.limits.mass == MassMode::kMrm
                                                        ? " (the MRM: it can be below m_u along the motion, so the "
                                                          "file check below, which uses m_u, may find the plan too fast)"
                                                        : " (the largest principal mass: the worst direction)")},
             {"human speed", fixed(plan.limits.human_speed_mps, 3) + " m/s added to the robot's (ISO/TS 15066 relative speed)"},
             {"speed limits planned to", fixed(100.0 * kSpeedLimitFraction, 1) + " % of v_max"},
             {"samples", std::to_string(plan.grid.s.size())},
             {"joint limits", "positions: " + t.limits.position_source + "; velocities: " + t.limits.velocity_source +
                                  "; accelerations: " + t.limits.acceleration_source +
                                  "; efforts: the robot file's (controller clamp)"}});

  // ---- the comparison ----
  doc.heading("Strategies compared");
  doc.paragraph("All strategies are planned against the same limits (regions, mass mode, human speed, joint limits): "
                "equal safety by eq. (16). The cycle time is time-optimal for each strategy's joint path (TOPP-RA); the "
                "reduction is against the baseline. MRM means are over the path length, at the " + P0 + ".");
  std::vector<std::vector<std::string>> cmp{{"strategy", "status", "cycle time [s]", "vs baseline", "mean MRM [kg]",
                                             "max MRM [kg]", "mean mass [kg]", "worst margin [m/s]", "binds most"}};
  for (const StrategyPlan& sp : plan.strategies) {
    if (!sp.ok()) {
      cmp.push_back({to_string(sp.strategy), status_of(sp), "-", "-", "-", "-", "-", "-", "-"});
      continue;
    }
    const auto shares = binding_shares(plan, robot, sp);
    cmp.push_back({to_string(sp.strategy), "ok", fixed(sp.timed.cycle_time_s(), 4), percent(-cycle_time_reduction(plan, sp)),
                   fixed(sp.mean_mrm_kg, 3), fixed(sp.max_mrm_kg, 3), fixed(sp.mean_mass_kg, 3),
                   fixed(sp.worst.margin_mps, 4) + " at s = " + fixed(sp.worst.s_m, 3) + " m",
                   shares.empty() ? "-" : shares.front().first + " (" + fixed(100.0 * shares.front().second, 0) + " % of the time)"});
  }
  doc.table(cmp);
  for (const StrategyPlan& sp : plan.strategies)
    if (!sp.ok()) doc.paragraph(std::string(to_string(sp.strategy)) + ": " + sp.failure());
  if (ctx.plots) {
    doc.image("every strategy's speed and limit along the path", "plots/compare_speed.png");
    doc.image("every strategy's MRM along the path", "plots/compare_mrm.png");
    doc.links({{"speed comparison (SVG)", "plots/compare_speed.svg"}, {"MRM comparison (SVG)", "plots/compare_mrm.svg"}});
  }

  // ---- per strategy ----
  for (size_t i = 0; i < plan.strategies.size(); ++i) {
    const StrategyPlan& sp = plan.strategies[i];
    const std::string dir = to_string(sp.strategy);
    doc.heading("Strategy: " + dir);
    if (!sp.ok()) {
      doc.paragraph(sp.failure());
      for (const std::string& n : sp.resolved.notes) doc.paragraph(n);
      doc.links({{"summary.json", dir + "/summary.json"}});
      continue;
    }
    std::string start;
    for (Eigen::Index k = 0; k < sp.resolved.q_start.size(); ++k) start += (k ? ", " : "") + fixed(sp.resolved.q_start[k], 3);
    doc.table({{"quantity", "value"},
               {"cycle time", fixed(sp.timed.cycle_time_s(), 4) + " s"},
               {"start posture", "(" + start + ") rad"},
               {"mean / max MRM", fixed(sp.mean_mrm_kg, 3) + " / " + fixed(sp.max_mrm_kg, 3) + " kg"},
               {"worst margin", fixed(sp.worst.margin_mps, 4) + " m/s (speed " + fixed(100.0 * sp.worst.ratio, 2) +
                                    " % of the limit) at s = " + fixed(sp.worst.s_m, 3) + " m, t = " + fixed(sp.worst.t_s, 3) + " s"},
               {"pose error of the joint path", formatted("%.1e m", sp.resolved.max_pose_error_m) + ", " +
                                                    formatted("%.1e rad", sp.resolved.max_pose_error_rad)},
               {"smallest singular value of the task Jacobian", fixed(sp.resolved.min_sigma, 3)}});
    for (const std::string& n : sp.resolved.notes) doc.paragraph(n);
    std::vector<std::vector<std::string>> shares{{"what binds", "share of the cycle time"}};
    for (const auto& [label, share] : binding_shares(plan, robot, sp)) shares.push_back({label, fixed(100.0 * share, 1) + " %"});
    doc.table(shares);
    if (ctx.plots) {
      doc.image(dir + ": speed against limit", dir + "/speed.png");
      doc.image(dir + ": phase plane", dir + "/phase_plane.png");
      doc.image(dir + ": joint trajectories", dir + "/joints.png");
    }
    std::vector<std::pair<std::string, std::string>> links{{"joint trajectory (mrm --trajectory format)", dir + "/joint_trajectory.csv"},
                                                           {"samples", dir + "/samples.csv"},
                                                           {"summary", dir + "/summary.json"}};
    if (ctx.plots)
      for (const char* f : {"speed", "phase_plane", "joints"}) links.push_back({std::string(f) + " (SVG)", dir + "/" + f + ".svg"});
    doc.links(links);
  }

  // ---- the independent checks ----
  const auto any = [&](auto pred) {
    for (const StrategyChecks& c : checks)
      if (pred(c)) return true;
    return false;
  };
  if (any([](const StrategyChecks& c) { return c.file.run; })) {
    doc.heading("Check 1: the joint trajectory file against ISO/TS 15066 (`mrm --trajectory`)");
    doc.paragraph("Each joint_trajectory.csv read back as `mrm --trajectory --region R` reads it: joint velocities by "
                  "finite differences of the file's samples, the reflected mass along the " + P0 +
                  "'s velocity, every region's limit. The plan aims at " + fixed(100.0 * kSpeedLimitFraction, 1) +
                  " % of v_max so that the differences, which differ from the planned velocities by O(h^2), stay below "
                  "the limit: the tolerance of this check is that 0.1 %.");
    std::vector<std::vector<std::string>> rows{{"strategy", "samples above a limit", "worst speed / limit",
                                                "largest |file speed - planned speed| / limit"}};
    for (size_t i = 0; i < checks.size(); ++i)
      if (checks[i].file.run)
        rows.push_back({to_string(plan.strategies[i].strategy), std::to_string(checks[i].file.violations),
                        fixed(checks[i].file.worst_ratio, 5), formatted("%.2e", checks[i].file.max_speed_difference)});
    doc.table(rows);
  }
  if (any([](const StrategyChecks& c) { return c.executed; })) {
    doc.heading("Check 2: execution in MuJoCo with the joint impedance controller");
    doc.paragraph("The plan executed by the shipped controller (sim/collide/joint_impedance.h: libfranka's stiffness, "
                  "critical damping, the simulated robot's own feed-forward, torques clamped at the effort limits) on the "
                  "robot alone; the executed speed is |J_v(q) qd| of the simulated state, its limit recomputed at the "
                  "executed posture and direction of motion.");
    std::vector<std::vector<std::string>> rows{{"strategy", "max joint error [rad]", "rms joint error [rad]",
                                                "max TCP error [mm]", "worst executed speed / limit", "plan's worst",
                                                "torque clamped steps"}};
    for (size_t i = 0; i < checks.size(); ++i) {
      if (!checks[i].executed) continue;
      const ExecutionResult& e = checks[i].execution;
      rows.push_back({to_string(plan.strategies[i].strategy), formatted("%.2e", e.max_joint_error_rad), formatted("%.2e", e.rms_joint_error_rad),
                      fixed(1e3 * e.max_tcp_error_m, 3), fixed(e.worst_ratio, 5) + " at t = " + fixed(e.worst_t_s, 3) + " s",
                      fixed(e.plan_worst_ratio, 5), std::to_string(e.torque_clamped_steps) + " of " + std::to_string(e.steps)});
    }
    doc.table(rows);
    for (size_t i = 0; i < checks.size(); ++i) {
      if (!checks[i].executed) continue;
      const std::string dir = to_string(plan.strategies[i].strategy);
      if (ctx.plots) doc.image(dir + ": executed speed against its limit", dir + "/execution.png");
      if (!checks[i].still_png.empty()) doc.image(dir + ": the executed motion at its tightest margin", checks[i].still_png);
      std::vector<std::pair<std::string, std::string>> links{{dir + " execution samples", dir + "/execution.csv"}};
      if (!checks[i].clip_mp4.empty()) links.push_back({dir + " clip (MP4, H.264)", checks[i].clip_mp4});
      doc.links(links);
    }
  }
  if (any([](const StrategyChecks& c) { return c.struck; })) {
    doc.heading("Check 3: strikes of the ISO/TS 15066 body-region rig");
    doc.paragraph("At the executed motion's tightest margins and at instants evenly spaced in time, the body-region rig of "
                  "`collide check` (the Table I replay's controller and approach, the region as a mass on a spring) is struck "
                  "at that posture, along the point's executed direction of motion, at its executed speed plus the human's, "
                  "in the region whose limit is the strictest there. A finding is a strike that eq. (16) with m_u calls safe "
                  "and the simulation does not; its v_sim is the simulation's largest safe speed there (bisection), and the "
                  "fraction is v_sim over eq. (16)'s limit: the share of the plan's speed limit that would be safe.");
    std::vector<std::vector<std::string>> rows{{"strategy", "t [s]", "chosen as", "region", "speed [m/s]", "m_u [kg]",
                                                "eq. (16) [N]", "simulated peak [N]", "limit [N]", "verdict",
                                                "v_sim safe [m/s]", "fraction"}};
    int findings = 0, strikes = 0;
    double worst_fraction = 1.0;
    for (size_t i = 0; i < checks.size(); ++i) {
      if (!checks[i].struck) continue;
      for (const MotionStrike& s : checks[i].strikes) {
        const std::string region = std::string(plan.limits.regions[static_cast<size_t>(s.region)]->name);
        if (!s.struck) {
          rows.push_back({to_string(plan.strategies[i].strategy), fixed(s.t_s, 3), s.why, region, fixed(s.strike_speed_mps, 3),
                          "-", "-", "-", "-", "not struck: " + s.skipped, "-", "-"});
          continue;
        }
        ++strikes;
        if (s.finding) ++findings;
        if (s.have_vmax) worst_fraction = std::min(worst_fraction, s.needed_fraction);
        rows.push_back({to_string(plan.strategies[i].strategy), fixed(s.t_s, 3), s.why, region, fixed(s.strike_speed_mps, 3),
                        fixed(s.check.m_u_kg, 2), fixed(s.check.eq16_mu_N, 1), fixed(s.check.peak_force_N, 1),
                        fixed(s.check.limit_transient_N, 0), s.check.verdict + (s.finding ? " (finding)" : ""),
                        s.have_vmax ? fixed(s.vmax.v_sim_mps, 3) + (s.vmax.capped ? "+" : "") : "-",
                        s.have_vmax ? fixed(s.needed_fraction, 3) : "-"});
      }
    }
    doc.table(rows);
    if (findings > 0) {
      doc.paragraph("Finding: " + std::to_string(findings) + " of " + std::to_string(strikes) +
                    " strikes exceed the region's permissible transient force in the simulation although eq. (16) with m_u "
                    "calls them safe: during the contact the joint impedance controller keeps pushing along the commanded "
                    "path, a stiffness in parallel with the region's (README, \"What the simulation says\"). A planner "
                    "relying on eq. (16) would need to plan to at most " + fixed(100.0 * worst_fraction, 1) +
                    " % of eq. (16)'s limit (a speed margin of " + fixed(100.0 * (1.0 - worst_fraction), 1) +
                    " %) for these strikes to pass, or a controller that yields on contact.");
    } else if (strikes > 0) {
      doc.paragraph("No strike that eq. (16) calls safe exceeds the limit in the simulation.");
    }
  }

  // ---- parameters, files, command ----
  doc.heading("Parameters");
  const RedundancyOptions& r = t.redundancy;
  doc.table({{"parameter", "value"},
             {"local: null-space gain", fixed(r.local_gain, 3) + " rad^2/(kg m)"},
             {"database: attraction gain (on q7)", fixed(r.database_gain_per_m, 3) + " 1/m"},
             {"database: knot spacing", fixed(r.database_knot_spacing_m, 3) + " m"},
             {"database: switch fraction", fixed(r.database_switch_fraction, 3)},
             {"joint-limit margin / gain", fixed(r.limit_margin_rad, 3) + " rad / " + fixed(r.limit_gain_per_m, 3) + " rad/m"},
             {"largest null-space rate", fixed(r.max_null_rate_rad_per_m, 3) + " rad/m"}});
  doc.heading("Files");
  std::vector<std::pair<std::string, std::string>> files{{"motion.json", "motion.json"}, {"comparison.csv", "comparison.csv"}};
  doc.links(files);
  doc.heading("Command");
  doc.code(ctx.command_line);
  return doc;
}

}  // namespace mrms::motion
