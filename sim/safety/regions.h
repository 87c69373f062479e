#pragma once
// The ISO/TS 15066 body regions a check strikes: which regions a --region spec names, the
// experiment with a region as its target, and Annex A's speed limit of the linear two-body
// model (the eq. (16) limit the simulated strikes are set against).

#include <string>
#include <vector>

#include "sim/collide/experiment_config.h"
#include "src/metrics/iso15066.h"

namespace mrms::safety {

// The regions to run: "all" (the twelve) or one key; InputError naming --region otherwise.
std::vector<std::string> region_keys(const std::string& spec);

// cfg with the region as its target (free, or clamped: backed by a wall).
collide::ExperimentConfig with_region(const collide::ExperimentConfig& cfg, const std::string& region, bool clamped);

// Annex A speed limit of the linear two-body model for a robot mass m [m/s]: free region
// with the reduced mass, clamped with the robot's mass alone; the force is the transient
// limit, or the quasi-static one where transient contact is not permitted (clamped only).
// NaN for a free region where transient contact is not permitted.
double eq16_speed_limit_mps(const BodyRegion& region, bool clamped, double m_robot_kg);

}  // namespace mrms::safety
