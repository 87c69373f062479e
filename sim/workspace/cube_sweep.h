#pragma once
// The cube sweep: at every grid point of the ISO 9283 cube, the exact minima of the MRM,
// the GIM and the mean collision force (16) over the tool pose's self-motion manifold
// (manifold_minimum.h) and their minimisers. Multi-threaded with one RobotKinematics (mjData) per thread; every point is
// computed independently into its own slot, so results do not depend on the thread count.

#include <Eigen/Core>
#include <vector>

#include "src/common/sharded_table.h"

#include "sim/workspace/cube_config.h"
#include "src/robot/robot.h"
#include "src/robot/self_motion.h"

namespace mrms::workspace {

// Everything the sweep records at one grid point. Metric values are NaN (and q zero)
// where no configuration reaches the point.
struct CubePointResult {
  int index{0};                                // grid index (grid_point_W)
  Eigen::Vector3d p_tcp_W{Eigen::Vector3d::Zero()};  // [m]
  double radius_m{0.0};                        // distance from the base z axis [m]
  int configurations{0};                       // bracketing samples evaluated (interval ends + grid)
  int singular{0};                             // of which translationally singular (skipped)
  double mrm_min_kg{0}, mrm_max_kg{0};         // exact minimum, largest sample
  double gim_min{0};                           // min GIM [kg^1.5]
  double mrm_at_gim_min_kg{0};                 // MRM at the GIM minimiser (Fig. 7)
  double force_min_N{0};                       // min mean collision force (Fig. 6 reference)
  double force_max_N{0};                       // max mean collision force over the null space
  double force_at_mrm_min_N{0};                // mean collision force at the MRM minimiser
  double force_at_gim_min_N{0};                // ... at the GIM minimiser
  double mrm_at_force_min_kg{0};               // MRM at the force minimiser
  Vector7d q_mrm_min{Vector7d::Zero()}, q_gim_min{Vector7d::Zero()}, q_force_min{Vector7d::Zero()};  // [rad]
  double pose_error_max_m{0}, pose_error_max_rad{0};  // worst configuration vs. the target pose (MuJoCo FK)
};

// Evaluates one grid point (sets postures in kin).
CubePointResult evaluate_cube_point(RobotKinematics& kin, const PandaSelfMotion& self_motion,
                                    const PointOfInterest& poi, const CubeConfig& config, int index);

// A contiguous part of the grid: points [begin, end) of shard k (1-based) of n, as every
// sharded result splits (src/common/sharded_table.h).
using mrms::shard_range;
using mrms::ShardRange;

struct SweepOptions {
  int threads{1};
  int shard{1}, shard_count{1};  // 1-based shard index and count (1/1: everything)
  bool progress{false};          // progress bar on stderr
};

// CPU time each worker thread spent [s] (for judging the partition's balance on a busy
// machine, where wall-clock speed-up is not measurable). Not part of any result file.
struct SweepTiming {
  std::vector<double> thread_cpu_s;
};

// Runs the sweep over the shard's points, in index order. Throws InputError for bad
// options (threads < 1, shard outside 1..count) or config.
std::vector<CubePointResult> run_cube_sweep(const Robot& robot, const CubeConfig& config, const SweepOptions& options,
                                            SweepTiming* timing = nullptr);

}  // namespace mrms::workspace
