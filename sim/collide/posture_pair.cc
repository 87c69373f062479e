#include "sim/collide/posture_pair.h"

#include <cmath>
#include <map>
#include <memory>

#include "sim/collide/rig.h"
#include "src/common/errors.h"
#include "src/robot/posture_metrics.h"
#include "src/robot/robot.h"

namespace mrms::collide {

std::optional<std::pair<size_t, size_t>> low_high_mrm(const std::vector<double>& stated_mrm_kg,
                                                      const std::function<double(size_t)>& our_mrm_kg) {
  const size_t n = stated_mrm_kg.size();
  if (n < 2) return std::nullopt;
  bool stated = true;
  for (double m : stated_mrm_kg) stated = stated && std::isfinite(m);
  std::vector<double> mrm(n);
  for (size_t i = 0; i < n; ++i) mrm[i] = stated ? stated_mrm_kg[i] : our_mrm_kg(i);
  size_t lo = 0, hi = 0;
  for (size_t i = 1; i < n; ++i) {
    if (mrm[i] < mrm[lo]) lo = i;
    if (mrm[i] > mrm[hi]) hi = i;
  }
  if (lo == hi || mrm[lo] == mrm[hi]) return std::nullopt;
  return std::make_pair(lo, hi);
}

std::vector<PosturePair> posture_pairs(const ExperimentConfig& cfg,
                                       const std::function<double(const std::string&)>& our_mrm_kg) {
  std::vector<PosturePair> out;
  for (const auto& [sc, v] : cfg.scenario_velocity_mps) {
    std::vector<const PaperRow*> rows;
    std::vector<double> stated;
    for (const auto& p : cfg.paper)
      if (p.scenario == sc) rows.push_back(&p), stated.push_back(p.mrm_kg);
    const auto pick = low_high_mrm(stated, [&](size_t i) { return our_mrm_kg(rows[i]->configuration); });
    if (!pick) continue;
    const PaperRow &lo = *rows[pick->first], &hi = *rows[pick->second];
    out.push_back({sc, v, lo.configuration, hi.configuration, lo.force_N, hi.force_N});
  }
  return out;
}

std::vector<PosturePair> posture_pairs(const ExperimentConfig& cfg) {
  std::unique_ptr<Robot> robot;  // built on the first question only
  std::map<std::string, double> ours;
  return posture_pairs(cfg, [&](const std::string& name) {
    if (auto it = ours.find(name); it != ours.end()) return it->second;
    if (!robot) robot = std::make_unique<Robot>(cfg.robot);
    const Eigen::VectorXd& q = cfg.postures.at(name);
    robot->check_posture(q, false);
    const StrikeFrame sf = strike_frame(cfg, *robot, q);
    RobotKinematics kin(*robot);
    const PostureMetrics pm = posture_metrics(kin, q, sf.poi);
    if (pm.status == MetricsStatus::kSingular)
      throw InputError("posture '" + name + "' is singular at the striking point: it has no MRM to order the ratio by");
    return ours[name] = pm.mrm_kg;
  });
}

std::string ratio_label(const std::vector<std::pair<std::string, std::string>>& high_low, const std::string& slash) {
  for (const auto& p : high_low)
    if (p != high_low.front()) return "higher" + slash + "lower MRM posture";
  return high_low.empty() ? "higher" + slash + "lower MRM posture" : high_low.front().first + slash + high_low.front().second;
}

std::string ratio_label(const std::vector<PosturePair>& pairs, const std::string& slash) {
  std::vector<std::pair<std::string, std::string>> hl;
  for (const auto& p : pairs) hl.emplace_back(p.high, p.low);
  return ratio_label(hl, slash);
}

}  // namespace mrms::collide
