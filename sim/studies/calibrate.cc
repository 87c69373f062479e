#include "sim/studies/calibrate.h"

#include <sstream>

#include "src/common/errors.h"

namespace mrms::studies {

using namespace collide;  // the rig, replay and Table I this runs

CalibrationResult calibrate(const ExperimentConfig& cfg, const std::vector<RowSpec>& fit_rows, const FitOptions& options) {
  if (cfg.cover.free.empty()) throw InputError("rig.cover.free is empty: no cover parameter is declared free to fit");
  std::vector<std::string> names;  // the unknowns' names of the free cover parameters
  for (const auto& p : cfg.cover.free) names.push_back("cover." + p);
  const FitResult f = fit_unknowns(cfg, "cover", names, fit_rows, replay_peak_model(), options);
  CalibrationResult out;
  out.free = cfg.cover.free;
  out.values = f.values;
  out.at_bound = f.at_bound;
  out.fit_rows = f.fit_rows;
  out.held_out_rows = f.held_out_rows;
  out.evaluations = f.evaluations;
  out.fitted = fitted_config(cfg, f);
  out.fitted.cover.fitted_on.clear();
  for (const auto& r : fit_rows) out.fitted.cover.fitted_on.push_back(r.name());
  const Robot robot(out.fitted.robot);
  const RunOptions o;
  out.fit_table = run_table1(out.fitted, robot, out.fit_rows, o);
  if (!out.held_out_rows.empty()) out.held_out_table = run_table1(out.fitted, robot, out.held_out_rows, o);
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
