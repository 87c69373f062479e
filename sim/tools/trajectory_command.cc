#include "sim/tools/trajectory_command.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "sim/render/plot.h"
#include "sim/tools/tool_common.h"
#include "sim/tools/trajectory_file.h"
#include "src/common/errors.h"
#include "src/common/utf8.h"
#include "src/metrics/iso15066.h"
#include "src/robot/trajectory_check.h"

namespace mrms::tools {

namespace fs = std::filesystem;

int run_trajectory_command(const TrajectoryArgs& a, const Robot& robot, const std::string& point, int argc, char** argv) {
  const auto t0 = std::chrono::steady_clock::now();
  check_utf8(a.out, "--out");
  std::vector<const BodyRegion*> regions;
  if (a.region.empty() || a.region == "all") {
    for (const auto& r : iso15066_body_regions()) regions.push_back(&r);
  } else {
    try {
      regions.push_back(&iso15066_body_region(a.region));
    } catch (const InputError& e) {
      throw InputError(std::string("--region: ") + e.what() + " (or all)");
    }
  }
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
    std::printf("results written to %s\n", out.string().c_str());
    if (!note.empty()) std::printf("note: %s\n", note.c_str());
  }
  if (!plots) return 0;
  // speed against the strictest limit of the permitted regions chosen; shaded where any of
  // them is exceeded
  render::ForceTimePlot p;
  p.x_label = "time [s]";
  p.y_label = "speed [m/s]";
  p.series.push_back({"speed of " + point, c.t_s, c.speed_mps});
  std::vector<double> strictest(c.t_s.size(), std::numeric_limits<double>::infinity());
  std::vector<char> any(c.t_s.size(), 0);
  std::string which;
  int permitted = 0;
  for (const auto& r : c.regions) {
    if (!r.region->transient_permitted) continue;
    ++permitted;
    which = std::string(r.region->name);
    for (size_t i = 0; i < c.t_s.size(); ++i) {
      strictest[i] = std::min(strictest[i], r.limit_mps[i]);
      any[i] = any[i] || r.violation[i];
    }
  }
  if (permitted > 0) {
    p.series.push_back({permitted == 1 ? "ISO/TS 15066 limit, " + which : "strictest ISO/TS 15066 limit of the regions",
                        c.t_s, strictest});
  }
  p.title = "Trajectory speed check (" + std::to_string(c.t_s.size()) + " samples)" +
            (permitted < static_cast<int>(c.regions.size()) ? "; skull and face permit no transient contact" : "");
  for (size_t i = 0; i < any.size(); ++i) {
    if (!any[i]) continue;
    if (i > 0 && any[i - 1]) {
      p.spans.back().x_end = c.t_s[i];
    } else {
      p.spans.push_back({c.t_s[i], c.t_s[i]});
    }
  }
  p.spans_label = "speed above the limit";
  try {
    render::write_force_time_plot(p, out / "trajectory_speed");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mrm: error: plot failed (results are written): %s\n", e.what());
    return kExitExternalTool;
  }
  return 0;
}

}  // namespace mrms::tools
