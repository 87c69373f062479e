#include "sim/python/batch_metrics.h"

#include <algorithm>

#include "sim/python/mujoco_errors.h"
#include "src/common/parallel_for.h"

namespace mrms::python {
namespace {

void evaluate_rows(const Robot& robot, const PointOfInterest& poi, const double* Q, std::size_t begin,
                   std::size_t end, const BatchOutput& out) {
  const int n = robot.dof();
  RobotKinematics kin(robot);
  Eigen::VectorXd q(n);
  for (std::size_t k = begin; k < end; ++k) {
    q = Eigen::Map<const Eigen::VectorXd>(Q + k * static_cast<std::size_t>(n), n);
    const PostureMetrics pm = posture_metrics(kin, q, poi);
    out.mrm_kg[k] = pm.mrm_kg;
    out.gim_kg32[k] = pm.gim_kg32;
    out.manipulability[k] = pm.manipulability;
    out.coupled_manipulability[k] = pm.coupled_manipulability;
    out.status[k] = static_cast<std::int8_t>(pm.status);
    for (int r = 0; r < 3; ++r) {
      out.principal_masses_kg[3 * k + r] = pm.principal.masses_kg[r];
      out.position_m[3 * k + r] = pm.p_W[r];
      for (int i = 0; i < 3; ++i) out.principal_axes[9 * k + 3 * r + i] = pm.principal.axes(r, i);
    }
  }
}

}  // namespace

std::vector<std::string> metrics_batch(const Robot& robot, const PointOfInterest& poi, const double* Q,
                                       std::size_t n_rows, int threads, const BatchOutput& out) {
  const std::size_t by_rows = std::max<std::size_t>(1, n_rows / kMinRowsPerThread);
  const std::size_t n_threads = std::min<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), by_rows);
  // one contiguous block of rows per worker (its own kinematics workspace); the MuJoCo
  // warnings are thread-local, so each worker collects its own when it ends
  std::vector<std::vector<std::string>> warnings(n_threads);
  ParallelHooks hooks;
  hooks.worker_end = [&](int w) { warnings[static_cast<std::size_t>(w)] = take_mujoco_warnings(); };
  parallel_for(
      static_cast<int>(n_threads), static_cast<int>(n_threads),
      [&](int b, int) {
        const std::size_t t = static_cast<std::size_t>(b);
        evaluate_rows(robot, poi, Q, n_rows * t / n_threads, n_rows * (t + 1) / n_threads, out);
      },
      hooks);
  std::vector<std::string> all;
  for (auto& w : warnings) all.insert(all.end(), w.begin(), w.end());
  return all;
}

}  // namespace mrms::python
