#pragma once
// The speed plot of `mrm --trajectory`: the point's speed over time against the strictest
// ISO/TS 15066 transient limit of the regions checked that permit transient contact, shaded
// where any of them is exceeded (drawn with write_force_time_plot, sim/render/plot.h).

#include <string>

#include "sim/render/plot.h"
#include "src/robot/trajectory_check.h"

namespace mrms::report {

// The plot of check c at the point named point (for the legend). The limit series is
// absent when no region checked permits transient contact (skull, face); the title says
// when some do not.
render::ForceTimePlot trajectory_speed_plot(const TrajectoryCheck& c, const std::string& point);

}  // namespace mrms::report
