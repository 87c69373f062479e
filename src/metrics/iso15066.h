#pragma once
// ISO/TS 15066:2016 Annex A body model (the values of its Tables A.2 and A.3): effective
// stiffness, effective mass and maximum permissible
// quasi-static force per body region, and the transient speed limit derived from them.

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace mrms {

struct BodyRegion {
  std::string_view key;        // command-line name, e.g. "hand"
  std::string_view name;       // as in the standard, e.g. "Hands/fingers"
  double k_N_per_m;            // effective spring constant [N/m] (table gives N/mm)
  double m_kg;                 // effective mass [kg]
  double f_quasistatic_N;      // maximum permissible quasi-static force [N]
  bool transient_permitted;    // false for skull/forehead and face
  // Maximum permissible transient force: twice the quasi-static value [N] (Annex A).
  double f_transient_N() const { return 2.0 * f_quasistatic_N; }
};

// All twelve regions in the order of the standard's table.
std::span<const BodyRegion> iso15066_body_regions();

// Region by key; throws InputError listing the valid keys when unknown.
const BodyRegion& iso15066_body_region(std::string_view key);

// Comma-separated list of valid keys (for messages and --help).
std::string iso15066_region_keys();

// Transient speed limit v_max = F_max / sqrt(mu k), mu = (1/m_H + 1/m_R)^-1 [m/s], for a
// robot (reflected) mass m_robot_kg (+inf allowed). Empty where transient contact with the
// region is not permitted (skull/forehead, face).
std::optional<double> transient_speed_limit_mps(const BodyRegion& region, double m_robot_kg);

}  // namespace mrms
