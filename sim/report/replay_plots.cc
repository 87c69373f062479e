#include "sim/report/replay_plots.h"

#include <cmath>
#include <cstdio>

namespace mrms::report {
namespace {

std::string speed_text(double v_mps) {
  char b[32];
  std::snprintf(b, sizeof b, "%.0f mm/s", 1e3 * v_mps);
  return b;
}

}  // namespace

std::string force_plot_stem(const collide::RowSpec& row) {
  return "plots/force_" + row.scenario + "_" + row.configuration;
}

std::string bar_chart_stem() { return "plots/table1_peak_forces"; }

render::ForceTimePlot force_time_plot(const collide::ReplayResult& r, const collide::TableRow& row) {
  render::ForceTimePlot p;
  p.title = "Scenario " + row.scenario + ", " + row.configuration + ", v_r = " + speed_text(row.velocity_mps) +
            ": force at the plate";
  p.x_label = "time from first contact [ms]";
  p.y_label = "force [N]";
  // the window: first contact (or the peak, without one) with a lead and a trail
  const double t0 = r.contact ? r.t_contact_s : r.t_peak_s;
  const double t_begin = t0 - kPlotLeadS;
  const double t_end = t0 + r.impact_duration_s + kPlotTrailS;
  render::PlotSeries cover{"cover, full rate", {}, {}}, sensor{"F/T, full rate", {}, {}};
  for (const auto& s : r.series) {
    if (s.t_s < t_begin || s.t_s > t_end) continue;
    const double t_ms = 1e3 * (s.t_s - t0);
    cover.x.push_back(t_ms);
    cover.y.push_back(s.cover_force_N);
    sensor.x.push_back(t_ms);
    sensor.y.push_back(s.sensor_force_N);
  }
  // 300 Hz samples, one beyond each end so the line reaches the window's edges
  render::PlotSeries s300{"F/T, 300 Hz", {}, {}};
  const auto& smp = r.samples_300hz;
  for (std::size_t i = 0; i < smp.size(); ++i) {
    const bool next_inside = i + 1 < smp.size() && smp[i + 1].t_s >= t_begin;
    const bool prev_inside = i > 0 && smp[i - 1].t_s <= t_end;
    if ((smp[i].t_s >= t_begin || next_inside) && (smp[i].t_s <= t_end || prev_inside)) {
      s300.x.push_back(1e3 * (smp[i].t_s - t0));
      s300.y.push_back(smp[i].force_N);
    }
  }
  p.series = {cover, sensor, s300};
  char band[96], a[96], b[96];
  std::snprintf(band, sizeof band, "paper %.2f +- %.2f N", row.paper_force_N, row.paper_sd_N);
  p.bands = {{band, row.paper_force_N, row.paper_sd_N}};
  std::snprintf(a, sizeof a, "eq. (16), MRM %.2f kg", row.mrm_kg);
  std::snprintf(b, sizeof b, "eq. (16), m_u %.2f kg", row.m_u_kg);
  p.lines = {{a, row.predicted_force_mrm_N}, {b, row.predicted_force_mu_N}};
  return p;
}

render::BarChart table1_bar_chart(const collide::Table1& t) {
  render::BarChart c;
  c.title = "Table I: peak collision force, paper vs simulation vs eq. (16)";
  c.y_label = "peak force [N]";
  render::BarSeries paper{"paper (mean +- sd)", {}, {}}, sim{"sim, cover force", {}, {}},
      sim300{"sim, F/T 300 Hz", {}, {}}, mrm{"eq. (16), MRM", {}, {}}, mu{"eq. (16), m_u", {}, {}};
  bool repeats = false;
  for (const auto& r : t.rows) repeats = repeats || r.repeats > 1;
  for (const auto& r : t.rows) {
    c.groups.push_back(r.scenario + " " + r.configuration + " (" + speed_text(r.velocity_mps) + ")");
    paper.values.push_back(r.paper_force_N);
    paper.sd.push_back(r.paper_sd_N);
    sim.values.push_back(r.sim_peak_force_N);
    sim300.values.push_back(r.sim_peak_force_300hz_N);
    if (repeats) {
      sim.sd.push_back(r.repeats > 1 ? r.sim_peak_force_sd_N : NAN);
      sim300.sd.push_back(r.repeats > 1 ? r.sim_peak_force_300hz_sd_N : NAN);
    }
    mrm.values.push_back(r.predicted_force_mrm_N);
    mu.values.push_back(r.predicted_force_mu_N);
  }
  c.series = {paper, sim, sim300, mrm, mu};
  return c;
}

void write_force_time_figure(const collide::ReplayResult& r, const collide::TableRow& row,
                             const std::filesystem::path& stem) {
  render::write_force_time_plot(force_time_plot(r, row), stem);
}

void write_table1_figure(const collide::Table1& t, const std::filesystem::path& stem) {
  render::write_bar_chart(table1_bar_chart(t), stem);
}

}  // namespace mrms::report
