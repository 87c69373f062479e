#include "sim/workspace/cube_sweep.h"

#include <time.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <thread>

#include "src/common/errors.h"
#include "src/metrics/collision_force.h"
#include "src/robot/posture_metrics.h"

namespace mrms::workspace {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();
}  // namespace

CubePointResult evaluate_cube_point(RobotKinematics& kin, const PandaSelfMotion& self_motion,
                                    const PointOfInterest& poi, const CubeConfig& config, int index) {
  const Robot& robot = kin.robot();
  const StruckBody body = struck_body(config);
  CubePointResult r;
  r.index = index;
  r.p_tcp_W = grid_point_W(config, index);
  r.radius_m = std::hypot(r.p_tcp_W.x(), r.p_tcp_W.y());
  EndEffectorPose pose;
  pose.p_tcp_W = r.p_tcp_W;
  pose.R_WF = tool_orientation_W(config.tool_yaw_rad);
  const PointOfInterest tcp = robot.point("tcp");

  const std::vector<SelfMotionConfiguration> configs = self_motion.enumerate(pose);
  r.configurations = static_cast<int>(configs.size());
  double mrm_min = kInf, mrm_max = -kInf, gim_min = kInf, force_min = kInf, force_max = -kInf;
  for (const SelfMotionConfiguration& c : configs) {
    const PostureMetrics pm = posture_metrics(kin, c.q, poi);
    // the enumeration's pose, checked by the robot's own forward kinematics
    const Eigen::Vector3d p_W = kin.point_position_W(tcp);
    const Eigen::Matrix3d R_WF = kin.link_pose_W(tcp).linear();
    r.pose_error_max_m = std::max(r.pose_error_max_m, (p_W - pose.p_tcp_W).norm());
    r.pose_error_max_rad = std::max(r.pose_error_max_rad, Eigen::AngleAxisd(pose.R_WF.transpose() * R_WF).angle());
    if (pm.status == MetricsStatus::kSingular) {
      ++r.singular;
      continue;
    }
    const double force =
        mean_collision_force_N(pm.principal.masses_kg, body.m_kg, body.k_N_per_m, config.velocity_mps,
                               config.force_rel_tol);
    // strict < keeps the first (lowest q7 index, branch) of equal values: deterministic
    if (pm.mrm_kg < mrm_min) {
      mrm_min = pm.mrm_kg;
      r.q_mrm_min = c.q;
      r.force_at_mrm_min_N = force;
    }
    mrm_max = std::max(mrm_max, pm.mrm_kg);
    force_max = std::max(force_max, force);
    if (pm.gim_kg32 < gim_min) {
      gim_min = pm.gim_kg32;
      r.q_gim_min = c.q;
      r.mrm_at_gim_min_kg = pm.mrm_kg;
      r.force_at_gim_min_N = force;
    }
    if (force < force_min) {
      force_min = force;
      r.q_force_min = c.q;
      r.mrm_at_force_min_kg = pm.mrm_kg;
    }
  }
  if (r.configurations - r.singular == 0) {
    r.mrm_min_kg = r.mrm_max_kg = r.gim_min = r.mrm_at_gim_min_kg = kNaN;
    r.force_min_N = r.force_max_N = r.force_at_mrm_min_N = r.force_at_gim_min_N = r.mrm_at_force_min_kg = kNaN;
  } else {
    r.mrm_min_kg = mrm_min;
    r.mrm_max_kg = mrm_max;
    r.gim_min = gim_min;
    r.force_min_N = force_min;
    r.force_max_N = force_max;
  }
  return r;
}

ShardRange shard_range(int total, int shard, int count) {
  if (count < 1 || shard < 1 || shard > count) {
    throw InputError("--shard: expected K/N with 1 <= K <= N, got " + std::to_string(shard) + "/" +
                     std::to_string(count));
  }
  // contiguous blocks whose sizes differ by at most one
  const auto edge = [&](int k) { return static_cast<int>(static_cast<long long>(total) * k / count); };
  return {edge(shard - 1), edge(shard)};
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
  std::atomic<int> done{0};
  const int threads = std::min(o.threads, std::max(n, 1));
  std::vector<double> cpu_s(static_cast<size_t>(threads), 0.0);
  // strided partition: neighbouring points (similar cost) go to different threads
  auto thread_cpu_s = [] {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
  };
  auto worker = [&](int t) {
    const double cpu0 = thread_cpu_s();
    RobotKinematics kin(robot);
    for (int i = t; i < n; i += threads) {
      results[static_cast<size_t>(i)] = evaluate_cube_point(kin, self_motion, poi, config, range.begin + i);
      done.fetch_add(1, std::memory_order_relaxed);
    }
    cpu_s[static_cast<size_t>(t)] = thread_cpu_s() - cpu0;
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker, t);
  if (o.progress) {
    pool.emplace_back(worker, 0);
    const auto t0 = std::chrono::steady_clock::now();
    for (;;) {
      const int d = done.load(std::memory_order_relaxed);
      const int width = 40, filled = n > 0 ? width * d / n : width;
      const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::fprintf(stderr, "\r[%s%s] %d/%d points  %.1f s", std::string(static_cast<size_t>(filled), '#').c_str(),
                   std::string(static_cast<size_t>(width - filled), ' ').c_str(), d, n, s);
      if (d >= n) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(200));
    }
    std::fprintf(stderr, "\n");
  } else {
    worker(0);
  }
  for (auto& th : pool) th.join();
  if (timing) timing->thread_cpu_s = cpu_s;
  return results;
}

}  // namespace mrms::workspace
