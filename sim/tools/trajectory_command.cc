#include "sim/tools/trajectory_command.h"

#include <chrono>
#include <cstdio>
#include <filesystem>

#include "sim/render/plot.h"
#include "sim/report/trajectory_plot.h"
#include "sim/tools/tool_common.h"
#include "sim/tools/trajectory_file.h"
#include "src/common/errors.h"
#include "src/common/utf8.h"
#include "src/metrics/iso15066.h"
#include "src/robot/trajectory_check.h"

namespace mrms::tools {

namespace fs = std::filesystem;

namespace {

// the regions of --region: one by its key, or every region ("all" or nothing)
std::vector<const BodyRegion*> regions_option(const std::string& region) {
  std::vector<const BodyRegion*> regions;
  if (region.empty() || region == "all") {
    for (const auto& r : iso15066_body_regions()) regions.push_back(&r);
  } else {
    try {
      regions.push_back(&iso15066_body_region(region));
    } catch (const InputError& e) {
      throw InputError(std::string("--region: ") + e.what() + " (or all)");
    }
  }
  return regions;
}

void print_trajectory_check(const TrajectoryCheck& c, const std::string& point, double check_s) {
  std::printf("%zu samples over %.3f s at %s; checked in %.3f s (%.0f samples/s)\n", c.t_s.size(),
              c.t_s.back() - c.t_s.front(), point.c_str(), check_s, c.t_s.size() / check_s);
  for (const auto& r : c.regions) {
    if (r.violations == 0) {
      std::printf("  %-16s PASS (speed at most %.3f of the limit)\n", std::string(r.region->name).c_str(), r.worst_ratio);
    } else {
      std::printf("  %-16s FAIL: %d samples above the limit, first at t = %.4f s%s\n", std::string(r.region->name).c_str(),
                  r.violations, r.first_violation_t_s,
                  r.region->transient_permitted ? "" : " (no transient contact permitted: any motion violates)");
    }
  }
  if (c.singular_samples > 0) std::printf("  note: %d samples are singular at the point\n", c.singular_samples);
}

}  // namespace

int run_trajectory_command(const TrajectoryArgs& a, const Robot& robot, const std::string& point, int argc, char** argv) {
  const auto t0 = std::chrono::steady_clock::now();
  check_utf8(a.out, "--out");
  const std::vector<const BodyRegion*> regions = regions_option(a.region);
  const PointOfInterest poi = robot.point(point);
  const fs::path out = a.out.empty() ? fs::path("results") / "trajectory" : fs::path(a.out);
  std::vector<std::string> names = {"trajectory.csv", "trajectory.json", "manifest.json"};
  bool plots = !a.no_plots;
  std::string note;
  if (plots) {
    const auto st = render::check_plotter_available();
    if (!st.available) plots = false, note = "plot not drawn: " + st.message;
  }
  if (plots) names.insert(names.end(), {"trajectory_speed.png", "trajectory_speed.svg"});
  for (const auto& n : names)
    if (!a.force && fs::exists(out / n))
      throw InputError("output file '" + (out / n).string() + "' exists; use --force to overwrite or choose --out");

  const JointTrajectory traj = load_trajectory(a.trajectory, robot);
  const auto c0 = std::chrono::steady_clock::now();
  const TrajectoryCheck c = check_trajectory(robot, poi, traj, regions, a.allow_outside_limits);
  const double check_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  write_output_files(out,
                     {{"trajectory.csv", trajectory_csv(c)},
                      {"trajectory.json", trajectory_json(c, a.trajectory, point)},
                      {"manifest.json", run_manifest_json("mrm", argc, argv, wall)}},
                     a.force);
  if (!a.quiet) {
    print_trajectory_check(c, point, check_s);
    std::printf("results written to %s\n", out.string().c_str());
    if (!note.empty()) std::printf("note: %s\n", note.c_str());
  }
  if (!plots) return 0;
  try {
    render::write_force_time_plot(report::trajectory_speed_plot(c, point), out / "trajectory_speed");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mrm: error: plot failed (results are written): %s\n", e.what());
    return kExitExternalTool;
  }
  return 0;
}

}  // namespace mrms::tools
