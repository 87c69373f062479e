#include "sim/studies/identification.h"

#include <nlopt.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "sim/studies/unknowns.h"
#include "src/common/errors.h"
#include "src/common/parallel_for.h"
#include "src/common/splitmix.h"
#include "src/metrics/brent.h"
#include "src/common/number_format.h"

namespace mrms::studies {

using namespace collide;  // the rig, replay and Table I this runs

namespace {



struct StartState {
  const ExperimentConfig* cfg;
  const std::vector<std::string>* free;
  const std::vector<UnknownRange>* ranges;
  const std::vector<RowSpec>* rows;
  const std::vector<double>* paper;
  const PeakModel* model;
  int evals{0};
  double best_f{INFINITY};
  std::vector<double> best_u;
  std::string error;  // a failed model run (e.g. an unreachable direction) stops the start
  nlopt_opt opt{nullptr};
};

double objective_at(StartState& s, const std::vector<double>& u) {
  std::vector<double> x;
  for (size_t i = 0; i < u.size(); ++i) x.push_back(from_unit((*s.ranges)[i], std::clamp(u[i], 0.0, 1.0)));
  const std::vector<double> peaks = (*s.model)(apply_unknowns(*s.cfg, *s.free, x), *s.rows);
  double f = 0;
  for (size_t i = 0; i < peaks.size(); ++i) {
    const double e = std::log(peaks[i] / (*s.paper)[i]);
    f += e * e;
  }
  if (!std::isfinite(f)) f = 1e6;  // a run without contact: worse than any finite misfit
  ++s.evals;
  if (f < s.best_f) s.best_f = f, s.best_u = u;
  return f;
}

double nlopt_objective(unsigned n, const double* u, double* grad, void* data) {
  (void)grad;  // derivative-free algorithm
  auto* s = static_cast<StartState*>(data);
  try {
    return objective_at(*s, std::vector<double>(u, u + n));
  } catch (const std::exception& e) {
    // no exception may cross NLopt's C frames: stop the search, rethrow after it returned
    s->error = e.what();
    nlopt_force_stop(s->opt);
    return HUGE_VAL;
  }
}

}  // namespace

double FitResult::max_abs_held_out_error() const {
  double m = 0;
  for (size_t i = 0; i < rows.size(); ++i)
    if (!fitted_row[i]) {
      // std::max drops a NaN: a row without a finite error makes the whole error unknown
      if (!std::isfinite(rel_error[i])) return std::numeric_limits<double>::quiet_NaN();
      m = std::max(m, std::fabs(rel_error[i]));
    }
  return m;
}
double FitResult::max_abs_ratio_error() const {
  double m = 0;
  for (size_t i = 0; i < ratio.size(); ++i) {
    const double e = ratio[i] - ratio_paper[i];
    if (!std::isfinite(e)) return std::numeric_limits<double>::quiet_NaN();  // see max_abs_held_out_error
    m = std::max(m, std::fabs(e));
  }
  return m;
}
bool FitResult::any_at_bound() const { return std::count(at_bound.begin(), at_bound.end(), true) > 0; }
bool FitResult::reproduces() const {
  // a NaN error compares false: never "reproduces"
  return plausible() && !held_out_rows.empty() && max_abs_held_out_error() <= kHeldOutTolerance &&
         max_abs_ratio_error() <= kRatioTolerance;
}

namespace {

void check_fit_options(const FitOptions& o) {
  if (o.starts < 1) throw InputError("--starts: expected >= 1, got " + std::to_string(o.starts));
  if (o.max_evals_per_start < 1) throw InputError("--max-evals: expected >= 1, got " + std::to_string(o.max_evals_per_start));
  if (o.threads < 1) throw InputError("--threads: expected >= 1, got " + std::to_string(o.threads));
}

// the documented range of each free parameter (continuous ones only, each named once)
std::vector<UnknownRange> free_ranges(const ExperimentConfig& cfg, const std::vector<std::string>& free) {
  std::vector<UnknownRange> ranges;
  for (const auto& p : free) {
    if (find_unknown(p).boolean) throw InputError("--free: '" + p + "' is a switch; only continuous parameters can be fitted");
    if (std::count(free.begin(), free.end(), p) > 1) throw InputError("--free: '" + p + "' named twice");
    ranges.push_back(unknown_range(cfg, p));
  }
  return ranges;
}

// the names of the fit rows, each a paper row named once; a fit of anything needs a row
std::set<std::string> fit_row_names(const ExperimentConfig& cfg, const std::vector<std::string>& free,
                                    const std::vector<RowSpec>& fit_rows) {
  std::set<std::string> fit_names;
  for (const auto& r : fit_rows) {
    paper_row(cfg, r);
    if (!fit_names.insert(r.name()).second) throw InputError("--fit: row " + r.name() + " named twice");
  }
  if (!free.empty() && fit_rows.empty()) throw InputError("--fit: a fit needs at least one row");
  return fit_names;
}

// every paper row of the fit, marked fitted or held out
void split_rows(FitResult* f, const ExperimentConfig& cfg, const std::vector<RowSpec>& fit_rows,
                const std::set<std::string>& fit_names) {
  f->fit_rows = fit_rows;
  f->rows = all_paper_rows(cfg);
  for (const auto& r : f->rows) {
    f->fitted_row.push_back(fit_names.count(r.name()) > 0);
    if (!f->fitted_row.back()) f->held_out_rows.push_back(r);
  }
}

// the starts in the unit cube: the file's values, then seeded uniform points
std::vector<std::vector<double>> start_points(const ExperimentConfig& cfg, const std::vector<std::string>& free,
                                              const std::vector<UnknownRange>& ranges, const FitOptions& o) {
  const size_t k = free.size();
  std::vector<std::vector<double>> starts;
  std::vector<double> u0;
  for (size_t i = 0; i < k; ++i) u0.push_back(std::clamp(to_unit(ranges[i], unknown_nominal(cfg, free[i])), 0.0, 1.0));
  starts.push_back(u0);
  std::uint64_t s = o.seed * 0xD1B54A32D192ED03ull + 7;
  for (int i = 1; i < o.starts; ++i) {
    std::vector<double> u;
    for (size_t j = 0; j < k; ++j) u.push_back(uniform01(&s));
    starts.push_back(u);
  }
  return starts;
}

// one search from a start: Brent's minimiser in one dimension (brent.h; NLopt has no
// bounded 1-D method), Nelder-Mead (NLopt) in more; returns the best objective it found
double search_from(StartState& st, std::vector<double> u, const FitOptions& o, const std::string& set_name) {
  const size_t k = u.size();
  if (k == 1) {
    // Brent never evaluates the interval's ends: a start on an end moves just inside
    const double x0 = std::clamp(u[0], 0.5 * kAtBoundUnit, 1.0 - 0.5 * kAtBoundUnit);
    try {
      brent_minimise([&](double x) { return objective_at(st, {x}); }, 0.0, 1.0, x0, o.xtol_unit, o.max_evals_per_start);
      // it converged next to an end (the objective falls towards it): the end itself, if better
      if (st.best_u[0] < kAtBoundUnit) objective_at(st, {0.0});
      if (st.best_u[0] > 1.0 - kAtBoundUnit) objective_at(st, {1.0});
    } catch (const std::exception& e) {
      throw InputError("fit of " + set_name + ": a model run failed: " + e.what());
    }
    return st.best_f;
  }
  nlopt_opt opt = nlopt_create(NLOPT_LN_NELDERMEAD, static_cast<unsigned>(k));
  MRMS_CHECK(opt != nullptr, "nlopt_create");
  st.opt = opt;
  std::vector<double> lo(k, 0.0), hi(k, 1.0);
  nlopt_set_lower_bounds(opt, lo.data());
  nlopt_set_upper_bounds(opt, hi.data());
  nlopt_set_min_objective(opt, nlopt_objective, &st);
  nlopt_set_maxeval(opt, o.max_evals_per_start);
  nlopt_set_xtol_abs1(opt, o.xtol_unit);
  // first simplex: a fifth of each range, so one start explores its neighbourhood
  nlopt_set_initial_step1(opt, 0.2);
  double fmin = 0;
  nlopt_optimize(opt, u.data(), &fmin);
  nlopt_destroy(opt);
  if (!st.error.empty()) throw InputError("fit of " + set_name + ": a model run failed: " + st.error);
  return st.best_f;
}

// the multi-start search (starts in parallel): sets f's objective, evaluation count and
// the fitted values, unit coordinates and at-bound flags
void search_free(FitResult* f, const ExperimentConfig& cfg, const std::vector<UnknownRange>& ranges,
                 const std::vector<RowSpec>& fit_rows, const std::vector<double>& paper_fit, const PeakModel& model,
                 const FitOptions& o) {
  const std::vector<std::string>& free = f->free;
  const size_t k = free.size();
  const std::vector<std::vector<double>> starts = start_points(cfg, free, ranges, o);
  std::vector<StartState> states(starts.size());
  std::vector<double> results(starts.size());
  parallel_for(static_cast<int>(starts.size()), o.threads, [&](int i, int) {
    StartState& st = states[static_cast<size_t>(i)];
    st = StartState{&cfg, &free, &ranges, &fit_rows, &paper_fit, &model, 0, INFINITY, {}, {}, nullptr};
    results[static_cast<size_t>(i)] = search_from(st, starts[static_cast<size_t>(i)], o, f->set_name);
  });
  std::vector<double> best_u;
  double best = INFINITY;
  for (size_t i = 0; i < states.size(); ++i) {
    f->evaluations += states[i].evals;
    if (results[i] < best) best = results[i], best_u = states[i].best_u;
  }
  MRMS_CHECK(!best_u.empty(), "every start evaluates its first point");
  f->objective = best;
  for (size_t i = 0; i < k; ++i) {
    f->unit.push_back(std::clamp(best_u[i], 0.0, 1.0));
    f->values.push_back(from_unit(ranges[i], f->unit.back()));
    f->at_bound.push_back(f->unit.back() < kAtBoundUnit || f->unit.back() > 1.0 - kAtBoundUnit);
  }
}

// the evaluation at the fitted values: fit rows and held-out rows in separate calls, the
// held-out ones once; sets every row's peak, paper force and relative error
void evaluate_rows(FitResult* f, const ExperimentConfig& cfg, const std::vector<RowSpec>& fit_rows, const PeakModel& model) {
  const ExperimentConfig c = fitted_config(cfg, *f);
  std::vector<double> fit_peaks = fit_rows.empty() ? std::vector<double>{} : model(c, fit_rows);
  std::vector<double> held_peaks = f->held_out_rows.empty() ? std::vector<double>{} : model(c, f->held_out_rows);
  size_t a = 0, b = 0;
  for (size_t i = 0; i < f->rows.size(); ++i) {
    double peak = 0;
    if (f->fitted_row[i]) {
      for (size_t j = 0; j < fit_rows.size(); ++j)
        if (fit_rows[j].name() == f->rows[i].name()) peak = fit_peaks[j];
      ++a;
    } else {
      peak = held_peaks[b++];
    }
    f->peak_N.push_back(peak);
    f->paper_N.push_back(paper_row(cfg, f->rows[i]).force_N);
    f->rel_error.push_back((peak - f->paper_N.back()) / f->paper_N.back());
  }
  MRMS_CHECK(a == fit_rows.size() && b == f->held_out_rows.size(), "every row evaluated once");
}

// the objective of the prior (nothing searched): the misfit of its fit rows
double prior_objective(const FitResult& f) {
  double objective = 0;
  for (size_t i = 0; i < f.rows.size(); ++i)
    if (f.fitted_row[i]) objective += std::pow(std::log(f.peak_N[i] / f.paper_N[i]), 2);
  return objective;
}

}  // namespace

FitResult fit_unknowns(const ExperimentConfig& cfg, const std::string& set_name, const std::vector<std::string>& free,
                       const std::vector<RowSpec>& fit_rows, const PeakModel& model, const FitOptions& o) {
  check_fit_options(o);
  const auto t0 = std::chrono::steady_clock::now();
  FitResult f;
  f.set_name = set_name;
  f.free = free;
  const std::vector<UnknownRange> ranges = free_ranges(cfg, free);
  split_rows(&f, cfg, fit_rows, fit_row_names(cfg, free, fit_rows));
  std::vector<double> paper_fit;
  for (const auto& r : fit_rows) paper_fit.push_back(paper_row(cfg, r).force_N);
  if (!free.empty()) search_free(&f, cfg, ranges, fit_rows, paper_fit, model, o);
  evaluate_rows(&f, cfg, fit_rows, model);
  if (free.empty()) f.objective = prior_objective(f);
  f.ratio_scenarios = ratio_scenarios(cfg);
  f.ratio = high_low_ratios(cfg, f.peak_N);
  f.ratio_paper = paper_ratios(cfg);
  f.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return f;
}

std::vector<FitResult> fit_parameter_sets(const ExperimentConfig& cfg, const std::vector<ParameterSet>& sets,
                                          const std::vector<std::vector<RowSpec>>& row_sets, const PeakModel& model,
                                          const FitOptions& o, const FitProgress& progress) {
  std::vector<FitResult> fits;
  fits.push_back(fit_unknowns(cfg, "prior", {}, {}, model, o));
  for (const auto& [name, params] : sets)
    for (const auto& rows : row_sets) {
      fits.push_back(fit_unknowns(cfg, name, params, rows, model, o));
      if (progress) progress(name, rows.size(), fits.back());
    }
  return fits;
}

ExperimentConfig with_synthetic_rows(const ExperimentConfig& cfg, const std::vector<std::string>& names,
                                     const std::vector<double>& values, const PeakModel& model) {
  ExperimentConfig c = cfg;
  const ExperimentConfig truth = apply_unknowns(cfg, names, values);
  const std::vector<double> peaks = model(truth, all_paper_rows(cfg));
  for (size_t i = 0; i < c.paper.size(); ++i) {
    // a synthetic row without a finite positive force cannot be fitted nor compared
    if (!(std::isfinite(peaks[i]) && peaks[i] > 0.0))
      throw InputError("--synthetic: the model gives no finite peak force for row " + c.paper[i].scenario + ":" +
                       c.paper[i].configuration + " (got " + significant(peaks[i], 9) + "); choose other values");
    c.paper[i].force_N = peaks[i];
  }
  return c;
}

std::vector<std::vector<RowSpec>> leave_one_out_row_sets(const ExperimentConfig& cfg) {
  const auto rows = all_paper_rows(cfg);
  std::vector<std::vector<RowSpec>> out;
  for (size_t i = 0; i < rows.size(); ++i) {
    std::vector<RowSpec> s;
    for (size_t j = 0; j < rows.size(); ++j)
      if (j != i) s.push_back(rows[j]);
    out.push_back(s);
  }
  return out;
}

ExperimentConfig fitted_config(const ExperimentConfig& cfg, const FitResult& f) {
  return apply_unknowns(cfg, f.free, f.values);
}

namespace {
std::string join_rows(const std::vector<RowSpec>& r, const char* sep) {
  std::string s;
  for (const auto& x : r) s += (s.empty() ? "" : sep) + x.name();
  return s.empty() ? "-" : s;
}
std::string values_text(const FitResult& f, const char* sep) {
  if (f.free.empty()) return "-";
  std::string s;
  for (size_t i = 0; i < f.free.size(); ++i)
    s += (i ? sep : "") + f.free[i] + "=" + significant(f.values[i], 4) + (f.at_bound[i] ? " (AT BOUND)" : "");
  return s;
}
}  // namespace

std::string candidates_csv(const std::vector<FitResult>& fits) {
  std::ostringstream o;
  o << "set,free,fit_rows,values,at_bound,objective,evaluations,wall_s";
  if (!fits.empty()) {
    for (const auto& r : fits[0].rows) o << ",sim_" << r.name() << "_N,rel_error_" << r.name() << ",held_out_" << r.name();
    for (const auto& sc : fits[0].ratio_scenarios) o << ",ratio_" << sc << ",ratio_paper_" << sc;
  }
  o << ",max_abs_held_out_error,max_abs_ratio_error,plausible,reproduces\n";
  for (const auto& f : fits) {
    std::string fr;
    for (const auto& p : f.free) fr += (fr.empty() ? "" : ";") + p;
    o << f.set_name << "," << (fr.empty() ? "-" : fr) << "," << join_rows(f.fit_rows, ";") << "," << values_text(f, ";")
      << "," << (f.any_at_bound() ? "true" : "false") << "," << significant(f.objective, 9) << "," << f.evaluations << ","
      << significant(f.wall_s, 4);
    for (size_t i = 0; i < f.rows.size(); ++i)
      o << "," << significant(f.peak_N[i], 9) << "," << significant(f.rel_error[i], 9) << "," << (f.fitted_row[i] ? "false" : "true");
    for (size_t i = 0; i < f.ratio.size(); ++i) o << "," << significant(f.ratio[i], 9) << "," << significant(f.ratio_paper[i], 9);
    o << "," << significant(f.max_abs_held_out_error(), 9) << "," << significant(f.max_abs_ratio_error(), 9) << ","
      << (f.plausible() ? "true" : "false") << "," << (f.reproduces() ? "true" : "false") << "\n";
  }
  return o.str();
}

std::string candidates_json(const std::vector<FitResult>& fits, const ExperimentConfig& cfg, const FitOptions& o) {
  using nlohmann::json;
  json j;
  j["experiment"] = cfg.source.substr(cfg.source.find_last_of('/') + 1);
  j["optimiser"] = {{"method", "multi-start Nelder-Mead (NLopt LN_NELDERMEAD) in the unit cube of the documented ranges"},
                    {"starts", o.starts},
                    {"max_evals_per_start", o.max_evals_per_start},
                    {"xtol_unit", o.xtol_unit},
                    {"seed", o.seed},
                    {"objective", "sum over fit rows of log(F_sim_300Hz / F_paper)^2"}};
  j["criteria"] = {{"held_out_rel_error_max", kHeldOutTolerance},
                   {"ratio_abs_error_max", kRatioTolerance},
                   {"at_bound_unit", kAtBoundUnit}};
  json list = json::array();
  for (const auto& f : fits) {
    json rows = json::array();
    for (size_t i = 0; i < f.rows.size(); ++i)
      rows.push_back({{"row", f.rows[i].name()}, {"held_out", !f.fitted_row[i]}, {"paper_N", f.paper_N[i]},
                      {"sim_300hz_N", f.peak_N[i]}, {"rel_error", f.rel_error[i]}});
    json params = json::array();
    for (size_t i = 0; i < f.free.size(); ++i) {
      const UnknownRange& r = unknown_range(cfg, f.free[i]);
      params.push_back({{"parameter", f.free[i]}, {"value", f.values[i]}, {"unit", f.unit[i]}, {"low", r.low},
                        {"high", r.high}, {"at_bound", static_cast<bool>(f.at_bound[i])}, {"nominal", unknown_nominal(cfg, f.free[i])}});
    }
    json ratios = json::array();
    for (size_t i = 0; i < f.ratio.size(); ++i)
      ratios.push_back({{"scenario", f.ratio_scenarios[i]}, {"sim_300hz", f.ratio[i]}, {"paper", f.ratio_paper[i]}});
    std::vector<std::string> fit_rows, held;
    for (const auto& r : f.fit_rows) fit_rows.push_back(r.name());
    for (const auto& r : f.held_out_rows) held.push_back(r.name());
    list.push_back({{"set", f.set_name}, {"fit_rows", fit_rows}, {"held_out_rows", held}, {"parameters", params},
                    {"objective", f.objective}, {"evaluations", f.evaluations}, {"wall_s", f.wall_s}, {"rows", rows},
                    {"ratios_qmax_over_qmin", ratios}, {"max_abs_held_out_error", f.max_abs_held_out_error()},
                    {"max_abs_ratio_error", f.max_abs_ratio_error()}, {"plausible", f.plausible()},
                    {"reproduces", f.reproduces()}});
  }
  j["candidates"] = list;
  j["verdict"] = candidates_verdict(fits);
  return j.dump(2) + "\n";
}

std::string candidates_md(const std::vector<FitResult>& fits, const ExperimentConfig& cfg) {
  (void)cfg;
  std::ostringstream o;
  o << "| set | fitted on | fitted values | held-out errors | ratios (paper";
  if (!fits.empty())
    for (size_t i = 0; i < fits[0].ratio_paper.size(); ++i) o << (i ? " / " : " ") << significant(fits[0].ratio_paper[i], 3);
  o << ") | plausible | reproduces |\n|---|---|---|---|---|---|---|\n";
  for (const auto& f : fits) {
    std::string held;
    for (size_t i = 0; i < f.rows.size(); ++i)
      if (!f.fitted_row[i]) held += (held.empty() ? "" : ", ") + f.rows[i].name() + " " + signed_percent(f.rel_error[i]);
    std::string ratios;
    for (size_t i = 0; i < f.ratio.size(); ++i) ratios += (i ? " / " : "") + significant(f.ratio[i], 3);
    o << "| " << f.set_name << " | " << join_rows(f.fit_rows, ", ") << " | " << values_text(f, ", ") << " | "
      << (held.empty() ? "- (nothing held out)" : held) << " | " << ratios << " | " << (f.plausible() ? "yes" : "no (at a bound)")
      << " | " << (f.reproduces() ? "**yes**" : "no") << " |\n";
  }
  o << "\n" << candidates_verdict(fits) << "\n";
  return o.str();
}

std::string candidates_verdict(const std::vector<FitResult>& fits) {
  std::string ok;
  for (const auto& f : fits)
    if (f.reproduces()) ok += (ok.empty() ? "" : "; ") + f.set_name + " fitted on " + join_rows(f.fit_rows, ", ");
  char crit[160];
  std::snprintf(crit, sizeof crit, "every held-out row within %.0f %% and both ratios within %.2f, values inside their ranges",
                100 * kHeldOutTolerance, kRatioTolerance);
  if (ok.empty()) return std::string("Verdict: no plausible set fits (") + crit + ").";
  return std::string("Verdict: reproduces (") + crit + "): " + ok + ".";
}

}  // namespace mrms::studies
