#include "sim/studies/calibrate.h"

#include <cmath>
#include <set>
#include <sstream>

#include "src/common/errors.h"

namespace mrms::studies {

using namespace collide;  // the rig, replay and Table I this runs

namespace {

double& param(ExperimentConfig& c, const std::string& name) {
  if (name == "modulus_scale") return c.cover.modulus_scale;
  MRMS_CHECK(name == "damping_s_per_m", "free parameters are validated by the loader");
  return c.cover.damping_s_per_m;
}

}  // namespace

CalibrationResult calibrate(const ExperimentConfig& cfg, const Robot& robot, const std::vector<RowSpec>& fit_rows) {
  if (cfg.cover.free.empty()) throw InputError("rig.cover.free is empty: no cover parameter is declared free to fit");
  std::set<std::string> names;
  for (const auto& r : fit_rows)
    if (!names.insert(r.name()).second) throw InputError("--fit: row " + r.name() + " named twice");
  CalibrationResult out;
  out.free = cfg.cover.free;
  out.fit_rows = fit_rows;
  for (const auto& p : cfg.paper) {
    const RowSpec r{p.scenario, p.configuration};
    if (!names.count(r.name())) out.held_out_rows.push_back(r);
  }
  ExperimentConfig c = cfg;
  ReplayOptions ro;
  ro.log_series = ro.log_states = false;
  auto objective = [&]() {
    double sum = 0.0;
    for (const auto& r : fit_rows) {
      const ReplayResult rr =
          run_replay(c, robot, c.postures.at(r.configuration), c.scenario_velocity_mps.at(r.scenario), ro);
      const double e = std::log(rr.peak_sensor_300hz_N / paper_row(c, r).force_N);
      sum += e * e;
    }
    ++out.evaluations;
    return sum;
  };
  const int rounds = out.free.size() > 1 ? 2 : 1;
  for (int round = 0; round < rounds; ++round) {
    for (const auto& name : out.free) {
      double& x = param(c, name);
      const double x0 = x > 0.0 ? x : 1.0;  // damping may be 0: search around 1 s/m then
      // the 300 Hz peak is not smooth in the parameter (the peak moves against the fixed
      // sample times), so scan 25 log-spaced values over [x0/20, 20 x0] first, then refine
      // by golden section within the neighbours of the best; 28 steps shrink that bracket
      // (0.5 log units) by 0.618^28 ~ 1e-6
      const double gr = 0.5 * (std::sqrt(5.0) - 1.0);
      const double lo = std::log(x0) - std::log(20.0), hi = std::log(x0) + std::log(20.0);
      constexpr int kScan = 25;
      double best = lo, f_best = 1e300;
      for (int i = 0; i < kScan; ++i) {
        const double lx = lo + (hi - lo) * i / (kScan - 1);
        x = std::exp(lx);
        const double f = objective();
        if (f < f_best) best = lx, f_best = f;
      }
      const double cell = (hi - lo) / (kScan - 1);
      double a = std::max(lo, best - cell), b = std::min(hi, best + cell);
      double x1 = b - gr * (b - a), x2 = a + gr * (b - a);
      x = std::exp(x1);
      double f1 = objective();
      x = std::exp(x2);
      double f2 = objective();
      for (int i = 0; i < 28; ++i) {
        if (f1 < f2) {
          b = x2, x2 = x1, f2 = f1, x1 = b - gr * (b - a);
          x = std::exp(x1);
          f1 = objective();
        } else {
          a = x1, x1 = x2, f1 = f2, x2 = a + gr * (b - a);
          x = std::exp(x2);
          f2 = objective();
        }
      }
      x = std::exp(0.5 * (a + b));
    }
  }
  for (const auto& name : out.free) out.values.push_back(param(c, name));
  c.cover.fitted_on.clear();
  for (const auto& r : fit_rows) c.cover.fitted_on.push_back(r.name());
  out.fitted = c;
  RunOptions o;
  out.fit_table = run_table1(c, robot, out.fit_rows, o);
  if (!out.held_out_rows.empty()) out.held_out_table = run_table1(c, robot, out.held_out_rows, o);
  return out;
}

std::string fitted_cover_yaml(const CalibrationResult& c) {
  std::ostringstream s;
  s.precision(8);
  const CoverConfig& v = c.fitted.cover;
  s << "  cover:\n    law: " << to_string(v.law) << "\n    shore_a: " << v.shore_a
    << "\n    hardness_relation: " << to_string(v.hardness_relation) << "\n    thickness_m: " << v.thickness_m
    << "\n    density_kg_m3: " << c.fitted.pendulum.cover_density_kg_m3
    << "\n    layer_correction: " << (v.layer_correction ? "true" : "false") << "\n    modulus_scale: " << v.modulus_scale
    << "\n    damping_s_per_m: " << v.damping_s_per_m << "\n    free: [";
  for (size_t i = 0; i < v.free.size(); ++i) s << (i ? ", " : "") << v.free[i];
  s << "]\n    fitted_on: [";
  for (size_t i = 0; i < v.fitted_on.size(); ++i) s << (i ? ", " : "") << "\"" << v.fitted_on[i] << "\"";
  s << "]\n";
  return s.str();
}

}  // namespace mrms::studies
