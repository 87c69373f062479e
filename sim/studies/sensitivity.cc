#include "sim/studies/sensitivity.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <numeric>
#include <sstream>

#include "sim/collide/posture_pair.h"
#include "sim/studies/unknowns.h"
#include "src/common/errors.h"
#include "src/common/parallel_for.h"
#include "src/common/splitmix.h"

#include "src/common/number_format.h"

namespace mrms::studies {

using namespace collide;  // the rig, replay and Table I this runs

namespace {

int below(std::uint64_t* s, int n) { return static_cast<int>(splitmix(s) % static_cast<std::uint64_t>(n)); }


double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

std::vector<std::vector<double>> morris_design(int k, int r, int levels, std::uint64_t seed) {
  MRMS_CHECK(k >= 1 && r >= 1 && levels >= 2 && levels % 2 == 0, "validated by run_sensitivity");
  const double delta = levels / (2.0 * (levels - 1));
  std::uint64_t s = seed * 0x9E3779B97F4A7C15ull + 12345;
  std::vector<std::vector<double>> pts;
  for (int t = 0; t < r; ++t) {
    std::vector<double> x(static_cast<size_t>(k));
    for (auto& v : x) v = static_cast<double>(below(&s, levels)) / (levels - 1);
    std::vector<int> order(static_cast<size_t>(k));
    std::iota(order.begin(), order.end(), 0);
    for (int i = k - 1; i > 0; --i) std::swap(order[static_cast<size_t>(i)], order[static_cast<size_t>(below(&s, i + 1))]);
    pts.push_back(x);
    // the lower half of the grid steps up, the upper half down: every point stays on the grid
    for (int j : order) {
      double& v = x[static_cast<size_t>(j)];
      v = v < 0.5 ? v + delta : v - delta;
      pts.push_back(x);
    }
  }
  return pts;
}

namespace {

void check_options(const ExperimentConfig& cfg, const SensitivityOptions& o) {
  if (cfg.unknowns.ranges.empty())
    throw InputError(cfg.source + ": no `unknowns` section: the sensitivity study needs documented ranges");
  if (o.morris_trajectories < 1)
    throw InputError("--trajectories: expected a count >= 1, got " + std::to_string(o.morris_trajectories));
  if (o.morris_levels < 2 || o.morris_levels % 2)
    throw InputError("--levels: expected an even count >= 2, got " + std::to_string(o.morris_levels));
  if (o.threads < 1) throw InputError("--threads: expected >= 1, got " + std::to_string(o.threads));
}

// The unknowns studied: all of the registry, or those named (each documented, once)
std::vector<std::string> studied_params(const ExperimentConfig& cfg, const SensitivityOptions& o) {
  std::vector<std::string> params;
  if (o.params.empty()) {
    for (const auto& p : unknown_registry()) params.push_back(p.name);
  } else {
    for (const auto& p : o.params) {
      unknown_range(cfg, p);
      if (std::count(params.begin(), params.end(), p)) throw InputError("--params: '" + p + "' named twice");
      params.push_back(p);
    }
  }
  return params;
}

// The study's outputs (every paper row's peak, then the ratios) and what tracks their span
struct Study {
  const ExperimentConfig& cfg;
  const PeakModel& model;
  std::vector<RowSpec> rows;
  std::vector<UnknownRange> ranges;  // of res.params, in order
  SensitivityResult& res;
  std::vector<PosturePair> pairs;    // the ratios' postures, found once for every run

  std::vector<double> outputs(const ExperimentConfig& c) const {
    std::vector<double> y = model(c, rows);
    MRMS_CHECK(y.size() == rows.size(), "the model returns one peak per row");
    for (double r : high_low_ratios(cfg, pairs, y)) y.push_back(r);
    return y;
  }
  void track(const std::vector<double>& y) {
    for (size_t j = 0; j < res.outputs.size(); ++j)
      if (std::isfinite(y[j]) && y[j] > 0) res.y_min[j] = std::min(res.y_min[j], y[j]), res.y_max[j] = std::max(res.y_max[j], y[j]);
    ++res.runs;
    if (std::count_if(y.begin(), y.end(), [](double v) { return !std::isfinite(v); })) ++res.runs_without_contact;
  }
};

// One at a time: every unknown at the low and the high end of its range
void run_oat(Study& st, int threads) {
  SensitivityResult& res = st.res;
  const size_t k = res.params.size();
  const auto t0 = std::chrono::steady_clock::now();
  std::vector<std::vector<double>> ys(2 * k);
  parallel_for(static_cast<int>(2 * k), threads, [&](int i, int) {
    const size_t p = static_cast<size_t>(i / 2);
    ys[static_cast<size_t>(i)] =
        st.outputs(apply_unknowns(st.cfg, {res.params[p]}, {i % 2 ? st.ranges[p].high : st.ranges[p].low}));
  });
  for (size_t p = 0; p < k; ++p) {
    OatEntry e;
    e.param = res.params[p];
    e.nominal = unknown_nominal(st.cfg, e.param);
    e.low = st.ranges[p].low;
    e.high = st.ranges[p].high;
    e.y_low = ys[2 * p];
    e.y_high = ys[2 * p + 1];
    st.track(e.y_low);
    st.track(e.y_high);
    res.oat.push_back(e);
  }
  res.oat_wall_s = seconds_since(t0);
}

// Elementary effects ee[p][j] of unknown p on output j: consecutive points of a trajectory
// differ in one coordinate
std::vector<std::vector<std::vector<double>>> elementary_effects(const std::vector<std::vector<double>>& pts,
                                                                 const std::vector<std::vector<double>>& ys,
                                                                 const std::vector<UnknownRange>& ranges, int trajectories,
                                                                 size_t n_out) {
  const size_t k = ranges.size();
  std::vector<std::vector<std::vector<double>>> ee(k, std::vector<std::vector<double>>(n_out));
  for (int t = 0; t < trajectories; ++t) {
    for (size_t s = 0; s < k; ++s) {
      const size_t a = static_cast<size_t>(t) * (k + 1) + s, b = a + 1;
      size_t p = k;
      for (size_t q = 0; q < k; ++q)
        if (pts[a][q] != pts[b][q]) p = q;
      MRMS_CHECK(p < k, "a Morris step changes one coordinate");
      const double du = pts[b][p] - pts[a][p];
      const bool sw = ranges[p].scale == "boolean";
      for (size_t j = 0; j < n_out; ++j) {
        const double dy = ys[b][j] - ys[a][j];
        // per full range; a switch's effect is the switch itself (false -> true)
        ee[p][j].push_back(sw ? (du > 0 ? dy : -dy) : dy / du);
      }
    }
  }
  return ee;
}

// mu, mu* and sigma of one unknown's effects on every output; effects across a run without
// contact (no peak) are left out
MorrisEntry morris_statistics(const std::string& param, const std::vector<std::vector<double>>& effects) {
  MorrisEntry m;
  m.param = param;
  for (const auto& all : effects) {
    std::vector<double> e;
    for (double v : all)
      if (std::isfinite(v)) e.push_back(v);
    if (e.empty()) e.push_back(NAN);
    double mu = 0, mu_star = 0;
    for (double v : e) mu += v, mu_star += std::fabs(v);
    mu /= e.size();
    mu_star /= e.size();
    double var = 0;
    for (double v : e) var += (v - mu) * (v - mu);
    m.mu.push_back(mu);
    m.mu_star.push_back(mu_star);
    m.sigma.push_back(e.size() > 1 ? std::sqrt(var / (e.size() - 1)) : 0.0);
  }
  return m;
}

// Morris screening: the design's runs, then the statistics of their elementary effects
void run_morris(Study& st, const SensitivityOptions& o) {
  SensitivityResult& res = st.res;
  const size_t k = res.params.size();
  const auto t0 = std::chrono::steady_clock::now();
  res.morris_trajectories = o.morris_trajectories;
  res.morris_levels = o.morris_levels;
  const auto pts = morris_design(static_cast<int>(k), o.morris_trajectories, o.morris_levels, o.seed);
  auto values_at = [&](size_t i) {
    std::vector<double> v;
    for (size_t p = 0; p < k; ++p) v.push_back(from_unit(st.ranges[p], pts[i][p]));
    return v;
  };
  std::vector<std::vector<double>> ys(pts.size());
  parallel_for(static_cast<int>(pts.size()), o.threads, [&](int i, int) {
    ys[static_cast<size_t>(i)] = st.outputs(apply_unknowns(st.cfg, res.params, values_at(static_cast<size_t>(i))));
  });
  for (size_t i = 0; i < ys.size(); ++i) {
    st.track(ys[i]);
    res.morris_runs.push_back({values_at(i), ys[i]});
  }
  const auto ee = elementary_effects(pts, ys, st.ranges, o.morris_trajectories, res.outputs.size());
  for (size_t p = 0; p < k; ++p) res.morris.push_back(morris_statistics(res.params[p], ee[p]));
  res.morris_wall_s = seconds_since(t0);
}

}  // namespace

SensitivityResult run_sensitivity(const ExperimentConfig& cfg, const PeakModel& model, const SensitivityOptions& o) {
  check_options(cfg, o);
  SensitivityResult res;
  res.seed = o.seed;
  res.params = studied_params(cfg, o);
  Study st{cfg, model, all_paper_rows(cfg), {}, res, posture_pairs(cfg)};
  for (const auto& r : st.rows) res.outputs.push_back(r.name());
  for (const auto& p : st.pairs) res.outputs.push_back("ratio " + p.scenario);
  res.ratio_label = ratio_label(st.pairs);
  for (const auto& p : cfg.paper) res.y_paper.push_back(p.force_N);
  for (double r : paper_ratios(cfg)) res.y_paper.push_back(r);
  for (const auto& p : res.params) st.ranges.push_back(unknown_range(cfg, p));
  res.y_min.assign(res.outputs.size(), INFINITY);
  res.y_max.assign(res.outputs.size(), -INFINITY);
  res.y_nominal = st.outputs(cfg);
  st.track(res.y_nominal);
  if (o.oat) run_oat(st, o.threads);
  if (o.morris) run_morris(st, o);
  return res;
}

std::string sensitivity_oat_csv(const SensitivityResult& s) {
  std::ostringstream o;
  o << "parameter,nominal,low,high,output,y_nominal,y_low,y_high,span\n";
  for (const auto& e : s.oat)
    for (size_t j = 0; j < s.outputs.size(); ++j)
      o << e.param << "," << significant(e.nominal, 9) << "," << significant(e.low, 9) << "," << significant(e.high, 9) << "," << s.outputs[j] << ","
        << significant(s.y_nominal[j], 9) << "," << significant(e.y_low[j], 9) << "," << significant(e.y_high[j], 9) << "," << significant(std::fabs(e.y_high[j] - e.y_low[j]), 9)
        << "\n";
  return o.str();
}

std::string sensitivity_runs_csv(const SensitivityResult& s) {
  std::ostringstream o;
  o << "run";
  for (const auto& p : s.params) o << "," << p;
  for (const auto& y : s.outputs) o << "," << y;
  o << "\n";
  for (size_t i = 0; i < s.morris_runs.size(); ++i) {
    o << i;
    for (double v : s.morris_runs[i].values) o << "," << significant(v, 9);
    for (double y : s.morris_runs[i].y) o << "," << significant(y, 9);
    o << "\n";
  }
  return o.str();
}

std::string sensitivity_morris_csv(const SensitivityResult& s) {
  std::ostringstream o;
  o << "parameter,output,mu,mu_star,sigma\n";
  for (const auto& m : s.morris)
    for (size_t j = 0; j < s.outputs.size(); ++j)
      o << m.param << "," << s.outputs[j] << "," << significant(m.mu[j], 9) << "," << significant(m.mu_star[j], 9) << "," << significant(m.sigma[j], 9) << "\n";
  return o.str();
}

std::string sensitivity_json(const SensitivityResult& s, const ExperimentConfig& cfg) {
  using nlohmann::json;
  json j;
  j["experiment"] = cfg.source.substr(cfg.source.find_last_of('/') + 1);
  j["outputs"] = s.outputs;
  j["y_nominal"] = s.y_nominal;
  j["y_paper"] = s.y_paper;
  j["y_min_over_runs"] = s.y_min;
  j["y_max_over_runs"] = s.y_max;
  j["runs"] = s.runs;
  j["runs_without_contact"] = s.runs_without_contact;
  j["seed"] = s.seed;
  json ranges = json::array();
  for (const auto& p : s.params) {
    const UnknownRange& r = unknown_range(cfg, p);
    ranges.push_back({{"parameter", p}, {"low", r.low}, {"high", r.high}, {"scale", r.scale}, {"source", r.source},
                      {"nominal", unknown_nominal(cfg, p)}, {"sets", find_unknown(p).config_path}});
  }
  j["parameters"] = ranges;
  json oat = json::array();
  for (const auto& e : s.oat)
    oat.push_back({{"parameter", e.param}, {"nominal", e.nominal}, {"low", e.low}, {"high", e.high}, {"y_low", e.y_low},
                   {"y_high", e.y_high}});
  j["one_at_a_time"] = oat;
  if (!s.morris.empty()) {
    json m = json::array();
    for (const auto& e : s.morris)
      m.push_back({{"parameter", e.param}, {"mu", e.mu}, {"mu_star", e.mu_star}, {"sigma", e.sigma}});
    j["morris"] = {{"trajectories", s.morris_trajectories},
                   {"levels", s.morris_levels},
                   {"delta", s.morris_levels / (2.0 * (s.morris_levels - 1))},
                   {"model_runs", s.morris_trajectories * (static_cast<int>(s.params.size()) + 1)},
                   {"units", "output units per full range (switches: effect of the switch)"},
                   {"effects", m}};
  }
  j["wall_time_s"] = {{"one_at_a_time", s.oat_wall_s}, {"morris", s.morris_wall_s}};
  return j.dump(2) + "\n";
}

namespace {
int digits(const std::string& output) { return output.rfind("ratio", 0) == 0 ? 3 : 1; }
}  // namespace

std::string sensitivity_md(const SensitivityResult& s) {
  std::ostringstream o;
  const size_t n = s.outputs.size();
  o << s.runs << " model runs, " << s.runs_without_contact
    << " of them with a row that did not strike as the experiment says (no contact, contact off the commanded speed "
       "or posture, other robot geometry touching the rig, an unstable simulation: collide::strike_outcome; no peak, "
       "left out of the effects).\n\n";
  o << "| output | paper | nominal | min over runs | max over runs |\n|---|---|---|---|---|\n";
  for (size_t j = 0; j < n; ++j) {
    const int d = digits(s.outputs[j]);
    o << "| " << s.outputs[j] << " | " << fixed(s.y_paper[j], d) << " | " << fixed(s.y_nominal[j], d) << " | "
      << fixed(s.y_min[j], d) << " | " << fixed(s.y_max[j], d) << " |\n";
  }
  if (!s.oat.empty()) {
    o << "\nOne at a time (output at the parameter's low / high end, others nominal):\n\n| parameter | range |";
    for (const auto& out : s.outputs) o << " " << out << " |";
    o << "\n|---|---|";
    for (size_t j = 0; j < n; ++j) o << "---|";
    o << "\n";
    for (const auto& e : s.oat) {
      o << "| " << e.param << " | " << significant(e.low, 9) << " .. " << significant(e.high, 9) << " |";
      for (size_t j = 0; j < n; ++j) {
        const int d = digits(s.outputs[j]);
        o << " " << fixed(e.y_low[j], d) << " / " << fixed(e.y_high[j], d) << " |";
      }
      o << "\n";
    }
  }
  if (!s.morris.empty()) {
    o << "\nMorris elementary effects, r = " << s.morris_trajectories << " trajectories, p = " << s.morris_levels
      << " levels, " << s.morris_trajectories * (s.params.size() + 1)
      << " model runs (each all rows); mu* (sigma) per full range, sorted by mu* of the last ratio:\n\n| parameter |";
    for (const auto& out : s.outputs) o << " " << out << " |";
    o << "\n|---|";
    for (size_t j = 0; j < n; ++j) o << "---|";
    o << "\n";
    std::vector<size_t> idx(s.morris.size());
    std::iota(idx.begin(), idx.end(), 0);
    std::stable_sort(idx.begin(), idx.end(),
                     [&](size_t a, size_t b) { return s.morris[a].mu_star[n - 1] > s.morris[b].mu_star[n - 1]; });
    for (size_t i : idx) {
      const auto& m = s.morris[i];
      o << "| " << m.param << " |";
      for (size_t j = 0; j < n; ++j) {
        const int d = digits(s.outputs[j]) + 1;
        o << " " << fixed(m.mu_star[j], d) << " (" << fixed(m.sigma[j], d) << ") |";
      }
      o << "\n";
    }
  }
  return o.str();
}

}  // namespace mrms::studies
