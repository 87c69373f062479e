#include "sim/workspace/correlation_study.h"

#include <algorithm>
#include <cmath>

#include "sim/collide/replay.h"
#include "sim/workspace/spearman.h"
#include "src/common/errors.h"
#include "src/robot/posture_metrics.h"

namespace mrms::workspace {

CorrelationResult run_correlation_study(const collide::ExperimentConfig& cfg, const Robot& robot,
                                        const Vector7d& q_task, const CorrelationOptions& o) {
  if (o.postures < 3) throw InputError("--n: expected at least 3 postures, got " + std::to_string(o.postures));
  if (!(o.velocity_mps > 0.0) || !std::isfinite(o.velocity_mps)) throw InputError("--velocity: expected > 0 m/s");
  SelfMotionOptions smo;
  smo.q7_samples = o.q7_samples;
  const PandaSelfMotion sm(robot, smo);
  RobotKinematics kin(robot);
  const EndEffectorPose pose = end_effector_pose(kin, q_task);
  // the manifold's intervals (ends included) sampled on the q7 grid, ordered by branch, q7
  std::vector<SelfMotionConfiguration> manifold = sm.sample_intervals(pose);
  CorrelationResult r;
  r.candidates = static_cast<int>(manifold.size());
  if (r.candidates < o.postures) {
    throw InputError("the manifold has " + std::to_string(r.candidates) + " configurations, fewer than --n " +
                     std::to_string(o.postures));
  }
  const PointOfInterest poi = robot.point(cfg.strike.point);
  collide::ReplayOptions ro;
  ro.log_series = false;
  ro.log_states = false;
  // evenly spaced targets; a failed candidate passes its slot on to the next one
  std::vector<bool> used(manifold.size(), false);
  size_t next_free = 0;
  for (int k = 0; k < o.postures; ++k) {
    size_t i = static_cast<size_t>(std::llround(static_cast<double>(k) * (r.candidates - 1) / (o.postures - 1)));
    i = std::max(i, next_free);
    bool done = false;
    for (; i < manifold.size() && !done; ++i) {
      if (used[i]) continue;
      used[i] = true;
      next_free = i + 1;
      ++r.tried;
      const SelfMotionConfiguration& c = manifold[i];
      try {
        const collide::ReplayResult rr = collide::run_replay(cfg, robot, c.q, o.velocity_mps, ro);
        if (!rr.contact) {
          r.skipped.push_back("branch " + std::to_string(c.branch) + " q7 " + std::to_string(c.q[6]) + ": no contact");
          continue;
        }
        CorrelationSample s;
        s.q = c.q;
        s.branch = c.branch;
        s.mrm_kg = rr.mrm_kg;
        s.reflected_mass_normal_kg = rr.reflected_mass_normal_kg;
        s.gim_kg32 = posture_metrics(kin, c.q, poi).gim_kg32;
        s.peak_force_300hz_N = rr.peak_sensor_300hz_N;
        s.peak_force_N = rr.peak_force_N;
        s.velocity_ok = rr.velocity_ok;
        s.posture_ok = rr.posture_ok;
        r.samples.push_back(s);
        done = true;
      } catch (const InputError& e) {
        r.skipped.push_back("branch " + std::to_string(c.branch) + " q7 " + std::to_string(c.q[6]) + ": " + e.what());
      }
    }
  }
  if (r.samples.size() < 3) throw InputError("fewer than 3 postures could be replayed");
  std::vector<double> f3, ff, mrm, mu, gim;
  for (const auto& s : r.samples) {
    f3.push_back(s.peak_force_300hz_N);
    ff.push_back(s.peak_force_N);
    mrm.push_back(s.mrm_kg);
    mu.push_back(s.reflected_mass_normal_kg);
    gim.push_back(s.gim_kg32);
  }
  r.rho_mrm = spearman_rho(f3, mrm);
  r.rho_mu = spearman_rho(f3, mu);
  r.rho_gim = spearman_rho(f3, gim);
  r.rho_mrm_full = spearman_rho(ff, mrm);
  r.rho_mu_full = spearman_rho(ff, mu);
  r.rho_gim_full = spearman_rho(ff, gim);
  return r;
}

}  // namespace mrms::workspace
