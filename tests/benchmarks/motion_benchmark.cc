// Speed of the motion planner (sim/motion/motion_planner.h) on the shipped Panda: one
// strategy of a 1,000-sample path - its start posture, the redundancy resolution and the
// time-optimal speed scaling (plan_strategy) - with the checks before planning done once
// outside the timing (prepare_plan: they do not depend on the strategy). Target: <= 50 ms per
// strategy on one core. The database strategy also in its offline part (the exact minima at
// the knots) and its online part; and the TOPP-RA solver alone on the same grid.
// The machine is shared: pin the core and repeat, e.g.
//   taskset -c 1 build-bench/bin/motion_benchmark --benchmark_repetitions=5 \
//       --benchmark_enable_random_interleaving=true --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <string>

#include "sim/motion/database_attractor.h"
#include "sim/motion/motion_planner.h"
#include "src/common/data_path.h"
#include "src/metrics/path_parametrisation.h"
#include "src/robot/mujoco_adapter.h"

namespace {

using namespace mrms;
using namespace mrms::motion;

const Robot& panda() {
  static const Robot robot{RobotOptions{}};
  return robot;
}

// the shipped straight pass (0.4 m) and pick-and-place (0.82 m), 1,000 samples each
const PlanContext& context(int task) {
  static const PlanContext pass = prepare_plan(panda(), load_motion_task(data_file("experiments/motions/straight_pass.yaml").string()));
  static const PlanContext pick = prepare_plan(panda(), load_motion_task(data_file("experiments/motions/pick_and_place.yaml").string()));
  return task == 0 ? pass : pick;
}

void BM_PlanStrategy(benchmark::State& state) {
  const PlanContext& ctx = context(static_cast<int>(state.range(1)));
  const Strategy strategy = kAllStrategies[state.range(0)];
  RobotKinematics kin(panda());
  for (auto _ : state) {
    const StrategyPlan sp = plan_strategy(kin, ctx, strategy);
    if (!sp.ok()) state.SkipWithError(sp.failure().c_str());
    benchmark::DoNotOptimize(sp.timed.t_s.data());
  }
  state.SetLabel(std::string(to_string(strategy)) + ", " + ctx.plan.task.name + ", " + std::to_string(ctx.plan.grid.s.size()) +
                 " samples");
}
BENCHMARK(BM_PlanStrategy)->ArgsProduct({{0, 1, 2}, {0, 1}})->Unit(benchmark::kMillisecond);

// The database strategy in its two parts: the exact minima at the knots along the path (the
// paper's offline database, computed for the path's own poses) and the online part that
// uses them (attraction during the resolution, then the time scaling).
void BM_DatabaseKnots(benchmark::State& state) {
  const PlanContext& ctx = context(static_cast<int>(state.range(0)));
  ResolutionSetup su = ctx.setup;
  su.path = &ctx.plan.path;
  RobotKinematics kin(panda());
  for (auto _ : state) {
    const DatabaseAttractor att(kin, *ctx.self_motion, su);
    benchmark::DoNotOptimize(att.knots().data());
  }
  const DatabaseAttractor att(kin, *ctx.self_motion, su);
  state.SetLabel(ctx.plan.task.name + ", " + std::to_string(att.knots().size()) + " knots");
}
BENCHMARK(BM_DatabaseKnots)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_DatabaseOnline(benchmark::State& state) {
  const PlanContext& ctx = context(static_cast<int>(state.range(0)));
  ResolutionSetup su = ctx.setup;
  su.path = &ctx.plan.path;
  RobotKinematics kin(panda());
  const DatabaseAttractor built(kin, *ctx.self_motion, su);
  for (auto _ : state) {
    DatabaseAttractor att = built;  // its span state starts afresh
    const ResolvedPath r = resolve_path(kin, su, Strategy::kDatabase, att.start().q, &att);
    const TimedMotion tm = scale_speed(kin, r, ctx.plan.path, ctx.plan.limits);
    if (!tm.feasible) state.SkipWithError(tm.message.c_str());
    benchmark::DoNotOptimize(tm.t_s.data());
  }
  state.SetLabel(ctx.plan.task.name + ", " + std::to_string(ctx.plan.grid.s.size()) + " samples");
}
BENCHMARK(BM_DatabaseOnline)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

// the time scaling's solver alone on 1,000 points and 7 acceleration rows
void BM_PathScaling(benchmark::State& state) {
  const PlanContext& ctx = context(0);
  RobotKinematics kin(panda());
  const StrategyPlan sp = plan_strategy(kin, ctx, Strategy::kBaseline);
  const StretchDerivatives& st = sp.resolved.stretches.front();
  PathScalingProblem p;
  p.s = sp.resolved.s;
  p.x_max.assign(p.s.size(), 0.5);
  p.a = st.dq_ds.transpose();
  p.b = st.d2q_ds2.transpose();
  p.hi = Eigen::MatrixXd::Constant(p.a.rows(), p.a.cols(), 7.5);
  p.lo = -p.hi;
  for (auto _ : state) {
    const PathScalingResult r = solve_path_scaling(p);
    benchmark::DoNotOptimize(r.t.data());
  }
  state.SetLabel(std::to_string(p.s.size()) + " points, 7 rows");
}
BENCHMARK(BM_PathScaling)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  mrms::install_mujoco_handlers();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  return 0;
}
