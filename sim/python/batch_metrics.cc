#include "sim/python/batch_metrics.h"

#include <algorithm>
#include <exception>
#include <thread>

#include "sim/python/mujoco_errors.h"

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
  std::vector<std::exception_ptr> errors(n_threads);
  std::vector<std::vector<std::string>> warnings(n_threads);
  auto work = [&](std::size_t t) {
    const std::size_t begin = n_rows * t / n_threads, end = n_rows * (t + 1) / n_threads;
    try {
      evaluate_rows(robot, poi, Q, begin, end, out);
    } catch (...) {
      errors[t] = std::current_exception();
    }
    warnings[t] = take_mujoco_warnings();
  };
  if (n_threads == 1) {
    work(0);
  } else {
    std::vector<std::thread> pool;
    pool.reserve(n_threads - 1);
    for (std::size_t t = 1; t < n_threads; ++t) pool.emplace_back(work, t);
    work(0);  // the calling thread takes the first block
    for (auto& th : pool) th.join();
  }
  for (const auto& e : errors)
    if (e) std::rethrow_exception(e);
  std::vector<std::string> all;
  for (auto& w : warnings) all.insert(all.end(), w.begin(), w.end());
  return all;
}

}  // namespace mrms::python
