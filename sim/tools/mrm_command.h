#pragma once
// The `mrm` tool's job: the metrics of one posture at a point of interest (MRM, principal
// masses and axes, GIM, manipulability; with a direction the reflected mass; with an
// ISO/TS 15066 body region the transient speed limit and, with a speed, the eq. (16)
// forces), as one JSON result that the text form is printed from.

#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "sim/tools/tool_common.h"
#include "src/metrics/iso15066.h"
#include "src/robot/posture_metrics.h"

namespace mrms::tools {

struct MrmArgs {
  std::string q_text;         // --q: joint angles [rad]
  std::string posture;        // --posture NAME from postures_file
  std::string postures_file;  // empty: experiments/table1.yaml
  std::string point{"tcp"};   // tcp, flange, LINK or LINK:x,y,z
  std::string direction_text; // x,y,z in the base frame (normalised)
  std::string region;         // ISO/TS 15066 body region key
  std::string velocity_text;  // [m/s], needs region
  bool allow_outside_limits{false};
  RobotArgs robot;
};

struct MrmResult {
  nlohmann::json json;  // what --json prints (checked: no inf or NaN)
  // what the text form needs besides the JSON
  std::string q_source;
  PointOfInterest poi;
  PostureMetrics metrics;
  std::optional<Eigen::Vector3d> u_W;
  double reflected_mass_kg{0.0};  // along u_W
  const BodyRegion* region{nullptr};
  std::optional<double> velocity_mps;
};

// Validates the arguments (InputError naming the flag or file) and computes.
MrmResult compute_mrm(const MrmArgs& a);

// The human-readable form of a result.
std::string mrm_text(const MrmResult& r);

}  // namespace mrms::tools
