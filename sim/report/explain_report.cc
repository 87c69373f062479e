#include "sim/report/explain_report.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include "sim/studies/direction_map.h"
#include "sim/studies/direction_map_files.h"
#include "sim/studies/peak_model.h"
#include "sim/studies/sensitivity.h"
#include "sim/studies/unknowns.h"
#include "sim/report/identification_report.h"
#include "sim/report/map_report.h"
#include "src/common/errors.h"
#include "src/common/staged_output.h"
#include "src/common/number_format.h"

namespace mrms::report {
namespace {

namespace fs = std::filesystem;
using studies::DirectionMapConfig;
using studies::Eq16Map;
using collide::ExperimentConfig;
using studies::FitResult;
using studies::RatioRows;
using studies::SensitivityResult;


double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

DirectionMapConfig map_config(const ExplainOptions& o) {
  return studies::load_direction_map_config(o.map_config.empty() ? studies::default_direction_map_path() : o.map_config);
}

// the points a level maps: the simulation point alone (fast) or every point (full)
std::vector<studies::MapPoint> mapped_points(const DirectionMapConfig& mc, ExplainLevel level) {
  if (level == ExplainLevel::kFull) return mc.points;
  for (const auto& p : mc.points)
    if (p.name == mc.sim_point) return {p};
  return {};
}

std::vector<std::string> sensitivity_outputs(const ExperimentConfig& cfg) {
  std::vector<std::string> out;
  for (const auto& r : studies::all_paper_rows(cfg)) out.push_back(r.name());
  for (const auto& sc : studies::ratio_scenarios(cfg)) out.push_back("ratio " + sc);
  return out;
}

studies::FitOptions fit_options(const ExplainOptions& o) {
  studies::FitOptions fo;
  fo.starts = o.fit_starts;
  fo.max_evals_per_start = o.fit_evals_per_start;
  fo.seed = o.seed;
  fo.threads = o.threads;
  return fo;
}

// ---- the sensitivity part -----------------------------------------------------------------

// the opening paragraph: what was varied over which design, and which runs lack a peak
std::string sensitivity_intro(const SensitivityResult& s) {
  const size_t n_rows = s.outputs.size() - (s.outputs.size() > 4 ? 2 : 0);
  std::string intro = "Every parameter the experiment file documents as unknown (" + std::to_string(s.params.size()) +
                      ", each with a range and a source in `unknowns.ranges`) varied over its range; outputs: the "
                      "emulated 300 Hz sensor peak of each Table I row and the " + s.ratio_label + " ratio per scenario. " +
                      std::to_string(s.runs) + " model runs of all " + std::to_string(n_rows) +
                      " rows: one at a time (each parameter at both range ends, the others at the file's values)";
  if (!s.morris.empty())
    intro += " and Morris elementary effects (r = " + std::to_string(s.morris_trajectories) + " trajectories, p = " +
             std::to_string(s.morris_levels) + " levels, seed " + std::to_string(s.seed) + ", " +
             std::to_string(s.morris_trajectories * (static_cast<int>(s.params.size()) + 1)) + " runs)";
  intro += ". Switches enter as 0/1; a factor that acts only with a switch on (joint stiffness and rotor inertia with "
           "elastic joints, the reflex threshold with the reflex) shows no effect one at a time and acts in the Morris "
           "design, where the switches vary too.";
  if (s.runs_without_contact > 0)
    intro += " " + std::to_string(s.runs_without_contact) +
             " runs had a row that did not strike as the experiment says (no cover contact, contact off the commanded "
             "speed or posture, the hand reaching the pendulum elsewhere, an unstable simulation, or a combination the "
             "replay refuses, such as a joint mode the timestep cannot resolve); their outputs are missing.";
  return intro;
}

// the reach of each output over every run
ReportTable reach_table(const SensitivityResult& s) {
  ReportTable reach;
  reach.caption = "Reach of each output over every run (paper and replay for comparison):";
  reach.rows.push_back({"output", "paper", "replay (file's values)", "lowest", "highest"});
  for (size_t j = 0; j < s.outputs.size(); ++j) {
    const bool ratio = s.outputs[j].rfind("ratio", 0) == 0;
    const char* fmt = ratio ? "%.3f" : "%.1f N";
    reach.rows.push_back({s.outputs[j], formatted(fmt, s.y_paper[j], NonFinite::kNotAvailable), formatted(fmt, s.y_nominal[j], NonFinite::kNotAvailable), formatted(fmt, s.y_min[j], NonFinite::kNotAvailable), formatted(fmt, s.y_max[j], NonFinite::kNotAvailable)});
  }
  return reach;
}

// the indices of the ratio outputs
std::vector<size_t> ratio_outputs(const SensitivityResult& s) {
  std::vector<size_t> ratio_j;
  for (size_t j = 0; j < s.outputs.size(); ++j)
    if (s.outputs[j].rfind("ratio", 0) == 0) ratio_j.push_back(j);
  return ratio_j;
}

// one at a time, on the ratios, sorted by span
ReportTable oat_table(const SensitivityResult& s) {
  const std::vector<size_t> ratio_j = ratio_outputs(s);
  std::vector<size_t> idx(s.oat.size());
  for (size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  auto span = [&](size_t i) {
    double m = 0.0;
    for (size_t j : ratio_j) {
      const double d = std::fabs(s.oat[i].y_high[j] - s.oat[i].y_low[j]);
      if (std::isfinite(d)) m = std::max(m, d);
    }
    return m;
  };
  std::stable_sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return span(a) > span(b); });
  ReportTable t;
  t.caption = "One at a time, the ratios at each parameter's low / high end (largest effect first):";
  std::vector<std::string> head{"parameter", "range"};
  for (size_t j : ratio_j) head.push_back(s.outputs[j] + " low / high");
  t.rows.push_back(head);
  for (size_t i : idx) {
    std::vector<std::string> row{s.oat[i].param, significant(s.oat[i].low, 4, NonFinite::kNotAvailable) + " .. " + significant(s.oat[i].high, 4, NonFinite::kNotAvailable)};
    for (size_t j : ratio_j) row.push_back(fixed(s.oat[i].y_low[j], 3, NonFinite::kNotAvailable) + " / " + fixed(s.oat[i].y_high[j], 3, NonFinite::kNotAvailable));
    t.rows.push_back(row);
  }
  return t;
}

// the Morris ranking of the ratios by mu* of the first one, the eight largest
ReportTable morris_table(const SensitivityResult& s) {
  const std::vector<size_t> ratio_j = ratio_outputs(s);
  std::vector<size_t> idx(s.morris.size());
  for (size_t i = 0; i < idx.size(); ++i) idx[i] = i;
  const size_t j0 = ratio_j.empty() ? 0 : ratio_j.front();
  auto key = [&](size_t i) { return std::isfinite(s.morris[i].mu_star[j0]) ? s.morris[i].mu_star[j0] : -1.0; };
  std::stable_sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return key(a) > key(b); });
  ReportTable t;
  t.caption = "Morris ranking by mu* (mean absolute elementary effect over the whole range; sigma: interactions and "
              "non-linearity) of the ratios, the eight largest:";
  std::vector<std::string> head{"parameter"};
  for (size_t j : ratio_j) {
    head.push_back("mu* " + s.outputs[j]);
    head.push_back("sigma " + s.outputs[j]);
  }
  t.rows.push_back(head);
  for (size_t k = 0; k < idx.size() && k < 8; ++k) {
    const auto& m = s.morris[idx[k]];
    std::vector<std::string> row{m.param};
    for (size_t j : ratio_j) {
      row.push_back(fixed(m.mu_star[j], 4, NonFinite::kNotAvailable));
      row.push_back(fixed(m.sigma[j], 4, NonFinite::kNotAvailable));
    }
    t.rows.push_back(row);
  }
  return t;
}

// only the ratios' charts in the section; the per-row charts are linked as files
std::vector<ReportFigure> tornado_figures(const std::vector<std::string>& tornado_pngs) {
  std::vector<ReportFigure> figures;
  for (const auto& png : tornado_pngs) {
    if (png.find("tornado_ratio") == std::string::npos) continue;
    const std::string stem = png.substr(0, png.size() - 4);
    figures.push_back({"One at a time: " + stem.substr(stem.find("tornado_") + 8) + " (tornado chart)", png, stem + ".svg"});
  }
  return figures;
}

ExplanationPart sensitivity_part(const SensitivityResult& s, const std::vector<std::string>& tornado_pngs) {
  ExplanationPart p;
  p.heading = "Sensitivity of every unknown";
  p.paragraphs.push_back(sensitivity_intro(s));
  p.tables.push_back(reach_table(s));
  if (!s.oat.empty()) p.tables.push_back(oat_table(s));
  if (!s.morris.empty()) p.tables.push_back(morris_table(s));
  p.figures = tornado_figures(tornado_pngs);
  return p;
}

std::string from_unit_text(const collide::UnknownRange& r, double u) { return significant(studies::from_unit(r, u), 4, NonFinite::kNotAvailable); }

// Morris runs whose ratios all lie within tol of the paper's; rows_ok: and every row within
// kHeldOutTolerance of the paper's force
struct RunMatch {
  size_t run;
  double ratio_error, row_error;
};
std::vector<RunMatch> matching_runs(const SensitivityResult& s, double tol) {
  std::vector<RunMatch> out;
  for (size_t i = 0; i < s.morris_runs.size(); ++i) {
    const auto& y = s.morris_runs[i].y;
    double re = 0.0, fe = 0.0;
    bool finite = true;
    for (size_t j = 0; j < s.outputs.size(); ++j) {
      if (!std::isfinite(y[j])) finite = false;
      if (s.outputs[j].rfind("ratio", 0) == 0)
        re = std::max(re, std::fabs(y[j] - s.y_paper[j]));
      else
        fe = std::max(fe, std::fabs(y[j] / s.y_paper[j] - 1.0));
    }
    if (finite && re <= tol) out.push_back({i, re, fe});
  }
  std::stable_sort(out.begin(), out.end(), [](const RunMatch& a, const RunMatch& b) { return a.row_error < b.row_error; });
  return out;
}

// the switches on and the values of a run, as text
std::string run_values_text(const SensitivityResult& s, size_t run, const ExperimentConfig& cfg) {
  std::string on, values;
  for (size_t p = 0; p < s.params.size(); ++p) {
    const double v = s.morris_runs[run].values[p];
    if (studies::find_unknown(s.params[p]).boolean) {
      if (v >= 0.5) on += (on.empty() ? "" : ", ") + s.params[p];
    } else if (v != studies::unknown_nominal(cfg, s.params[p])) {
      values += (values.empty() ? "" : ", ") + s.params[p] + " = " + significant(v, 4, NonFinite::kNotAvailable);
    }
  }
  return "switches on: " + (on.empty() ? std::string("none") : on) + "; " + values;
}

void add_matching_runs(ExplanationPart* p, const SensitivityResult& s, const ExperimentConfig& cfg, double tol) {
  if (s.morris_runs.empty()) return;
  const auto m = matching_runs(s, tol);
  size_t full = 0;
  for (const auto& r : m) full += r.row_error <= studies::kHeldOutTolerance;
  std::string text = "Of the " + std::to_string(s.morris_runs.size()) + " Morris runs (each a combination of every "
                     "unknown within its range), " + std::to_string(m.size()) + " give both ratios within " +
                     fixed(tol, 2, NonFinite::kNotAvailable) + " of the paper's, and " + std::to_string(full) + " of those also every row's force "
                     "within " + fixed(100 * studies::kHeldOutTolerance, 0, NonFinite::kNotAvailable) + " % (all runs: why/sensitivity_runs.csv).";
  if (!m.empty())
    text += " These are single samples judged on all four rows, not fits with held-out rows: leads to examine, not "
            "explanations.";
  p->paragraphs.push_back(text);
  if (m.empty()) return;
  ReportTable t;
  t.caption = "Morris runs that reproduce both ratios, closest rows first (at most five):";
  std::vector<std::string> head{"run"};
  for (size_t j = 0; j < s.outputs.size(); ++j) head.push_back(s.outputs[j]);
  head.push_back("largest row error");
  head.push_back("values");
  t.rows.push_back(head);
  for (size_t k = 0; k < m.size() && k < 5; ++k) {
    std::vector<std::string> row{std::to_string(m[k].run)};
    for (size_t j = 0; j < s.outputs.size(); ++j)
      row.push_back(formatted(s.outputs[j].rfind("ratio", 0) == 0 ? "%.3f" : "%.1f", s.morris_runs[m[k].run].y[j], NonFinite::kNotAvailable));
    row.push_back(formatted("%.1f %%", 100 * m[k].row_error, NonFinite::kNotAvailable));
    row.push_back(run_values_text(s, m[k].run, cfg));
    t.rows.push_back(row);
  }
  p->tables.push_back(t);
  // what the matching runs have in common: each switch's share on, each continuous
  // parameter's median position in its range (0 = low end, 1 = high end), against the
  // design's own balance (every level equally often)
  std::string common;
  for (size_t q = 0; q < s.params.size(); ++q) {
    const collide::UnknownRange& r = studies::unknown_range(cfg, s.params[q]);
    std::vector<double> u;
    for (const auto& x : m) u.push_back(studies::to_unit(r, s.morris_runs[x.run].values[q]));
    std::sort(u.begin(), u.end());
    const double med = u.size() % 2 ? u[u.size() / 2] : 0.5 * (u[u.size() / 2 - 1] + u[u.size() / 2]);
    double on = 0.0;
    for (double v : u) on += v >= 0.5;
    on /= u.size();
    if (r.scale == "boolean") {
      if (on >= 0.75 || on <= 0.25) common += (common.empty() ? "" : "; ") + s.params[q] + (on >= 0.75 ? " on" : " off") +
                                                  " in " + fixed(100 * on, 0, NonFinite::kNotAvailable) + " %";
    } else if (med >= 0.75 || med <= 0.25) {
      common += (common.empty() ? "" : "; ") + s.params[q] + " near its " + (med >= 0.75 ? "high" : "low") +
                " end (median " + from_unit_text(r, med) + ")";
    }
  }
  p->paragraphs.push_back("What the matching runs have in common (a switch on or off in at least 75 % of them, or a "
                          "parameter's median in the outer quarters of its range; the design puts each level equally "
                          "often): " + (common.empty() ? std::string("nothing stands out") : common) + ".");
}

// ---- the candidates part ------------------------------------------------------------------

ExplanationPart candidates_part(const std::vector<FitResult>& fits, const studies::FitOptions& fo, double wall_s) {
  ExplanationPart p;
  p.heading = "Candidate explanations (fits judged on held-out rows)";
  p.paragraphs.push_back(
      "Each candidate is a group of unknowns (the experiment file's `unknowns.candidates`) fitted, bounded to the "
      "documented ranges, on three of the four Table I rows and judged on the fourth (leave-one-row-out), so no "
      "number below is judged on the row it was fitted on. Optimiser: multi-start Nelder-Mead (NLopt LN_NELDERMEAD), " +
      std::to_string(fo.starts) + " starts (the file's values and seeded uniform ones, seed " + std::to_string(fo.seed) +
      ") of at most " + std::to_string(fo.max_evals_per_start) +
      " evaluations each, objective sum log(F_sim_300Hz / F_paper)^2 over the fit rows; " + fixed(wall_s, 0, NonFinite::kNotAvailable) +
      " s in all. A value within 1 % of its range's end is AT BOUND: the search wanted to leave the documented "
      "range, so the candidate is not plausible. \"Reproduces\" means plausible, the held-out row within " +
      fixed(100 * studies::kHeldOutTolerance, 0, NonFinite::kNotAvailable) + " % and both ratios within " + fixed(studies::kRatioTolerance, 2, NonFinite::kNotAvailable) +
      " of the paper's.");
  ReportTable t;
  t.caption = "Candidates (prior: the file's values, fitted on nothing):";
  std::vector<std::string> head{"candidate", "fitted values", "held out", "held-out error"};
  if (!fits.empty())
    for (const auto& sc : fits.front().ratio_scenarios) head.push_back("ratio " + sc);
  head.push_back("plausible");
  head.push_back("reproduces");
  t.rows.push_back(head);
  for (const auto& fr : fits) {
    std::string values;
    for (size_t i = 0; i < fr.free.size(); ++i)
      values += (i ? ", " : "") + fr.free[i] + " = " + significant(fr.values[i], 4, NonFinite::kNotAvailable) + (fr.at_bound[i] ? " (AT BOUND)" : "");
    std::string held;
    for (const auto& r : fr.held_out_rows) held += (held.empty() ? "" : ", ") + r.name();
    std::vector<std::string> row{fr.set_name, values.empty() ? "-" : values, fr.free.empty() ? "all" : held,
                                 formatted("%.1f %%", 100 * fr.max_abs_held_out_error(), NonFinite::kNotAvailable)};
    for (size_t s = 0; s < fr.ratio.size(); ++s) row.push_back(fixed(fr.ratio[s], 3, NonFinite::kNotAvailable) + " (paper " + fixed(fr.ratio_paper[s], 3, NonFinite::kNotAvailable) + ")");
    row.push_back(fr.plausible() ? "yes" : "no");
    row.push_back(fr.reproduces() ? "yes" : "no");
    t.rows.push_back(row);
  }
  p.tables.push_back(t);
  p.paragraphs.push_back(studies::candidates_verdict(fits));
  return p;
}

double max_finite(double a, double b) {
  if (!std::isfinite(a)) return b;
  if (!std::isfinite(b)) return a;
  return std::max(a, b);
}

}  // namespace

ExplainLevel parse_explain_level(const std::string& text) {
  if (text == "none") return ExplainLevel::kNone;
  if (text == "fast") return ExplainLevel::kFast;
  if (text == "full") return ExplainLevel::kFull;
  throw InputError("--explain: expected none, fast or full, got '" + text + "'");
}

void check_explain_inputs(const ExperimentConfig& cfg, const ExplainOptions& o) {
  if (o.level == ExplainLevel::kNone) return;
  if (o.threads < 1 || o.threads > 256) throw InputError("--threads: expected 1..256, got " + std::to_string(o.threads));
  const DirectionMapConfig mc = map_config(o);
  if (mapped_points(mc, o.level).empty())
    throw InputError(mc.source + ": sim_point '" + mc.sim_point + "' is not one of the map's points");
  // the explanation is about the ratio: without one (or with one the map cannot take) say
  // how to run the table alone
  try {
    studies::ratio_rows(cfg);
  } catch (const InputError& e) {
    throw InputError(std::string("--explain: ") + e.what() + " (use --explain none for the table alone)");
  }
  if (o.level != ExplainLevel::kFull) return;
  if (cfg.unknowns.ranges.empty())
    throw InputError(cfg.source + ": --explain full varies the documented unknowns, but the file has no `unknowns` section");
  if (o.morris_trajectories < 1 || o.morris_trajectories > 1000)
    throw InputError("Morris trajectories: expected 1..1000, got " + std::to_string(o.morris_trajectories));
  if (o.morris_levels < 2 || o.morris_levels > 100 || o.morris_levels % 2)
    throw InputError("Morris levels: expected an even count in 2..100, got " + std::to_string(o.morris_levels));
  if (o.fit_starts < 1 || o.fit_starts > 1000) throw InputError("fit starts: expected 1..1000, got " + std::to_string(o.fit_starts));
  if (o.fit_evals_per_start < 1 || o.fit_evals_per_start > 100000)
    throw InputError("fit evaluations per start: expected 1..100000, got " + std::to_string(o.fit_evals_per_start));
}

std::vector<std::string> explanation_output_files(const ExperimentConfig& cfg, const ExplainOptions& o) {
  std::vector<std::string> files;
  if (o.level == ExplainLevel::kNone) return files;
  const DirectionMapConfig mc = map_config(o);
  const RatioRows rr = studies::ratio_rows(cfg);
  for (const auto& p : mapped_points(mc, o.level)) {
    files.push_back("why/map_eq16_" + p.name + ".csv");
    if (!o.plots) continue;
    for (const auto& sc : rr.scenarios)
      for (const char* ext : {".png", ".svg"}) files.push_back("plots/map_eq16_" + p.name + "_" + sc + ext);
    if (p.name == mc.sim_point)
      for (const char* ext : {".png", ".svg"}) files.push_back("plots/map_mu_ratio_" + p.name + ext);
  }
  if (o.level != ExplainLevel::kFull) return files;
  files.push_back("why/map_sim.csv");
  for (const char* n : {"why/sensitivity.json", "why/sensitivity_oat.csv", "why/sensitivity_morris.csv", "why/sensitivity_runs.csv"})
    files.push_back(n);
  if (!cfg.unknowns.candidates.empty())
    for (const char* n : {"why/candidates.csv", "why/candidates.json"}) files.push_back(n);
  if (o.plots) {
    for (const auto& sc : rr.scenarios)
      for (const char* ext : {".png", ".svg"}) files.push_back("plots/map_sim_" + sc + ext);
    SensitivityResult names;
    names.outputs = sensitivity_outputs(cfg);
    for (size_t j = 0; j < names.outputs.size(); ++j)
      for (const char* ext : {".png", ".svg"}) files.push_back(tornado_stem(names, j) + ext);
  }
  return files;
}

namespace {

// the eq. (16) maps of the points, their CSV files and timing
std::vector<Eq16Map> explain_eq16_maps(StagedFiles* staged, const ExperimentConfig& cfg, const Robot& robot,
                                       const DirectionMapConfig& mc, const std::vector<studies::MapPoint>& points,
                                       Explanation* ex) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<studies::MapDirection> fine = studies::sphere_grid(mc.eq16_latitudes, mc.eq16_longitudes);
  const std::vector<Eq16Map> eq16 = compute_eq16_maps(cfg, robot, mc, points, fine);
  for (const auto& m : eq16) {
    const std::string name = "why/map_eq16_" + m.point.name + ".csv";
    staged->write(name, studies::eq16_map_csv(m));
    ex->data_files.push_back(name);
  }
  ex->timings.push_back("eq. (16) map: " + std::to_string(points.size()) + " point(s) x " + std::to_string(fine.size()) +
                        " directions in " + fixed(seconds_since(t0), 2, NonFinite::kNotAvailable) + " s");
  return eq16;
}

// the simulated map on sim_dirs, its CSV file and timing
studies::SimMapCsv explain_sim_map(StagedFiles* staged, const ExperimentConfig& cfg, const Robot& robot,
                                   const DirectionMapConfig& mc, const RatioRows& rr,
                                   const std::vector<studies::MapDirection>& sim_dirs, const ExplainOptions& o,
                                   Explanation* ex) {
  const auto t0 = std::chrono::steady_clock::now();
  studies::SimMapOptions so;
  so.threads = o.threads;
  so.progress = o.progress;
  const auto rows = studies::compute_sim_map(cfg, robot, mc, sim_dirs, so);
  const std::string text = studies::sim_map_csv(rows, rr, "{}", static_cast<int>(sim_dirs.size()));
  studies::SimMapCsv sim = studies::parse_sim_map_csv(text, "simulated map");
  staged->write("why/map_sim.csv", text);
  ex->data_files.push_back("why/map_sim.csv");
  ex->timings.push_back("simulated map: " + std::to_string(sim_dirs.size()) + " directions x " +
                        std::to_string(2 * rr.scenarios.size()) + " rows in " + fixed(seconds_since(t0), 1, NonFinite::kNotAvailable) + " s on " +
                        std::to_string(o.threads) + " threads");
  return sim;
}

// what the maps show: the largest ratios per scenario and whether a direction matches
ExplanationEvidence map_evidence(const DirectionMapConfig& mc, const RatioRows& rr, const std::vector<Eq16Map>& eq16,
                                 const studies::SimMapCsv* sim, const std::vector<studies::MapDirection>& sim_dirs) {
  ExplanationEvidence ev;
  ev.scenarios = rr.scenarios;
  ev.paper_ratio = rr.paper_ratio;
  ev.ratio_label = rr.label();
  ev.ratio_tolerance = mc.match_tolerance;
  ev.eq16_max_ratio.assign(rr.scenarios.size(), NAN);
  ev.sim_map_max_ratio.assign(rr.scenarios.size(), NAN);
  ev.sensitivity_max_ratio.assign(rr.scenarios.size(), NAN);
  for (const auto& m : eq16) {
    const studies::MapVerdict v = eq16_verdict(m, true, mc.match_tolerance);
    for (size_t s = 0; s < rr.scenarios.size(); ++s) ev.eq16_max_ratio[s] = max_finite(ev.eq16_max_ratio[s], v.max_ratio[s]);
    ev.direction_match = ev.direction_match || !v.matches.empty();
  }
  if (sim) {
    const studies::MapVerdict v = sim_verdict(*sim, sim_dirs, rr, false, mc.match_tolerance);
    ev.sim_map_max_ratio = v.max_ratio;
    ev.direction_match = ev.direction_match || !v.matches.empty();
  }
  return ev;
}

studies::SensitivityOptions sensitivity_options(const ExplainOptions& o) {
  studies::SensitivityOptions so;
  so.params = o.sensitivity_params;
  so.morris_trajectories = o.morris_trajectories;
  so.morris_levels = o.morris_levels;
  so.seed = o.seed;
  so.threads = o.threads;
  return so;
}

// the sensitivity's data files and, with plots, its tornado charts (the ratios' charts go
// into the section, the others are listed as files); returns every chart's PNG
std::vector<std::string> write_sensitivity_files(StagedFiles* staged, const ExperimentConfig& cfg,
                                                 const SensitivityResult& s, bool plots, Explanation* ex) {
  staged->write("why/sensitivity.json", studies::sensitivity_json(s, cfg));
  staged->write("why/sensitivity_oat.csv", studies::sensitivity_oat_csv(s));
  staged->write("why/sensitivity_morris.csv", studies::sensitivity_morris_csv(s));
  for (const char* n : {"why/sensitivity.json", "why/sensitivity_oat.csv", "why/sensitivity_morris.csv"})
    ex->data_files.push_back(n);
  std::vector<std::string> pngs;
  if (plots) pngs = write_tornado_charts(staged->root(), s);
  for (const auto& png : pngs)
    if (png.find("tornado_ratio") == std::string::npos) ex->data_files.push_back(png);
  staged->write("why/sensitivity_runs.csv", studies::sensitivity_runs_csv(s));
  ex->data_files.push_back("why/sensitivity_runs.csv");
  return pngs;
}

// what the sensitivity shows: the Morris runs that match, the largest ratio per scenario
void add_sensitivity_evidence(ExplanationEvidence* ev, const SensitivityResult& s, const RatioRows& rr, double tol) {
  const auto m = matching_runs(s, tol);
  ev->sensitivity_samples = static_cast<int>(s.morris_runs.size());
  ev->sensitivity_ratio_matches = static_cast<int>(m.size());
  for (const auto& r : m) ev->sensitivity_full_matches += r.row_error <= studies::kHeldOutTolerance;
  ev->sensitivity_ran = true;
  for (size_t s_i = 0; s_i < rr.scenarios.size(); ++s_i)
    for (size_t j = 0; j < s.outputs.size(); ++j)
      if (s.outputs[j] == "ratio " + rr.scenarios[s_i]) ev->sensitivity_max_ratio[s_i] = s.y_max[j];
}

// the sensitivity of every unknown: its files, its part of the section, its evidence
void explain_sensitivity(StagedFiles* staged, const ExperimentConfig& cfg, const DirectionMapConfig& mc,
                         const RatioRows& rr, const ExplainOptions& o, Explanation* ex, ExplanationEvidence* ev) {
  const auto t0 = std::chrono::steady_clock::now();
  const SensitivityResult s = studies::run_sensitivity(cfg, studies::replay_peak_model(), sensitivity_options(o));
  const std::vector<std::string> pngs = write_sensitivity_files(staged, cfg, s, o.plots, ex);
  ex->section.sensitivity = sensitivity_part(s, pngs);
  add_matching_runs(&ex->section.sensitivity, s, cfg, mc.match_tolerance);
  add_sensitivity_evidence(ev, s, rr, mc.match_tolerance);
  ex->timings.push_back("sensitivity: " + std::to_string(s.runs) + " model runs in " + fixed(seconds_since(t0), 1, NonFinite::kNotAvailable) +
                        " s on " + std::to_string(o.threads) + " threads");
}

// the prior and every candidate of the file, each fitted leave-one-row-out
std::vector<FitResult> fit_candidates(const ExperimentConfig& cfg, const studies::FitOptions& fo, bool progress) {
  studies::FitProgress tell;
  if (progress)
    tell = [](const std::string& name, size_t rows, const FitResult& fit) {
      std::fprintf(stderr, "collide: candidate %s fitted on %zu rows: %d evaluations, %.1f s\n", name.c_str(), rows,
                   fit.evaluations, fit.wall_s);
    };
  return studies::fit_parameter_sets(cfg, cfg.unknowns.candidates, studies::leave_one_out_row_sets(cfg),
                                     studies::replay_peak_model(), fo, tell);
}

// what the candidates show: the plausible ones that reproduce, the closest in its ratios
void add_candidate_evidence(ExplanationEvidence* ev, const std::vector<FitResult>& fits) {
  ev->candidates_ran = true;
  double best = INFINITY;
  for (const auto& fr : fits) {
    if (fr.free.empty() || !fr.plausible()) continue;
    if (fr.reproduces()) ev->reproducing_candidates.push_back(fr.set_name);
    if (fr.max_abs_ratio_error() < best) {
      best = fr.max_abs_ratio_error();
      ev->best_candidate = fr.set_name + " (held out " + fr.held_out_rows.front().name() + ")";
      ev->best_candidate_ratio = fr.ratio;
    }
  }
}

// the candidate explanations, leave-one-row-out: their files, part and evidence
void explain_candidates(StagedFiles* staged, const ExperimentConfig& cfg, const ExplainOptions& o, Explanation* ex,
                        ExplanationEvidence* ev) {
  const auto t0 = std::chrono::steady_clock::now();
  const studies::FitOptions fo = fit_options(o);
  const std::vector<FitResult> fits = fit_candidates(cfg, fo, o.progress);
  const double wall = seconds_since(t0);
  staged->write("why/candidates.csv", studies::candidates_csv(fits));
  staged->write("why/candidates.json", studies::candidates_json(fits, cfg, fo));
  ex->data_files.push_back("why/candidates.csv");
  ex->data_files.push_back("why/candidates.json");
  ex->section.candidates = candidates_part(fits, fo, wall);
  ex->timings.push_back("candidates: " + std::to_string(fits.size() - 1) + " fits in " + fixed(wall, 1, NonFinite::kNotAvailable) + " s on " +
                        std::to_string(o.threads) + " threads");
  add_candidate_evidence(ev, fits);
}

// the closing note of the fast level: what it shows and what the full level adds
std::string fast_level_note() {
  return "A direction or a point changes masses, and masses act alike at both speeds: with a rate-independent cover "
         "whose force grows as a power of the compression, the force ratio between two struck masses is the same at "
         "every speed (eq. (16) and its power-law form), while the paper's ratios of the two scenarios differ. This is "
         "the fast part of the evidence. `collide --scenario all --explain full` adds the eq. (16) maps of the "
         "other striking points, the simulated map, the sensitivity of every documented unknown (tornado charts and "
         "Morris ranking) and the candidate explanations fitted with held-out rows; `collide map`, `collide "
         "sensitivity` and `collide calibrate --free` run each study on its own.";
}

// the report's parameter rows of the explanation
std::vector<std::pair<std::string, std::string>> explanation_parameters(const DirectionMapConfig& mc, const ExplainOptions& o,
                                                                        bool full) {
  std::vector<std::pair<std::string, std::string>> parameters;
  parameters.push_back({"explanation", full ? "full" : "fast"});
  parameters.push_back({"map file", mc.source});
  if (full) {
    parameters.push_back({"Morris design", "r = " + std::to_string(o.morris_trajectories) + ", p = " +
                                               std::to_string(o.morris_levels) + ", seed " + std::to_string(o.seed)});
    parameters.push_back({"candidate fits", std::to_string(o.fit_starts) + " starts x " +
                                                std::to_string(o.fit_evals_per_start) + " evaluations, seed " +
                                                std::to_string(o.seed)});
  }
  return parameters;
}

}  // namespace

Explanation write_explanation(StagedFiles* staged, const ExperimentConfig& cfg, const Robot& robot, const ExplainOptions& o) {
  Explanation ex;
  if (o.level == ExplainLevel::kNone) return ex;
  check_explain_inputs(cfg, o);
  const DirectionMapConfig mc = map_config(o);
  const RatioRows rr = studies::ratio_rows(cfg);
  const bool full = o.level == ExplainLevel::kFull;
  const auto points = mapped_points(mc, o.level);
  for (const auto& p : points) robot.point(p.point);  // every point valid before the runs

  const std::vector<Eq16Map> eq16 = explain_eq16_maps(staged, cfg, robot, mc, points, &ex);
  const std::vector<studies::MapDirection> sim_dirs =
      studies::band_grid(mc.sim_latitudes, mc.sim_longitudes, mc.max_elevation_deg);
  studies::SimMapCsv sim;
  if (full) sim = explain_sim_map(staged, cfg, robot, mc, rr, sim_dirs, o, &ex);
  std::vector<ReportFigure> map_figures;
  if (o.plots) map_figures = draw_map_figures(staged->root(), mc, eq16, full ? &sim : nullptr, sim_dirs);
  const ExplanationSection maps = map_explanation(mc, eq16, full ? &sim : nullptr, sim_dirs, map_figures);
  ex.section.intro = maps.intro;
  ex.section.direction_map = maps.direction_map;

  ExplanationEvidence ev = map_evidence(mc, rr, eq16, full ? &sim : nullptr, sim_dirs);
  if (full) explain_sensitivity(staged, cfg, mc, rr, o, &ex, &ev);
  if (full && !cfg.unknowns.candidates.empty()) explain_candidates(staged, cfg, o, &ex, &ev);
  ex.section.conclusion = explanation_conclusion(ev);
  if (!full) ex.section.conclusion.push_back(fast_level_note());
  ex.parameters = explanation_parameters(mc, o, full);
  return ex;
}

Explanation write_explanation(const fs::path& out, const ExperimentConfig& cfg, const Robot& robot, const ExplainOptions& o) {
  StagedFiles staged(out);
  Explanation ex = write_explanation(&staged, cfg, robot, o);
  staged.commit();
  return ex;
}

namespace {

// "I 1.223, II 1.440": one value per scenario of the evidence
std::string scenario_list(const ExplanationEvidence& e, const std::vector<double>& v) {
  const size_t n = e.scenarios.size();
  std::string s;
  for (size_t i = 0; i < n && i < v.size(); ++i) s += (i ? ", " : "") + e.scenarios[i] + " " + fixed(v[i], 3, NonFinite::kNotAvailable);
  return s;
}

// how far short of the paper's ratio every route fell (per scenario, the largest reached)
std::vector<double> largest_reached(const ExplanationEvidence& e) {
  const size_t n = e.scenarios.size();
  std::vector<double> reach(n, NAN);
  for (size_t i = 0; i < n; ++i) {
    if (i < e.eq16_max_ratio.size()) reach[i] = max_finite(reach[i], e.eq16_max_ratio[i]);
    if (i < e.sim_map_max_ratio.size()) reach[i] = max_finite(reach[i], e.sim_map_max_ratio[i]);
    if (i < e.sensitivity_max_ratio.size()) reach[i] = max_finite(reach[i], e.sensitivity_max_ratio[i]);
  }
  return reach;
}

// the paper's ratios against the largest the maps and the sensitivity reached
std::string ratios_paragraph(const ExplanationEvidence& e) {
  const size_t n = e.scenarios.size();
  auto list = [&](const std::vector<double>& v) { return scenario_list(e, v); };
  const std::vector<double> reach = largest_reached(e);
  bool all_short = true;
  for (size_t i = 0; i < n; ++i) all_short = all_short && std::isfinite(reach[i]) && reach[i] < e.paper_ratio[i] - e.ratio_tolerance;
  std::string s = "The paper measured force ratios " + e.ratio_label + " of " + list(e.paper_ratio) + ". ";
  s += "The largest ratios the evidence here reaches are " + list(reach) +
       " (over the mapped directions where the named point strikes first";
  if (e.sensitivity_ran) s += ", and over every sensitivity run";
  s += "). ";
  if (e.direction_match)
    s += "Some striking directions reproduce both measured ratios within " + fixed(e.ratio_tolerance, 2, NonFinite::kNotAvailable) +
         ": the paper does not state its direction, so that is a candidate explanation, not a finding.";
  else if (all_short && e.sensitivity_ran)
    s += "None reaches the paper's: within the documented ranges, neither the striking direction and point nor any "
         "unknown of the model, alone or together with the others, makes the postures differ as much as measured.";
  else if (all_short)
    s += "None reaches the paper's: no striking direction at the mapped point makes the postures differ as much as "
         "measured.";
  else
    s += "Ratios as large as the paper's occur, but no mapped direction gives both measured ratios together.";
  return s;
}

// how many Morris runs reproduce both ratios, and every row
std::string morris_paragraph(const ExplanationEvidence& e) {
  std::string m = std::to_string(e.sensitivity_ratio_matches) + " of " + std::to_string(e.sensitivity_samples) +
                  " Morris runs, each a combination of every unknown within its range, give both ratios within " +
                  fixed(e.ratio_tolerance, 2, NonFinite::kNotAvailable) + " of the paper's";
  if (e.sensitivity_ratio_matches > 0)
    m += ", and " + std::to_string(e.sensitivity_full_matches) + " of them also every row within 10 %: the unknowns "
         "together can make the postures differ as measured where none does alone. Those runs are samples judged on "
         "the rows they are compared with, not validated explanations (the table above lists them).";
  else
    m += ".";
  return m;
}

// the reproducing candidates, or the closest plausible one
std::string candidates_paragraph(const ExplanationEvidence& e) {
  if (!e.reproducing_candidates.empty()) {
    std::string names;
    for (const auto& r : e.reproducing_candidates) names += (names.empty() ? "" : ", ") + r;
    return "Plausible candidates reproduce held-out rows within the tolerances: " + names +
           ". They are explanations the data allow, to be checked against the real experiment, not defaults.";
  }
  std::string best;
  if (!e.best_candidate.empty())
    best = " The closest plausible candidate, " + e.best_candidate + ", gives ratios " + scenario_list(e, e.best_candidate_ratio) + ".";
  return "No plausible candidate (every fitted value inside its documented range) reproduces its held-out row "
         "within 10 % together with both ratios within 0.05." + best;
}

// what the scenarios' ratios say about the kind of effect that is missing
std::string missing_effect_paragraph(const ExplanationEvidence& e) {
  const double paper_gap = std::fabs(e.paper_ratio[1] - e.paper_ratio[0]);
  return "What would have to be true of the real experiment: the measured ratios of the two scenarios differ by " +
         fixed(paper_gap, 3, NonFinite::kNotAvailable) + ", but a change of direction, point or mass acts alike at both speeds: with a "
         "rate-independent cover whose force grows as a power of the compression, the force ratio between two "
         "struck masses is the same at every speed (eq. (16) and its power-law form). So the posture effect in Table I needs something that "
         "depends on the speed and differs between the postures - the real controller's or collision reaction's "
         "response, a rate-dependent cover beyond the modelled damping, or a struck mass much heavier than the "
         "modelled pendulum together with such a rate effect - or the measured ratios are less certain than the "
         "spread of their three runs suggests. The suite's defaults are not tuned to close the gap.";
}

}  // namespace

std::vector<std::string> explanation_conclusion(const ExplanationEvidence& e) {
  std::vector<std::string> c;
  const size_t n = e.scenarios.size();
  c.push_back(ratios_paragraph(e));
  if (e.sensitivity_ran && e.sensitivity_samples > 0) c.push_back(morris_paragraph(e));
  if (e.candidates_ran) c.push_back(candidates_paragraph(e));
  // every route ran and none explains the ratios: say what kind of effect is missing
  if (!e.direction_match && e.reproducing_candidates.empty() && e.sensitivity_ran && e.candidates_ran &&
      e.sensitivity_ratio_matches == 0 && n >= 2 && e.paper_ratio.size() >= 2)
    c.push_back(missing_effect_paragraph(e));
  return c;
}

}  // namespace mrms::report
