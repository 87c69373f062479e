#include "sim/report/identification_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <sstream>

#include "src/common/number_format.h"

namespace mrms::report {

std::string tornado_stem(const studies::SensitivityResult& s, size_t j) {
  std::string name = s.outputs[j];
  for (char& c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) c = '_';
  return "plots/tornado_" + name;
}

std::vector<std::string> write_tornado_charts(const std::filesystem::path& out, const studies::SensitivityResult& s,
                                              const render::PlotOutputOptions& options) {
  std::vector<std::string> pngs;
  if (s.oat.empty()) return pngs;
  std::filesystem::create_directories(out / "plots");
  for (size_t j = 0; j < s.outputs.size(); ++j) {
    render::TornadoChart c;
    const bool ratio = s.outputs[j].rfind("ratio", 0) == 0;
    c.title = "One at a time: " + (ratio ? s.outputs[j] + " (" + s.ratio_label + ", 300 Hz)" : "300 Hz peak " + s.outputs[j]);
    c.x_label = ratio ? s.ratio_label + " force ratio" : "peak force at 300 Hz [N]";
    c.nominal = s.y_nominal[j];
    std::vector<size_t> idx(s.oat.size());
    std::iota(idx.begin(), idx.end(), 0);
    auto span = [&](size_t i) { return std::fabs(s.oat[i].y_high[j] - s.oat[i].y_low[j]); };
    std::stable_sort(idx.begin(), idx.end(), [&](size_t a, size_t b) { return span(a) > span(b); });
    std::string missing;
    for (size_t i : idx) {
      // a run without cover contact (e.g. the hand reaching the pendulum first) has no peak
      if (std::isfinite(s.oat[i].y_low[j]) && std::isfinite(s.oat[i].y_high[j]))
        c.bars.push_back({s.oat[i].param, s.oat[i].y_low[j], s.oat[i].y_high[j]});
      else
        missing += (missing.empty() ? "" : ", ") + s.oat[i].param;
    }
    if (!missing.empty()) c.title += " (no contact at a range end: " + missing + ")";
    if (c.bars.empty()) continue;
    c.lines.push_back({"paper", s.y_paper[j]});
    render::PlotOutputOptions o = options;
    o.png_height_px = std::max(o.png_height_px, 200 + 44 * static_cast<int>(c.bars.size()));
    o.svg_height = std::max(o.svg_height, 150 + 30 * static_cast<int>(c.bars.size()));
    render::write_tornado_chart(c, out / tornado_stem(s, j), o);
    pngs.push_back(tornado_stem(s, j) + ".png");
  }
  return pngs;
}

namespace {
}  // namespace

std::string sensitivity_report_part(const studies::SensitivityResult& s, const std::vector<std::string>& tornado_pngs) {
  std::ostringstream o;
  o << "### Sensitivity of every unknown\n\n"
    << "Outputs: the emulated 300 Hz sensor peak of each Table I row and the " << s.ratio_label << " ratio per scenario. "
    << "Each documented unknown varies over its range (experiment file, `unknowns.ranges`, with sources). "
    << s.runs << " model runs (each all " << (s.outputs.size() - (s.outputs.size() > 4 ? 2 : 0))
    << " rows); one-at-a-time " << fixed(s.oat_wall_s, 1) << " s";
  if (!s.morris.empty())
    o << ", Morris (r = " << s.morris_trajectories << ", p = " << s.morris_levels << ", seed " << s.seed << ", "
      << s.morris_trajectories * (s.params.size() + 1) << " runs) " << fixed(s.morris_wall_s, 1) << " s";
  o << ".\n\n" << studies::sensitivity_md(s) << "\n";
  for (size_t j = 0; j < tornado_pngs.size(); ++j) o << "![tornado " << s.outputs[j] << "](" << tornado_pngs[j] << ")\n\n";
  return o.str();
}

std::string candidates_report_part(const std::vector<studies::FitResult>& fits, const collide::ExperimentConfig& cfg,
                                   const studies::FitOptions& opt) {
  std::ostringstream o;
  o << "### Candidate explanations (fits with held-out rows)\n\n"
    << "Each candidate fits its free parameters, bounded to their documented ranges, on the rows named; the other rows "
    << "are held out (evaluated once, after the fit). Optimiser: multi-start Nelder-Mead (NLopt LN_NELDERMEAD), "
    << opt.starts << " starts (the file's value and seeded uniform ones, seed " << opt.seed << "), at most "
    << opt.max_evals_per_start << " evaluations each; objective sum log(F_sim_300Hz / F_paper)^2 over the fit rows. "
    << "A value within 1 % of a range end is flagged AT BOUND (the search wanted to leave the documented range).\n\n"
    << studies::candidates_md(fits, cfg) << "\n";
  return o.str();
}

}  // namespace mrms::report
