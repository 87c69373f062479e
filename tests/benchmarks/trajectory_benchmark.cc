// Speed of the trajectory check (src/robot/trajectory_check.h) on the Panda: samples per
// second on one core, for one region and for all twelve, on a 10,000-sample motion.
// The machine is shared: pin the core and repeat, e.g.
//   taskset -c 1 build/bin/trajectory_benchmark --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <cmath>

#include "src/robot/trajectory_check.h"

namespace {

const mrms::Robot& panda() {
  static const mrms::Robot robot{mrms::RobotOptions{}};
  return robot;
}

// a smooth motion of every joint inside its limits (cosine profiles, one per joint)
mrms::JointTrajectory motion(int n) {
  const mrms::Robot& r = panda();
  mrms::JointTrajectory t;
  t.q.resize(r.dof(), n);
  for (int i = 0; i < n; ++i) {
    const double s = 0.001 * i;  // 1 kHz, as a planner's output
    t.t_s.push_back(s);
    for (int j = 0; j < r.dof(); ++j) {
      const auto& J = r.joints()[j];
      const double mid = 0.5 * (J.lower + J.upper), half = 0.4 * (J.upper - J.lower);
      t.q(j, i) = mid + half * std::sin(0.7 * s * (j + 1));
    }
  }
  return t;
}

void BM_TrajectoryCheck(benchmark::State& state) {
  const mrms::Robot& robot = panda();
  const mrms::PointOfInterest tcp = robot.point("tcp");
  const mrms::JointTrajectory t = motion(10000);
  std::vector<const mrms::BodyRegion*> regions;
  if (state.range(0) == 1) {
    regions.push_back(&mrms::iso15066_body_region("chest"));
  } else {
    for (const auto& r : mrms::iso15066_body_regions()) regions.push_back(&r);
  }
  for (auto _ : state) {
    const mrms::TrajectoryCheck c = mrms::check_trajectory(robot, tcp, t, regions);
    benchmark::DoNotOptimize(c.speed_mps.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(t.t_s.size()));
  state.SetLabel(std::to_string(regions.size()) + " region(s), 10k samples; items/s = samples/s");
}
BENCHMARK(BM_TrajectoryCheck)->Arg(1)->Arg(12)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
