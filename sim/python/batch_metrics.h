#pragma once
// The posture pipeline over many postures on several threads (the engine of
// Robot.metrics_batch): contiguous blocks of rows, one RobotKinematics per thread, no
// Python object touched (the caller releases the GIL around it).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "src/robot/posture_metrics.h"

namespace mrms::python {

// Where the results go: caller-owned arrays of n_rows entries each (times the shape).
struct BatchOutput {
  double* mrm_kg;                  // [n]      +inf where singular
  double* principal_masses_kg;     // [n][3]   ascending
  double* principal_axes;          // [n][3][3] row-major: [k][r][i] = component r of axis i
  double* gim_kg32;                // [n]
  double* manipulability;          // [n]
  double* coupled_manipulability;  // [n]
  double* position_m;              // [n][3]   the point in the base frame
  std::int8_t* status;             // [n]      MetricsStatus as its integer value
};

// Evaluates posture_metrics for every row of Q (n_rows x robot.dof(), row-major; rows
// already checked with Robot::check_posture) on `threads` threads (>= 1, fewer when there
// are fewer rows than kMinRowsPerThread per thread). Each row is computed alone, from its
// own q, on a fresh per-thread workspace: the results are the same bits as single calls
// and do not depend on the thread count. Returns the MuJoCo warnings of the workers;
// rethrows the exception of the lowest-numbered worker that failed (after all joined).
std::vector<std::string> metrics_batch(const Robot& robot, const PointOfInterest& poi, const double* Q,
                                       std::size_t n_rows, int threads, const BatchOutput& out);

// Rows below which a further thread costs more (its mjData, ~10 us) than it saves.
inline constexpr std::size_t kMinRowsPerThread = 256;

}  // namespace mrms::python
