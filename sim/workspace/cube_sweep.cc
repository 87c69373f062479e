#include "sim/workspace/cube_sweep.h"

#include <time.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <memory>

#include "sim/workspace/manifold_minimum.h"
#include "src/common/errors.h"
#include "src/common/parallel_for.h"
#include "src/metrics/collision_force.h"
#include "src/robot/posture_metrics.h"

namespace mrms::workspace {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
}  // namespace

CubePointResult evaluate_cube_point(RobotKinematics& kin, const PandaSelfMotion& self_motion,
                                    const PointOfInterest& poi, const CubeConfig& config, int index) {
  const StruckBody body = struck_body(config);
  CubePointResult r;
  r.index = index;
  r.p_tcp_W = grid_point_W(config, index);
  r.radius_m = std::hypot(r.p_tcp_W.x(), r.p_tcp_W.y());
  EndEffectorPose pose;
  pose.p_tcp_W = r.p_tcp_W;
  pose.R_WF = tool_orientation_W(config.tool_yaw_rad);
  ManifoldMinimaOptions mo;
  mo.body = body;
  mo.velocity_mps = config.velocity_mps;
  mo.force_rel_tol = config.force_rel_tol;
  const ManifoldMinima mm = config.task == "tool_axis"
                                ? manifold_minima_tool_axis(kin, self_motion, pose.p_tcp_W, poi, mo)
                                : manifold_minima(kin, self_motion, pose, poi, mo);
  r.configurations = mm.samples;
  r.singular = mm.singular;
  r.pose_error_max_m = mm.pose_error_max_m;
  r.pose_error_max_rad = mm.pose_error_max_rad;
  if (mm.mrm_min.branch < 0) {
    r.mrm_min_kg = r.mrm_max_kg = r.gim_min = r.mrm_at_gim_min_kg = kNaN;
    r.force_min_N = r.force_max_N = r.force_at_mrm_min_N = r.force_at_gim_min_N = r.mrm_at_force_min_kg = kNaN;
    return r;
  }
  r.mrm_min_kg = mm.mrm_min.mrm_kg;
  r.q_mrm_min = mm.mrm_min.q;
  r.force_at_mrm_min_N = mm.mrm_min.force_N;
  r.mrm_max_kg = mm.mrm_max_kg;
  r.gim_min = mm.gim_min.gim_kg32;
  r.q_gim_min = mm.gim_min.q;
  r.mrm_at_gim_min_kg = mm.gim_min.mrm_kg;
  r.force_at_gim_min_N = mm.gim_min.force_N;
  r.force_min_N = mm.force_min.force_N;
  r.q_force_min = mm.force_min.q;
  r.mrm_at_force_min_kg = mm.force_min.mrm_kg;
  r.force_max_N = mm.force_max_N;
  return r;
}

std::vector<CubePointResult> run_cube_sweep(const Robot& robot, const CubeConfig& config, const SweepOptions& o,
                                            SweepTiming* timing) {
  validate(config);
  if (o.threads < 1 || o.threads > 1024) throw InputError("--threads: expected 1..1024, got " + std::to_string(o.threads));
  const ShardRange range = shard_range(grid_size(config), o.shard, o.shard_count);
  SelfMotionOptions smo;
  smo.q7_samples = config.q7_samples;
  const PandaSelfMotion self_motion(robot, smo);
  const PointOfInterest poi = robot.point(config.point);

  const int n = range.end - range.begin;
  std::vector<CubePointResult> results(static_cast<size_t>(n));
  const int threads = parallel_workers(n, o.threads);
  std::vector<double> cpu_s(static_cast<size_t>(threads), 0.0);
  std::vector<std::unique_ptr<RobotKinematics>> kin(static_cast<size_t>(threads));  // one workspace per worker
  auto thread_cpu_s = [] {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  };
  ParallelHooks hooks;
  hooks.worker_begin = [&](int w) {
    cpu_s[static_cast<size_t>(w)] = -thread_cpu_s();
    kin[static_cast<size_t>(w)] = std::make_unique<RobotKinematics>(robot);
  };
  hooks.worker_end = [&](int w) { cpu_s[static_cast<size_t>(w)] += thread_cpu_s(); };
  if (o.progress) {
    const auto t0 = std::chrono::steady_clock::now();
    hooks.progress = [t0, last = t0 - std::chrono::seconds(1)](int d, int total) mutable {
      const auto now = std::chrono::steady_clock::now();
      if (d < total && now - last < std::chrono::milliseconds(200)) return;
      last = now;
      const int width = 40, filled = width * d / total;
      const double s = std::chrono::duration<double>(now - t0).count();
      std::fprintf(stderr, "\r[%s%s] %d/%d points  %.1f s", std::string(static_cast<size_t>(filled), '#').c_str(),
                   std::string(static_cast<size_t>(width - filled), ' ').c_str(), d, total, s);
      if (d == total) std::fprintf(stderr, "\n");
    };
  }
  parallel_for(
      n, threads,
      [&](int i, int w) {
        results[static_cast<size_t>(i)] =
            evaluate_cube_point(*kin[static_cast<size_t>(w)], self_motion, poi, config, range.begin + i);
      },
      hooks);
  if (timing) timing->thread_cpu_s = cpu_s;
  return results;
}

}  // namespace mrms::workspace
