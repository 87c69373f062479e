#include "sim/report/trajectory_plot.h"

#include <algorithm>
#include <limits>
#include <vector>

namespace mrms::report {

render::ForceTimePlot trajectory_speed_plot(const TrajectoryCheck& c, const std::string& point) {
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
  return p;
}

}  // namespace mrms::report
