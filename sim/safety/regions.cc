#include "sim/safety/regions.h"

#include <cmath>
#include <limits>

#include "src/common/errors.h"

namespace mrms::safety {

using namespace collide;  // the rig, replay and Table I this runs

std::vector<std::string> region_keys(const std::string& spec) {
  std::vector<std::string> keys;
  if (spec == "all") {
    for (const auto& r : iso15066_body_regions()) keys.emplace_back(r.key);
    return keys;
  }
  try {
    iso15066_body_region(spec);
  } catch (const InputError& e) {
    throw InputError(std::string("--region: ") + e.what() + " (or all)");
  }
  keys.push_back(spec);
  return keys;
}

ExperimentConfig with_region(const ExperimentConfig& cfg, const std::string& region, bool clamped) {
  ExperimentConfig e = cfg;
  e.target.kind = clamped ? TargetKind::kBodyRegionClamped : TargetKind::kBodyRegion;
  e.target.region = region;
  return e;
}

double eq16_speed_limit_mps(const BodyRegion& br, bool clamped, double m_robot_kg) {
  if (!clamped) {
    const auto v = transient_speed_limit_mps(br, m_robot_kg);
    return v ? *v : std::numeric_limits<double>::quiet_NaN();
  }
  const double f = br.transient_permitted ? br.f_transient_N() : br.f_quasistatic_N;
  return f / std::sqrt(m_robot_kg * br.k_N_per_m);
}

}  // namespace mrms::safety
