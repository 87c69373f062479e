#include "sim/collide/table1.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <sstream>

#include "sim/collide/posture_pair.h"
#include "src/common/errors.h"
#include "src/common/result_table.h"
#include "src/common/splitmix.h"
#include "src/common/number_format.h"

namespace mrms::collide {
namespace {

using nlohmann::json;

// What the paper's MRM column is (its Sec. V, the collision experiment): stated, not ours
constexpr const char* kPaperMrmNote =
    "paper's MRM: the MRM the paper states for each posture \"at the point of collision\" (its Sec. V, the collision "
    "experiment; the paper's own robot model, the point not named), read from the experiment file; not computed here "
    "and not used to tune anything. MRM and m_u are ours, at the configured striking point.";


double uniform_pm(std::uint64_t* s) { return 2.0 * uniform01(s) - 1.0; }

void mean_sd(const std::vector<double>& x, double* mean, double* sd) {
  double m = 0;
  for (double v : x) m += v;
  m /= x.size();
  double s = 0;
  for (double v : x) s += (v - m) * (v - m);
  *mean = m;
  if (sd) *sd = x.size() > 1 ? std::sqrt(s / (x.size() - 1)) : 0.0;  // sample sd, as for the paper's 3 repetitions
}


std::string fitted_text(const Table1& t) {
  if (t.fitted_on.empty()) return "none (cover parameters from the prior: Shore A -> modulus, no fit)";
  std::string s;
  for (const auto& f : t.fitted_on) s += (s.empty() ? "" : ", ") + f;
  return s + " (errors on these rows are not a validation)";
}

// The columns of Table I's rows, declared once for the CSV, the JSON records, the Markdown
// table and the console table (both rounded, with the paper's force and the simulated ones
// +- their sd). The Markdown shows the paper's MRM before the paper's force: "paper F" has
// its own column.
ResultTable<TableRow> table1_table() {
  using R = TableRow;
  const auto rel = [](double R::*x) { return [x](const R& r) { return Cell::number(r.rel(r.*x)); }; };
  // a simulated force, +- its sd over the repetitions (if more than one)
  const auto with_sd = [](double R::*x, double R::*sd, std::string pm) {
    return [x, sd, pm](const R& r) { return fixed(r.*x, 1) + (r.repeats > 1 ? pm + fixed(r.*sd, 1) : ""); };
  };
  const auto err = [](double R::*x) { return [x](const R& r) { return signed_percent(r.rel(r.*x)); }; };
  const auto paper = [](const R& r) { return fixed(r.paper_force_N, 2) + " +- " + fixed(r.paper_sd_N, 2); };
  const auto flag = [](bool R::*x) { return [x](const R& r) { return Cell::flag(r.*x); }; };
  return ResultTable<R>(
      {
          {.key = "scenario",
           .value = [](const R& r) { return Cell::text(r.scenario); },
           .heading = "scenario",
           .markdown = [](const R& r) { return r.scenario; },
           .label = "sc",
           .width = -3,
           .text = [](const R& r) { return r.scenario; }},
          {.key = "configuration",
           .value = [](const R& r) { return Cell::text(r.configuration); },
           .heading = "configuration",
           .markdown = [](const R& r) { return r.configuration; },
           .label = "conf",
           .width = -6,
           .text = [](const R& r) { return r.configuration; }},
          {.key = "velocity_mps",
           .value = number_of(&R::velocity_mps),
           .heading = "v_r",
           .unit = "m/s",
           .markdown = [](const R& r) { return significant(r.velocity_mps, 3); },
           .label = "v_r",
           .width = 6,
           .text = [](const R& r) { return fixed(r.velocity_mps, 3); }},
          {.key = "mrm_kg", .value = number_of(&R::mrm_kg), .heading = "MRM", .unit = "kg",
           .markdown = [](const R& r) { return fixed(r.mrm_kg, 2); },
           .label = "MRM", .width = 6, .text = [](const R& r) { return fixed(r.mrm_kg, 3); }},
          {.key = "reflected_mass_normal_kg", .value = number_of(&R::m_u_kg), .heading = "m_u",
           .unit = "kg", .markdown = [](const R& r) { return fixed(r.m_u_kg, 2); },
           .label = "m_u", .width = 6, .text = [](const R& r) { return fixed(r.m_u_kg, 3); }},
          {.key = "pendulum_effective_mass_kg", .value = number_of(&R::pendulum_effective_mass_kg),
           .label = "m_pend", .width = 6, .text = [](const R& r) { return fixed(r.pendulum_effective_mass_kg, 3); }},
          {.key = "paper_force_N", .value = number_of(&R::paper_force_N)},
          {.key = "paper_sd_N", .value = number_of(&R::paper_sd_N)},
          {.key = "paper_mrm_kg", .value = number_of(&R::paper_mrm_kg), .heading = "paper's MRM", .unit = "kg",
           .markdown = [](const R& r) { return fixed(r.paper_mrm_kg, 2, NonFinite::kNotAvailable); }},
          {.heading = "paper F", .unit = "N", .markdown = paper, .label = "paper F [N]", .width = 16, .text = paper},
          {.key = "sim_peak_force_N", .value = number_of(&R::sim_peak_force_N), .heading = "sim peak", .unit = "N",
           .markdown = with_sd(&R::sim_peak_force_N, &R::sim_peak_force_sd_N, " +- "),
           .label = "sim [N]", .width = 9, .text = with_sd(&R::sim_peak_force_N, &R::sim_peak_force_sd_N, "+-")},
          {.key = "sim_peak_force_sd_N", .value = number_of(&R::sim_peak_force_sd_N)},
          {.key = "sim_peak_force_300hz_N", .value = number_of(&R::sim_peak_force_300hz_N), .heading = "sim 300 Hz",
           .unit = "N", .markdown = with_sd(&R::sim_peak_force_300hz_N, &R::sim_peak_force_300hz_sd_N, " +- "),
           .label = "sim300", .width = 9, .text = with_sd(&R::sim_peak_force_300hz_N, &R::sim_peak_force_300hz_sd_N, "+-")},
          {.key = "sim_peak_force_300hz_sd_N", .value = number_of(&R::sim_peak_force_300hz_sd_N)},
          {.key = "sim_peak_sensor_full_rate_N", .value = number_of(&R::sim_peak_sensor_full_N), .in = CellIn::kJson},
          {.key = "predicted_force_mrm_N", .value = number_of(&R::predicted_force_mrm_N), .heading = "pred. MRM",
           .unit = "N", .markdown = [](const R& r) { return fixed(r.predicted_force_mrm_N, 1); },
           .label = "pred MRM", .width = 9, .text = [](const R& r) { return fixed(r.predicted_force_mrm_N, 1); }},
          {.key = "predicted_force_mu_N", .value = number_of(&R::predicted_force_mu_N), .heading = "pred. m_u",
           .unit = "N", .markdown = [](const R& r) { return fixed(r.predicted_force_mu_N, 1); },
           .label = "pred m_u", .width = 9, .text = [](const R& r) { return fixed(r.predicted_force_mu_N, 1); }},
          {.key = "stiffness_mrm_N_per_m", .value = number_of(&R::stiffness_mrm_N_per_m), .in = CellIn::kJson},
          {.key = "stiffness_mu_N_per_m", .value = number_of(&R::stiffness_mu_N_per_m), .in = CellIn::kJson},
          {.key = "rel_error_sim_300hz", .value = rel(&R::sim_peak_force_300hz_N), .heading = "err sim 300 Hz",
           .markdown = err(&R::sim_peak_force_300hz_N), .label = "err300", .width = 8,
           .text = err(&R::sim_peak_force_300hz_N)},
          {.key = "rel_error_sim_full", .value = rel(&R::sim_peak_force_N), .in = CellIn::kJson},
          {.key = "rel_error_predicted_mrm", .value = rel(&R::predicted_force_mrm_N), .heading = "err pred. MRM",
           .markdown = err(&R::predicted_force_mrm_N), .label = "errMRM", .width = 8,
           .text = err(&R::predicted_force_mrm_N)},
          {.key = "rel_error_predicted_mu", .value = rel(&R::predicted_force_mu_N), .heading = "err pred. m_u",
           .markdown = err(&R::predicted_force_mu_N), .label = "errm_u", .width = 8,
           .text = err(&R::predicted_force_mu_N)},
          {.key = "impact_duration_s", .value = number_of(&R::impact_duration_s)},
          {.key = "max_penetration_m", .value = number_of(&R::max_penetration_m), .in = CellIn::kJson},
          {.key = "v_contact_mps", .value = number_of(&R::v_contact_mps), .in = CellIn::kJson},
          {.key = "posture_error_rad", .value = number_of(&R::posture_error_rad), .in = CellIn::kJson},
          {.key = "velocity_ok", .value = flag(&R::velocity_ok), .in = CellIn::kJson},
          {.key = "posture_ok", .value = flag(&R::posture_ok), .in = CellIn::kJson},
          {.key = "repeats", .value = [](const R& r) { return Cell::integer(r.repeats); }, .in = CellIn::kJson},
          {.key = "warnings", .value = [](const R& r) { return Cell::texts(r.warnings); }, .in = CellIn::kJson},
      },
      9);  // "%.9g", as the CSV always had
}

// The force ratios high / low MRM posture per scenario (JSON and Markdown)
ResultTable<Ratio> ratio_table() {
  using R = Ratio;
  const auto g4 = [](double R::*x) { return [x](const R& r) { return significant(r.*x, 4); }; };
  return ResultTable<Ratio>({
      {.key = "scenario", .value = [](const R& r) { return Cell::text(r.scenario); }, .heading = "scenario",
       .markdown = [](const R& r) { return r.scenario; }},
      {.key = "paper", .value = number_of(&R::paper), .heading = "paper", .markdown = g4(&R::paper)},
      {.key = "sim_full_rate", .value = number_of(&R::sim), .heading = "sim (full rate)", .markdown = g4(&R::sim)},
      {.key = "sim_300hz", .value = number_of(&R::sim_300hz), .heading = "sim (300 Hz)", .markdown = g4(&R::sim_300hz)},
      {.key = "predicted_mrm", .value = number_of(&R::predicted_mrm), .heading = "pred. MRM",
       .markdown = g4(&R::predicted_mrm)},
      {.key = "predicted_mu", .value = number_of(&R::predicted_mu), .heading = "pred. m_u",
       .markdown = g4(&R::predicted_mu)},
      {.key = "mrm", .value = number_of(&R::mrm), .heading = "MRM ratio", .markdown = g4(&R::mrm)},
      {.key = "paper_mrm", .value = number_of(&R::paper_mrm), .heading = "paper's MRM ratio",
       .markdown = [](const R& r) { return std::isnan(r.paper_mrm) ? std::string("n/a") : significant(r.paper_mrm, 4); }},
  });
}
}  // namespace

std::vector<RowSpec> scenario_rows(const ExperimentConfig& cfg, const std::string& scenario) {
  std::string valid;
  for (const auto& [name, v] : cfg.scenario_velocity_mps) valid += name + ", ";
  valid += "all";
  if (scenario != "all" && !cfg.scenario_velocity_mps.count(scenario))
    throw InputError("unknown scenario '" + scenario + "'; expected one of: " + valid);
  std::vector<RowSpec> rows;
  for (const auto& p : cfg.paper)
    if (scenario == "all" || p.scenario == scenario) rows.push_back({p.scenario, p.configuration});
  if (rows.empty()) throw InputError("scenario '" + scenario + "' has no rows in the paper table of " + cfg.source);
  return rows;
}

RowSpec parse_row(const ExperimentConfig& cfg, const std::string& text) {
  std::string valid;
  for (const auto& p : cfg.paper) {
    const RowSpec r{p.scenario, p.configuration};
    if (r.name() == text) return r;
    valid += (valid.empty() ? "" : ", ") + r.name();
  }
  throw InputError("unknown Table I row '" + text + "'; expected one of: " + valid);
}

const PaperRow& paper_row(const ExperimentConfig& cfg, const RowSpec& row) {
  for (const auto& p : cfg.paper)
    if (p.scenario == row.scenario && p.configuration == row.configuration) return p;
  throw InputError("no paper row " + row.name());
}

RowSpec default_fit_row(const ExperimentConfig& cfg) {
  if (cfg.paper.empty()) throw InputError(cfg.source + ": paper: no rows, so no row to fit on (expected at least one)");
  return {cfg.paper.front().scenario, cfg.paper.front().configuration};
}

ExperimentConfig perturbed_config(const ExperimentConfig& cfg, std::uint64_t seed, int run, double* v_scale) {
  std::uint64_t s = seed * 0x100000001B3ull + static_cast<std::uint64_t>(run) + 1;
  ExperimentConfig c = cfg;
  const PerturbConfig& p = cfg.perturb;
  *v_scale = 1.0 + p.velocity_rel * uniform_pm(&s);
  c.cover.modulus_scale *= 1.0 + p.modulus_rel * uniform_pm(&s);
  c.cover.damping_s_per_m *= 1.0 + p.damping_rel * uniform_pm(&s);
  const double mp = 1.0 + p.pendulum_mass_rel * uniform_pm(&s);
  c.pendulum.arm_mass_kg *= mp;
  c.pendulum.sensor_mass_kg *= mp;
  c.pendulum.plate_mass_kg *= mp;
  const double phase = uniform01(&s);
  if (p.sensor_phase) c.sensor.phase_s = phase / cfg.sensor.rate_hz;
  return c;
}

RatioPair ratio_pair(const std::vector<TableRow>& rows, const std::string& scenario) {
  std::vector<const TableRow*> in;
  std::vector<double> stated;
  for (const auto& r : rows)
    if (r.scenario == scenario) in.push_back(&r), stated.push_back(r.paper_mrm_kg);
  const auto pick = low_high_mrm(stated, [&](size_t i) { return in[i]->mrm_kg; });
  if (!pick) return {};
  return {in[pick->first], in[pick->second]};
}

Table1 run_table1(const ExperimentConfig& cfg, const Robot& robot, const std::vector<RowSpec>& rows,
                  const RunOptions& o, std::vector<ReplayResult>* runs) {
  Table1 t;
  t.fitted_on = cfg.cover.fitted_on;
  const CoverLawParams cp = cover_law_params(cfg);
  std::ostringstream cs;
  cs << to_string(cfg.cover.law) << ": " << cfg.cover.shore_a << " ShA -> E = " << significant(cp.youngs_modulus_Pa / 1e6, 4)
     << " MPa (" << to_string(cfg.cover.hardness_relation) << "), modulus_scale " << significant(cfg.cover.modulus_scale, 6)
     << ", t = " << significant(1e3 * cfg.cover.thickness_m, 4) << " mm, R = " << significant(1e3 * cfg.strike.impactor_radius_m, 4)
     << " mm, alpha = " << significant(cfg.cover.damping_s_per_m, 4) << " s/m";
  t.cover_summary = cs.str();
  ReplayOptions ro;
  for (const RowSpec& spec : rows) {
    const PaperRow& pr = paper_row(cfg, spec);
    const Eigen::VectorXd& q = cfg.postures.at(spec.configuration);
    const double v = cfg.scenario_velocity_mps.at(spec.scenario);
    std::vector<double> full, s300, sensor_full;
    TableRow row;
    for (int k = 0; k < o.repeat; ++k) {
      double v_scale = 1.0;
      const ExperimentConfig c = o.perturb ? perturbed_config(cfg, o.seed, k, &v_scale) : cfg;
      ro.log_series = ro.log_states = (k == 0 && runs);
      ReplayResult r = run_replay(c, robot, q, v * v_scale, ro);
      full.push_back(r.peak_force_N);
      s300.push_back(r.peak_sensor_300hz_N);
      sensor_full.push_back(r.peak_sensor_N);
      if (k == 0) {
        row.set_replay_facts(r);
        row.scenario = spec.scenario;
        row.configuration = spec.configuration;
        row.velocity_mps = v;
        row.pendulum_effective_mass_kg = r.pendulum_effective_mass_kg;
        row.paper_force_N = pr.force_N;
        row.paper_sd_N = pr.sd_N;
        row.paper_mrm_kg = pr.mrm_kg;
        // predictions are made with the nominal (unperturbed) parameters
        row.predicted_force_mrm_N = r.predicted_mrm.force_N;
        row.predicted_force_mu_N = r.predicted_mu.force_N;
        row.stiffness_mrm_N_per_m = r.predicted_mrm.stiffness_N_per_m;
        row.stiffness_mu_N_per_m = r.predicted_mu.stiffness_N_per_m;
        row.max_penetration_m = r.max_penetration_m;
        row.v_contact_mps = r.v_contact_mps;
        row.posture_error_rad = r.posture_error_rad;
        row.velocity_ok = r.velocity_ok;
        row.posture_ok = r.posture_ok;
      } else {
        // the repetitions' warnings after the first one's
        row.warnings.insert(row.warnings.end(), r.warnings.begin(), r.warnings.end());
      }
      if (k == 0 && runs) runs->push_back(std::move(r));
    }
    if (o.perturb) {
      // predictions at the nominal parameters: rerun the prediction without perturbation
      const CoverLaw law(cover_law_params(cfg));
      row.predicted_force_mrm_N = predict_eq16(law, row.mrm_kg, row.pendulum_effective_mass_kg, v).force_N;
      row.predicted_force_mu_N = predict_eq16(law, row.m_u_kg, row.pendulum_effective_mass_kg, v).force_N;
    }
    mean_sd(full, &row.sim_peak_force_N, &row.sim_peak_force_sd_N);
    mean_sd(s300, &row.sim_peak_force_300hz_N, &row.sim_peak_force_300hz_sd_N);
    mean_sd(sensor_full, &row.sim_peak_sensor_full_N, nullptr);
    row.repeats = o.repeat;
    t.rows.push_back(row);
  }
  // ratios high-MRM / low-MRM posture (q_max / q_min in table1.yaml) per scenario
  for (const auto& [sc, v] : cfg.scenario_velocity_mps) {
    const RatioPair pair = ratio_pair(t.rows, sc);
    if (!pair.low || !pair.high) continue;
    const TableRow *lo = pair.low, *hi = pair.high;
    t.ratios.push_back({sc, hi->paper_force_N / lo->paper_force_N, hi->sim_peak_force_N / lo->sim_peak_force_N,
                        hi->sim_peak_force_300hz_N / lo->sim_peak_force_300hz_N,
                        hi->predicted_force_mrm_N / lo->predicted_force_mrm_N,
                        hi->predicted_force_mu_N / lo->predicted_force_mu_N, hi->paper_mrm_kg / lo->paper_mrm_kg,
                        hi->mrm_kg / lo->mrm_kg, lo->configuration, hi->configuration});
  }
  return t;
}

std::string table1_json(const Table1& t, const ExperimentConfig& cfg) {
  json j;
  j["experiment"] = cfg.source.substr(cfg.source.find_last_of('/') + 1);
  j["cover"] = t.cover_summary;
  j["cover_fitted_on"] = t.fitted_on;
  j["prediction_stiffness"] =
      "energy-equivalent linearisation of the undamped cover at each prediction's reduced mass and v_r";
  j["rows"] = table1_table().json<json>(t.rows);
  // the key keeps its name (readers depend on it); its rows are high / low MRM posture
  j["ratios_qmax_over_qmin"] = ratio_table().json<json>(t.ratios);
  j["paper_mrm_note"] = kPaperMrmNote;
  return j.dump(2) + "\n";
}

std::string table1_csv(const Table1& t) { return table1_table().csv(t.rows); }

namespace {
std::string table_ratio_label(const Table1& t, const char* slash) {
  std::vector<std::pair<std::string, std::string>> hl;
  for (const auto& r : t.ratios) hl.emplace_back(r.high, r.low);
  return ratio_label(hl, slash);
}
}  // namespace

std::string table1_md(const Table1& t) {
  std::ostringstream s;
  s << "# Table I replay\n\nCover: " << t.cover_summary << "\n\nCover fitted on: " << fitted_text(t) << "\n\n"
    << table1_table().markdown(t.rows);
  s << "\nForce ratio " << table_ratio_label(t, " / ") << ":\n\n" << ratio_table().markdown(t.ratios);
  s << "\n" << kPaperMrmNote << "\n";
  return s.str();
}

std::string table1_text(const Table1& t) {
  std::ostringstream s;
  char b[512];
  s << "cover: " << t.cover_summary << "\ncover fitted on: " << fitted_text(t) << "\n";
  s << table1_table().text(t.rows);
  s << "force ratio " << table_ratio_label(t, "/") << ":\n";
  for (const auto& r : t.ratios) {
    std::snprintf(b, sizeof b, "  %-3s paper %.3f  sim %.3f  sim300 %.3f  pred MRM %.3f  pred m_u %.3f\n",
                  r.scenario.c_str(), r.paper, r.sim, r.sim_300hz, r.predicted_mrm, r.predicted_mu);
    s << b;
  }
  return s.str();
}

std::string run_series_csv(const ReplayResult& r) {
  std::ostringstream s;
  s << "time_s,penetration_m,penetration_rate_mps,cover_force_N,sensor_force_N,sensor_filtered_N,"
       "striking_point_speed_mps,plate_speed_mps,commanded_speed_mps\n";
  for (const auto& p : r.series) {
    s << significant(p.t_s, 10) << "," << significant(p.delta_m, 9) << "," << significant(p.delta_dot_mps, 9) << "," << significant(p.cover_force_N, 9) << ","
      << significant(p.sensor_force_N, 9) << "," << significant(p.sensor_filtered_N, 9) << "," << significant(p.v_point_mps, 9) << "," << significant(p.v_plate_mps, 9) << ","
      << significant(p.ref_v_mps, 9) << "\n";
  }
  return s.str();
}

std::string run_samples_csv(const ReplayResult& r) {
  std::ostringstream s;
  s << "time_s,sensor_force_300hz_N\n";
  for (const auto& p : r.samples_300hz) s << significant(p.t_s, 10) << "," << significant(p.force_N, 9) << "\n";
  return s.str();
}

std::string run_summary_json(const ReplayResult& r, const std::string& row_name) {
  json j;
  j["row"] = row_name;
  j["velocity_mps"] = r.v_r_mps;
  j["q_contact_rad"] = std::vector<double>(r.q_contact.data(), r.q_contact.data() + r.q_contact.size());
  j["contact_point_m"] = {r.p_contact_W[0], r.p_contact_W[1], r.p_contact_W[2]};
  j["direction"] = {r.u_W[0], r.u_W[1], r.u_W[2]};
  j["mrm_kg"] = r.mrm_kg;
  j["reflected_mass_normal_kg"] = r.reflected_mass_normal_kg;
  j["pendulum_effective_mass_kg"] = r.pendulum_effective_mass_kg;
  j["predicted_force_mrm_N"] = r.predicted_mrm.force_N;
  j["predicted_force_mu_N"] = r.predicted_mu.force_N;
  j["stiffness_mrm_N_per_m"] = r.predicted_mrm.stiffness_N_per_m;
  j["stiffness_mu_N_per_m"] = r.predicted_mu.stiffness_N_per_m;
  j["contact"] = r.contact;
  j["t_contact_s"] = r.t_contact_s;
  j["t_contact_planned_s"] = r.t_contact_planned_s;
  j["v_contact_mps"] = r.v_contact_mps;
  j["v_contact_rel_error"] = r.v_contact_rel_error;
  j["posture_error_rad"] = r.posture_error_rad;
  j["velocity_ok"] = r.velocity_ok;
  j["posture_ok"] = r.posture_ok;
  j["peak_force_N"] = r.peak_force_N;
  j["t_peak_s"] = r.t_peak_s;
  j["peak_sensor_full_rate_N"] = r.peak_sensor_N;
  j["peak_sensor_300hz_N"] = r.peak_sensor_300hz_N;
  j["impact_duration_s"] = r.impact_duration_s;
  j["separated"] = r.separated;
  j["contact_episodes"] = r.contact_episodes;
  j["max_penetration_m"] = r.max_penetration_m;
  j["max_layer_chi"] = r.max_layer_chi;
  j["plate_speed_at_end_mps"] = r.pendulum_speed_after_mps;
  j["steps"] = r.steps;
  j["torque_clamped_steps"] = r.torque_clamped_steps;
  j["mujoco_contact_steps"] = r.mujoco_contact_steps;
  j["approach_path_error_m"] = r.path_error_m;
  if (r.robot_physics_on) {  // only with an option of robot_physics on: the rigid default's files stay as they were
    j["robot_physics"] = {{"control_updates", r.control_updates},
                          {"max_torque_rate_Nm_per_s", r.max_torque_rate_Nm_per_s},
                          {"max_joint_deflection_rad", r.max_joint_deflection_rad},
                          {"reflex_triggered", r.reflex_triggered},
                          {"t_reflex_s", r.t_reflex_s},
                          {"reflex_force_N", r.reflex_force_N},
                          {"reflex_joint", r.reflex_joint}};
  }
  j["warnings"] = r.warnings;
  return j.dump(2) + "\n";
}

}  // namespace mrms::collide
