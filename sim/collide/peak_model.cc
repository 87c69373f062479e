#include "sim/collide/peak_model.h"

#include <cmath>
#include <exception>
#include <mutex>
#include <thread>

#include "sim/collide/posture_pair.h"
#include "sim/collide/replay.h"
#include "src/common/errors.h"

namespace mrms::collide {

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
      // no cover contact, or robot geoms touching the pendulum's arm, load or sensor body
      // (the hand reaches the pendulum elsewhere than at the plate), or an unstable simulation:
      // not the experiment
      const bool valid = rr.contact && rr.peak_sensor_300hz_N > 0.0 && rr.mujoco_contact_steps == 0 && rr.mujoco_instabilities == 0;
      peaks.push_back(valid ? rr.peak_sensor_300hz_N : NAN);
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

std::vector<std::vector<double>> parallel_map(int n, int threads, const std::function<std::vector<double>(int)>& fn) {
  std::vector<std::vector<double>> out(static_cast<size_t>(std::max(n, 0)));
  const int t_count = std::max(1, std::min(threads, n));
  std::exception_ptr first;
  std::mutex m;
  auto worker = [&](int t) {
    for (int i = t; i < n; i += t_count) {
      {
        std::lock_guard<std::mutex> lock(m);
        if (first) return;
      }
      try {
        out[static_cast<size_t>(i)] = fn(i);
      } catch (...) {
        std::lock_guard<std::mutex> lock(m);
        if (!first) first = std::current_exception();
        return;
      }
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < t_count; ++t) pool.emplace_back(worker, t);
  worker(0);
  for (auto& th : pool) th.join();
  if (first) std::rethrow_exception(first);
  return out;
}

}  // namespace mrms::collide
