#include "sim/studies/peak_model.h"

#include <cmath>

#include "sim/collide/posture_pair.h"
#include "sim/collide/replay.h"
#include "src/common/errors.h"

namespace mrms::studies {

using namespace collide;  // the rig, replay and Table I this runs

PeakModel replay_peak_model() {
  return [](const ExperimentConfig& cfg, const std::vector<RowSpec>& rows) {
    const Robot robot(cfg.robot);
    ReplayOptions ro;
    ro.log_series = ro.log_states = false;
    std::vector<double> peaks;
    for (const auto& r : rows) {
      ReplayResult rr;
      try {
        rr = run_replay(cfg, robot, cfg.postures.at(r.configuration), cfg.scenario_velocity_mps.at(r.scenario), ro);
      } catch (const InputError&) {
        // a combination of values inside their ranges that the replay refuses (e.g. a
        // joint mode the timestep cannot resolve): no peak, like a run without contact
        peaks.push_back(NAN);
        continue;
      }
      // a replay that did not strike as the experiment says has no peak
      peaks.push_back(strike_outcome(rr).struck ? rr.peak_sensor_300hz_N : NAN);
    }
    return peaks;
  };
}

std::vector<RowSpec> all_paper_rows(const ExperimentConfig& cfg) {
  std::vector<RowSpec> rows;
  for (const auto& p : cfg.paper) rows.push_back({p.scenario, p.configuration});
  return rows;
}

std::vector<std::string> ratio_scenarios(const ExperimentConfig& cfg) {
  std::vector<std::string> out;
  for (const auto& p : posture_pairs(cfg)) out.push_back(p.scenario);
  return out;
}

std::vector<double> high_low_ratios(const ExperimentConfig& cfg, const std::vector<PosturePair>& pairs,
                                    const std::vector<double>& f) {
  MRMS_CHECK(f.size() == cfg.paper.size(), "one force per paper row");
  std::vector<double> out;
  for (const auto& pair : pairs) {
    double lo = 0, hi = 0;
    for (size_t i = 0; i < cfg.paper.size(); ++i) {
      if (cfg.paper[i].scenario != pair.scenario) continue;
      if (cfg.paper[i].configuration == pair.low) lo = f[i];
      if (cfg.paper[i].configuration == pair.high) hi = f[i];
    }
    out.push_back(hi / lo);
  }
  return out;
}

std::vector<double> high_low_ratios(const ExperimentConfig& cfg, const std::vector<double>& peaks_all_rows) {
  return high_low_ratios(cfg, posture_pairs(cfg), peaks_all_rows);
}

std::vector<double> paper_ratios(const ExperimentConfig& cfg) {
  std::vector<double> f;
  for (const auto& p : cfg.paper) f.push_back(p.force_N);
  return high_low_ratios(cfg, f);
}

}  // namespace mrms::studies
