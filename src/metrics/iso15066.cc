#include "src/metrics/iso15066.h"

#include <array>
#include <cmath>

#include "src/common/errors.h"
#include "src/metrics/collision_force.h"

namespace mrms {
namespace {

constexpr double kNPerMm = 1e3;  // table stiffness is in N/mm

// ISO/TS 15066:2016 Annex A, Tables A.2 and A.3
constexpr std::array<BodyRegion, 12> kRegions = {{
    {"skull", "Skull/forehead", 150 * kNPerMm, 4.4, 130, false},
    {"face", "Face", 75 * kNPerMm, 4.4, 65, false},
    {"neck", "Neck", 50 * kNPerMm, 1.2, 150, true},
    {"back", "Back/shoulders", 35 * kNPerMm, 40, 210, true},
    {"chest", "Chest", 25 * kNPerMm, 40, 140, true},
    {"abdomen", "Abdomen", 10 * kNPerMm, 40, 110, true},
    {"pelvis", "Pelvis", 25 * kNPerMm, 40, 180, true},
    {"upper_arm", "Upper arm/elbow", 30 * kNPerMm, 3, 150, true},
    {"lower_arm", "Lower arm/wrist", 40 * kNPerMm, 2, 160, true},
    {"hand", "Hands/fingers", 75 * kNPerMm, 0.6, 140, true},
    {"thigh", "Thighs/knees", 50 * kNPerMm, 75, 220, true},
    {"lower_leg", "Lower legs", 60 * kNPerMm, 75, 130, true},
}};

}  // namespace

std::span<const BodyRegion> iso15066_body_regions() { return kRegions; }

std::string iso15066_region_keys() {
  std::string keys;
  for (const auto& r : kRegions) {
    if (!keys.empty()) keys += ", ";
    keys += r.key;
  }
  return keys;
}

const BodyRegion& iso15066_body_region(std::string_view key) {
  for (const auto& r : kRegions) {
    if (r.key == key) return r;
  }
  throw InputError("unknown body region '" + std::string(key) + "'; expected one of: " + iso15066_region_keys());
}

std::optional<double> transient_speed_limit_mps(const BodyRegion& region, double m_robot_kg) {
  if (!region.transient_permitted) return std::nullopt;
  const double mu = reduced_mass_kg(m_robot_kg, region.m_kg);
  return region.f_transient_N() / std::sqrt(mu * region.k_N_per_m);
}

}  // namespace mrms
