#pragma once
// Which two postures a scenario's force ratio compares. Table I's posture effect is the
// force at the posture of higher MRM over the force at the posture of lower MRM (q_max /
// q_min in experiments/table1.yaml); the names are whatever the experiment file declares.
// One rule for every caller: the Table I comparison, the direction map and the studies.

#include <functional>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "sim/collide/experiment_config.h"

namespace mrms::collide {

// The rule on candidate rows: indices of the lowest and the highest MRM. The MRM of a row is
// its stated one (stated_mrm_kg, the paper's) when every candidate states one (finite), else
// ours (our_mrm_kg(i)) for all of them, so the two are never mixed. Ties keep the first row.
// Empty when there are fewer than two candidates or no MRM difference.
std::optional<std::pair<size_t, size_t>> low_high_mrm(const std::vector<double>& stated_mrm_kg,
                                                      const std::function<double(size_t)>& our_mrm_kg);

struct PosturePair {
  std::string scenario;
  double velocity_mps{0};
  std::string low, high;                   // posture names: lower and higher MRM
  double paper_low_N{0}, paper_high_N{0};  // the paper's mean forces at them
  double paper_ratio() const { return paper_high_N / paper_low_N; }
  std::string label() const { return high + " / " + low; }  // "q_max / q_min"
};

// The pair of each scenario that has one, in the config's scenario order. our_mrm_kg(name)
// gives our MRM of a posture; it is asked only for scenarios where a paper row states none.
std::vector<PosturePair> posture_pairs(const ExperimentConfig& cfg,
                                       const std::function<double(const std::string&)>& our_mrm_kg);
// The same with our MRM at the configured striking point of the robot cfg.robot describes
// (built only if a row states no MRM). Throws InputError if that robot cannot be built or a
// posture is singular at the striking point.
std::vector<PosturePair> posture_pairs(const ExperimentConfig& cfg);

// "q_max / q_min" (high, slash, low) when every (high, low) pair names the same postures,
// else "higher / lower MRM posture" (the rule, where scenarios compare different pairs).
std::string ratio_label(const std::vector<std::pair<std::string, std::string>>& high_low, const std::string& slash = " / ");
std::string ratio_label(const std::vector<PosturePair>& pairs, const std::string& slash = " / ");

}  // namespace mrms::collide
