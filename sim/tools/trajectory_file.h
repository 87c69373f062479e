#pragma once
// Trajectory files for `mrm --trajectory` and the result files of the check.
//
// CSV: a header line "TIME,JOINT,JOINT,..." (the first column is the time [s], whatever its
// name; the others name the robot's joints, each exactly once, in any order), then one line
// per sample of numbers [s, rad or m]. Blank lines are skipped; CRLF line ends accepted.
// YAML: {joints: [JOINT, ...], samples: [[t, q...], ...]} with the same meaning, up to
// kMaxYamlTrajectoryBytes (below).
// Every problem is an InputError naming the file, the line (CSV) or sample and the column.

#include <string>
#include <vector>

#include "src/robot/robot.h"
#include "src/robot/trajectory_check.h"

namespace mrms::tools {

// Largest trajectory file [bytes]: 256 MiB holds ~3 million samples of a 7-joint arm.
inline constexpr std::size_t kMaxTrajectoryBytes = std::size_t{256} << 20;

// Largest YAML trajectory: 8 MiB and 1 000 000 values (counted as the characters a value
// may follow: , [ { - : and line ends; 50 000 to 100 000 samples of a 7-joint arm). yaml-cpp
// builds a node per number (a million samples took 38 s and 4.3 GB), and the YAML reader
// refuses documents above a million nodes; longer trajectories are given as CSV, read as
// plain text.
inline constexpr std::size_t kMaxYamlTrajectoryBytes = std::size_t{8} << 20;
inline constexpr std::size_t kMaxYamlTrajectoryValues = 1000000;

// Reads a .csv or .yaml/.yml file (by extension; anything else is read as CSV).
JointTrajectory load_trajectory(const std::string& path, const Robot& robot);
JointTrajectory parse_trajectory_csv(const std::string& text, const std::string& source, const Robot& robot);
JointTrajectory parse_trajectory_yaml(const std::string& text, const std::string& source, const Robot& robot);

// Per-sample CSV (t, MRM, speed, m_v, then limit and violation per region) and a JSON
// summary (per region: violations, first violation, worst speed/limit ratio, and the
// violation intervals).
std::string trajectory_csv(const TrajectoryCheck& c);
std::string trajectory_json(const TrajectoryCheck& c, const std::string& trajectory_path, const std::string& point);

// Violation intervals [t_begin, t_end] of one region: runs of consecutive violating samples.
std::vector<std::pair<double, double>> violation_intervals(const TrajectoryCheck& c, size_t region_index);

}  // namespace mrms::tools
