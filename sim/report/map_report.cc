#include "sim/report/map_report.h"

#include <mujoco/mujoco.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "sim/render/plot.h"
#include "src/common/build_info.h"
#include "src/common/errors.h"
#include "src/io/result_manifest.h"
#include "src/common/parse.h"
#include "src/common/sharded_table.h"
#include "src/common/staged_output.h"
#include "src/common/number_format.h"

namespace mrms::report {
namespace {

namespace fs = std::filesystem;
using studies::DirectionMapConfig;
using studies::Eq16Map;
using studies::MapDirection;
using studies::MapVerdict;
using studies::SimMapCsv;

std::string where(const MapDirection& d) {
  return "lat " + fixed(d.lat_deg, 0, NonFinite::kNotAvailable) + " deg, lon " + fixed(d.lon_deg, 0, NonFinite::kNotAvailable) + " deg (u = [" + fixed(d.u_W.x(), 2, NonFinite::kNotAvailable) +
         ", " + fixed(d.u_W.y(), 2, NonFinite::kNotAvailable) + ", " + fixed(d.u_W.z(), 2, NonFinite::kNotAvailable) + "], " +
         fixed(std::acos(std::clamp(d.u_W.x(), -1.0, 1.0)) * 180.0 / M_PI, 0, NonFinite::kNotAvailable) + " deg from +x0)";
}


bool sim_ok(const SimMapCsv& csv, size_t i, const studies::RatioRows& rr, bool leading) {
  if (studies::sim_number(csv, i, "rig_ok") != 1.0) return false;
  if (leading && (studies::sim_number(csv, i, "leading_ok_" + rr.low) != 1.0 || studies::sim_number(csv, i, "leading_ok_" + rr.high) != 1.0))
    return false;
  for (const auto& sc : rr.scenarios)
    for (const std::string& conf : {rr.low, rr.high})
      if (studies::sim_number(csv, i, sc + "_" + conf + "_ok") != 1.0) return false;
  return true;
}

std::vector<std::vector<double>> sim_values(const SimMapCsv& csv, const studies::RatioRows& rr, const std::string& prefix) {
  std::vector<std::vector<double>> v(csv.rows.size());
  for (size_t i = 0; i < csv.rows.size(); ++i)
    for (const auto& sc : rr.scenarios) v[i].push_back(studies::sim_number(csv, i, prefix + sc));
  return v;
}

}  // namespace

MapVerdict eq16_verdict(const Eq16Map& m, bool leading, double tol) {
  std::vector<MapDirection> dirs;
  std::vector<std::vector<double>> values;
  std::vector<bool> feasible;
  for (const auto& c : m.cells) {
    dirs.push_back(c.dir);
    values.push_back(c.ratio);
    feasible.push_back(c.rig_ok && (!leading || (c.lead_min.ok && c.lead_max.ok)));
  }
  return studies::map_verdict("eq. (16), point " + m.point.name + (leading ? ", rig and leading checks" : ", rig check only"),
                              dirs, values, feasible, m.rows, tol);
}

MapVerdict sim_verdict(const SimMapCsv& csv, const std::vector<MapDirection>& dirs, const studies::RatioRows& rr,
                       bool leading, double tol) {
  std::vector<bool> feasible;
  for (size_t i = 0; i < dirs.size(); ++i) feasible.push_back(sim_ok(csv, i, rr, leading));
  return studies::map_verdict(std::string("simulation, 300 Hz sensor") + (leading ? ", all checks" : ", rig and replay checks"),
                              dirs, sim_values(csv, rr, "ratio_300hz_"), feasible, rr, tol);
}

namespace {

std::vector<std::string> verdict_row(const MapVerdict& v, const studies::RatioRows& rr) {
  std::vector<std::string> r{v.what, std::to_string(v.directions)};
  for (size_t s = 0; s < rr.scenarios.size(); ++s) {
    r.push_back(fixed(v.ratio_at_x0[s], 3, NonFinite::kNotAvailable));
    r.push_back(fixed(v.max_ratio[s], 3, NonFinite::kNotAvailable) + (std::isnan(v.max_ratio[s]) ? "" : " at " + where(v.argmax[s])));
  }
  r.push_back(v.matches.empty() ? "none" : std::to_string(v.matches.size()) + ", e.g. " + where(v.matches.front()));
  return r;
}

// heat map of one value per direction of a lat-lon grid
render::HeatMap heat_map(const std::string& title, const std::string& value_label, const std::vector<MapDirection>& dirs,
                         const std::vector<double>& values, const std::vector<bool>& dimmed) {
  render::HeatMap h;
  h.title = title;
  h.x_label = "longitude (azimuth from +x0 about +z0) [deg]";
  h.y_label = "latitude (elevation) [deg]";
  h.value_label = value_label;
  for (const auto& d : dirs) {
    if (h.y.empty() || d.lat_deg != h.y.back()) h.y.push_back(d.lat_deg);
    if (h.y.size() == 1) h.x.push_back(d.lon_deg);
  }
  MRMS_CHECK(h.x.size() * h.y.size() == dirs.size(), "a lat-lon grid");
  h.values = values;
  h.dimmed = dimmed;
  h.markers.push_back({"+x0: our default direction (tool z at both postures)", 0.0, 0.0});
  return h;
}

}  // namespace

namespace {

// "I 1.223, II 1.440": the paper's ratio per scenario
std::string paper_ratios_text(const studies::RatioRows& rr) {
  std::string paper;
  for (size_t s = 0; s < rr.scenarios.size(); ++s)
    paper += (s ? ", " : "") + rr.scenarios[s] + " " + fixed(rr.paper_ratio[s], 3, NonFinite::kNotAvailable);
  return paper;
}

std::string map_intro(const std::string& paper, const studies::RatioRows& rr) {
  return
      "The paper measured " + rr.label() + " force ratios of " + paper +
      " (Table I means); the replay, striking along +x0 with the TCP, gives far less. This section asks which "
      "unknowns of the real experiment could make the postures differ as measured. The paper does not state the "
      "striking point or direction, so the first question is whether any direction or point would do it.";
}

// how the rig is turned for a direction and which checks a direction must pass
std::string rig_paragraph(const DirectionMapConfig& mc) {
  return
      "How the rig is turned for a direction u: the robot approaches on a straight line along u; the pendulum's hinge "
      "stays horizontal and perpendicular to the horizontal part of u, its plate normal follows u (the cover faces "
      "the approaching point), and the pivot is placed so that the pendulum hangs at rest with the cover centre "
      "touching the striking point at the contact posture. A direction is physically possible when (rig) it is "
      "within " + fixed(mc.max_elevation_deg, 0, NonFinite::kNotAvailable) +
      " deg of horizontal (a pendulum on a horizontal hinge cannot be struck from above or below), (leading) the "
      "named point is what touches the cover first - no other part of the robot's collision geometry in the plate's "
      "footprint lies more than " + fixed(1e3 * mc.leading_tolerance_m, 0, NonFinite::kNotAvailable) +
      " mm further along u - and, for the simulated map, (approach) the straight approach is reachable within the "
      "joint limits and the replay's contact checks pass. Faded cells fail a check.";
}

// the map of the simulation point (the first map when the point is not mapped)
const Eq16Map& sim_point_map(const DirectionMapConfig& mc, const std::vector<Eq16Map>& eq16) {
  const Eq16Map* tcp = &eq16.front();
  for (const auto& m : eq16)
    if (m.point.name == mc.sim_point) tcp = &m;
  return *tcp;
}

// what the reflected masses at the point say about Table I's ratio
std::string reflected_mass_paragraph(const Eq16Map& tcp_map) {
  const Eq16Map* tcp = &tcp_map;
  const studies::Eq16MapRow *x0 = nullptr, *best_mu = nullptr, *best_lin = nullptr;
  for (const auto& c : tcp->cells) {
    if (c.dir.lat_deg == 0.0 && c.dir.lon_deg == 0.0) x0 = &c;
    if (!best_mu || c.m_u_max_kg / c.m_u_min_kg > best_mu->m_u_max_kg / best_mu->m_u_min_kg) best_mu = &c;
    if (!best_lin || c.linear_ratio_fixed > best_lin->linear_ratio_fixed) best_lin = &c;
  }
  std::string s = "Reflected mass at point " + tcp->point.name + ": ";
  if (x0)
    s += "along +x0 m_u is " + fixed(x0->m_u_min_kg, 2, NonFinite::kNotAvailable) + " kg at " + tcp->rows.low + " and " + fixed(x0->m_u_max_kg, 2, NonFinite::kNotAvailable) +
         " kg at " + tcp->rows.high + " (ratio " + fixed(x0->m_u_max_kg / x0->m_u_min_kg, 3, NonFinite::kNotAvailable) + "), so even against an infinitely heavy target a "
         "linear cover's force ratio would be at most sqrt of that, " + fixed(std::sqrt(x0->m_u_max_kg / x0->m_u_min_kg), 3, NonFinite::kNotAvailable) + ". ";
  s += "Over the whole sphere the m_u ratio between the postures reaches " +
       fixed(best_mu->m_u_max_kg / best_mu->m_u_min_kg, 3, NonFinite::kNotAvailable) + " at " + where(best_mu->dir) + ": " +
       fixed(best_mu->m_u_min_kg, 2, NonFinite::kNotAvailable) + " vs " + fixed(best_mu->m_u_max_kg, 2, NonFinite::kNotAvailable) + " kg. With the pendulum's effective "
       "mass held at its +x0 value (" + fixed(tcp->m_pendulum_x0_kg, 2, NonFinite::kNotAvailable) + " kg) a linear cover's force ratio "
       "sqrt(mu_max / mu_min) stays at or below " + fixed(best_lin->linear_ratio_fixed, 3, NonFinite::kNotAvailable) + " in every direction (largest at " +
       where(best_lin->dir) + "): the struck mass caps the ratio.";
  return s;
}

// whether some direction of a map reproduces both ratios: with every check, and with the
// rig (and replay) checks only
struct MapMatches {
  bool any_match{false}, any_match_rig{false};  // eq. (16) maps
  bool sim_match{false}, sim_match_rig{false};  // the simulated map
};

// the verdict of every map, two rows each (all checks, fewer checks)
ReportTable verdict_table(const DirectionMapConfig& mc, const std::vector<Eq16Map>& eq16, const SimMapCsv* sim,
                          const std::vector<MapDirection>& sim_dirs, const std::string& paper, MapMatches* matches) {
  const studies::RatioRows& rr = eq16.front().rows;
  std::vector<std::string> head{"map", "directions counted"};
  for (const auto& sc : rr.scenarios) {
    head.push_back("ratio " + sc + " at +x0");
    head.push_back("max ratio " + sc + " (where)");
  }
  head.push_back("directions reproducing both paper ratios within " + fixed(mc.match_tolerance, 2, NonFinite::kNotAvailable));
  ReportTable t;
  t.caption = "Verdict of each map (ratio = " + rr.label() + " peak force; paper: " + paper + "):";
  t.rows.push_back(head);
  for (const auto& m : eq16) {
    t.rows.push_back(verdict_row(eq16_verdict(m, true, mc.match_tolerance), rr));
    t.rows.push_back(verdict_row(eq16_verdict(m, false, mc.match_tolerance), rr));
  }
  for (const auto& m : eq16) {
    matches->any_match = matches->any_match || !eq16_verdict(m, true, mc.match_tolerance).matches.empty();
    matches->any_match_rig = matches->any_match_rig || !eq16_verdict(m, false, mc.match_tolerance).matches.empty();
  }
  if (sim) {
    const MapVerdict sv = sim_verdict(*sim, sim_dirs, rr, true, mc.match_tolerance);
    const MapVerdict sv_rig = sim_verdict(*sim, sim_dirs, rr, false, mc.match_tolerance);
    t.rows.push_back(verdict_row(sv, rr));
    t.rows.push_back(verdict_row(sv_rig, rr));
    matches->sim_match = !sv.matches.empty();
    matches->sim_match_rig = !sv_rig.matches.empty();
  }
  return t;
}

// the simulation against eq. (16), direction by direction (empty when no replay passed)
std::string sim_against_eq16_paragraph(const SimMapCsv& sim, const std::vector<MapDirection>& sim_dirs,
                                       const studies::RatioRows& rr) {
  double worst = 0.0, sum = 0.0;
  int n = 0;
  for (size_t i = 0; i < sim_dirs.size(); ++i) {
    if (!sim_ok(sim, i, rr, false)) continue;
    for (const auto& sc : rr.scenarios) {
      for (const std::string& conf : {rr.low, rr.high}) {
        const double e = studies::sim_number(sim, i, sc + "_" + conf + "_peak_full_N") /
                             studies::sim_number(sim, i, sc + "_" + conf + "_eq16_mu_N") - 1.0;
        worst = std::max(worst, std::abs(e));
        sum += std::abs(e);
        ++n;
      }
    }
  }
  if (!n) return {};
  return "The simulation against eq. (16), direction by direction: over the " + std::to_string(n) +
         " replays that passed their checks, the full-rate cover peak differs from eq. (16) with m_u "
         "and the pendulum's effective mass by " + fixed(100 * sum / n, 1, NonFinite::kNotAvailable) + " % on average and at most " +
         fixed(100 * worst, 1, NonFinite::kNotAvailable) + " %" +
         (sum / n <= 0.05 && worst <= 0.15
              ? ", so the fast map is a faithful guide to the slow one."
              : ": the fast map shows where the ratio is large, but not the simulated forces to "
                "better than that (the controller, the approach and the 300 Hz sensor act in the "
                "simulation and not in eq. (16)).");
}

// the conclusion in plain words
std::string map_conclusion(const DirectionMapConfig& mc, const Eq16Map& tcp_map, const MapMatches& matches) {
  const Eq16Map* tcp = &tcp_map;
  const bool any_match = matches.any_match, any_match_rig = matches.any_match_rig;
  const bool sim_match = matches.sim_match, sim_match_rig = matches.sim_match_rig;
  std::string c;
  if (!any_match && !sim_match)
    c = "No striking direction the rig allows, at any of the mapped points of the hand and flange, reproduces both "
        "measured ratios: with the pendulum as modelled (" + fixed(tcp->m_pendulum_x0_kg, 2, NonFinite::kNotAvailable) +
        " kg effective at the plate) the largest ratios stay well below the paper's. The direction alone does not "
        "explain Table I; the struck mass, the cover's rate behaviour and the robot's own reaction are the remaining "
        "suspects (sensitivity and candidates below).";
  else
    c = "Some directions reproduce both measured ratios within " + fixed(mc.match_tolerance, 2, NonFinite::kNotAvailable) +
        " (see the table); whether the real experiment struck that way is not stated by the paper, so this is a "
        "candidate explanation, not a finding.";
  if (!any_match && any_match_rig)
    c += " Directions that would match exist only where another part of the hand, not the named point, would touch the "
         "cover first.";
  if (!sim_match && sim_match_rig)
    c += " In the simulated map, matching directions exist only where the leading-point check fails.";
  return c;
}

}  // namespace

ExplanationSection map_explanation(const DirectionMapConfig& mc, const std::vector<Eq16Map>& eq16, const SimMapCsv* sim,
                                   const std::vector<MapDirection>& sim_dirs, const std::vector<ReportFigure>& figures) {
  ExplanationSection w;
  MRMS_CHECK(!eq16.empty(), "at least one eq. (16) map");
  const studies::RatioRows& rr = eq16.front().rows;
  const std::string paper = paper_ratios_text(rr);
  w.intro.push_back(map_intro(paper, rr));
  ExplanationPart& p = w.direction_map;
  p.heading = "Direction and point map";
  p.paragraphs.push_back(rig_paragraph(mc));
  // what the maps show about Table I's ratio, at the TCP-like sim point
  const Eq16Map& tcp = sim_point_map(mc, eq16);
  p.paragraphs.push_back(reflected_mass_paragraph(tcp));
  MapMatches matches;
  p.tables.push_back(verdict_table(mc, eq16, sim, sim_dirs, paper, &matches));
  if (sim) {
    const std::string text = sim_against_eq16_paragraph(*sim, sim_dirs, rr);
    if (!text.empty()) p.paragraphs.push_back(text);
  }
  p.figures = figures;
  w.conclusion.push_back(map_conclusion(mc, tcp, matches));
  return w;
}

std::vector<ReportFigure> draw_map_figures(const fs::path& root, const DirectionMapConfig& mc, const std::vector<Eq16Map>& eq16,
                                           const SimMapCsv* sim_csv, const std::vector<MapDirection>& sim_dirs) {
  MRMS_CHECK(!eq16.empty(), "at least one eq. (16) map");
  const studies::RatioRows& rr = eq16.front().rows;
  const bool have_sim = sim_csv != nullptr;
  std::vector<ReportFigure> figures;
  fs::create_directories(root / "plots");
  auto draw = [&](render::HeatMap h, const std::string& stem, const std::string& caption) {
    render::write_heat_map(h, root / stem);
    figures.push_back({caption, stem + ".png", stem + ".svg"});
  };
  for (const auto& m : eq16) {
    std::vector<MapDirection> dirs;
    std::vector<bool> dim;
    for (const auto& c : m.cells) {
      dirs.push_back(c.dir);
      dim.push_back(!(c.rig_ok && c.lead_min.ok && c.lead_max.ok));
    }
    for (size_t s = 0; s < rr.scenarios.size(); ++s) {
      std::vector<double> v;
      for (const auto& c : m.cells) v.push_back(c.ratio[s]);
      render::HeatMap h = heat_map("Eq. (16) force ratio " + rr.label("/") + ", scenario " + rr.scenarios[s] + ", point " +
                                       m.point.name + " (faded: not possible)",
                                   rr.label() + " peak force", dirs, v, dim);
      h.contour_levels = {rr.paper_ratio[s]};
      h.contour_labels = {"paper's ratio " + fixed(rr.paper_ratio[s], 3, NonFinite::kNotAvailable)};
      draw(h, "plots/map_eq16_" + m.point.name + "_" + rr.scenarios[s],
           "Eq. (16) force ratio, scenario " + rr.scenarios[s] + ", point " + m.point.name);
    }
    if (m.point.name == mc.sim_point) {
      std::vector<double> v;
      for (const auto& c : m.cells) v.push_back(c.m_u_max_kg / c.m_u_min_kg);
      render::HeatMap h = heat_map("Reflected-mass ratio m_u(" + rr.high + ")/m_u(" + rr.low + "), point " + m.point.name + ", whole sphere",
                                   "m_u ratio", dirs, v, {});
      draw(h, "plots/map_mu_ratio_" + m.point.name, "Reflected-mass ratio between the postures, point " + m.point.name);
    }
  }
  if (have_sim) {
    std::vector<bool> dim;
    for (size_t i = 0; i < sim_dirs.size(); ++i) dim.push_back(!sim_ok(*sim_csv, i, rr, true));
    const auto values = sim_values(*sim_csv, rr, "ratio_300hz_");
    for (size_t s = 0; s < rr.scenarios.size(); ++s) {
      // a direction whose replays failed a check (no contact, the hand touching the
      // pendulum, an unstable run) has no meaningful ratio: blank, and out of the colour range
      std::vector<double> v;
      for (size_t i = 0; i < values.size(); ++i) v.push_back(sim_ok(*sim_csv, i, rr, false) ? values[i][s] : NAN);
      render::HeatMap h = heat_map("Simulated ratio " + rr.label("/") + " (300 Hz), scenario " + rr.scenarios[s] + ", point " +
                                       mc.sim_point + " (blank: no valid replay; faded: point not leading)",
                                   rr.label() + " peak force", sim_dirs, v, dim);
      h.contour_levels = {rr.paper_ratio[s]};
      h.contour_labels = {"paper's ratio " + fixed(rr.paper_ratio[s], 3, NonFinite::kNotAvailable)};
      draw(h, "plots/map_sim_" + rr.scenarios[s], "Simulated force ratio (300 Hz), scenario " + rr.scenarios[s]);
    }
  }
  return figures;
}

namespace {
nlohmann::json verdict_json(const MapVerdict& v, const studies::RatioRows& rr) {
  nlohmann::json j;
  j["what"] = v.what;
  j["directions"] = v.directions;
  nlohmann::json per = nlohmann::json::array();
  for (size_t s = 0; s < rr.scenarios.size(); ++s) {
    per.push_back({{"scenario", rr.scenarios[s]},
                   {"paper_ratio", rr.paper_ratio[s]},
                   {"max_ratio", v.max_ratio[s]},
                   {"max_at_lat_deg", v.argmax[s].lat_deg},
                   {"max_at_lon_deg", v.argmax[s].lon_deg},
                   {"ratio_at_x0", v.ratio_at_x0[s]}});
  }
  j["scenarios"] = per;
  nlohmann::json m = nlohmann::json::array();
  for (const auto& d : v.matches) m.push_back({{"lat_deg", d.lat_deg}, {"lon_deg", d.lon_deg}});
  j["directions_reproducing_both_ratios"] = m;
  return j;
}
}  // namespace

std::vector<MapDirection> check_sim_dirs(const SimMapCsv& csv, const std::vector<MapDirection>& dirs) {
  if (csv.rows.size() != dirs.size())
    throw InputError("simulated map: expected " + std::to_string(dirs.size()) + " directions from the map config, got " +
                     std::to_string(csv.rows.size()));
  for (size_t i = 0; i < dirs.size(); ++i) {
    if (std::abs(studies::sim_number(csv, i, "lat_deg") - dirs[i].lat_deg) > 1e-9 ||
        std::abs(studies::sim_number(csv, i, "lon_deg") - dirs[i].lon_deg) > 1e-9)
      throw InputError("simulated map: direction " + std::to_string(i) + " is not the map config's grid");
  }
  return dirs;
}

std::string map_summary_json(const collide::ExperimentConfig& cfg, const DirectionMapConfig& mc,
                             const std::vector<Eq16Map>& eq16, const SimMapCsv* sim,
                             const std::vector<MapDirection>& sim_dirs) {
  const studies::RatioRows rr = studies::ratio_rows(cfg);
  nlohmann::json summary;
  summary["map_config"] = nlohmann::json::parse(studies::to_json_line(mc));
  summary["experiment"] = fs::path(cfg.source).filename().string();
  nlohmann::json verdicts = nlohmann::json::array();
  for (const auto& m : eq16) {
    verdicts.push_back(verdict_json(eq16_verdict(m, true, mc.match_tolerance), rr));
    verdicts.push_back(verdict_json(eq16_verdict(m, false, mc.match_tolerance), rr));
  }
  if (sim) {
    verdicts.push_back(verdict_json(sim_verdict(*sim, sim_dirs, rr, true, mc.match_tolerance), rr));
    verdicts.push_back(verdict_json(sim_verdict(*sim, sim_dirs, rr, false, mc.match_tolerance), rr));
  }
  summary["verdicts"] = verdicts;
  return summary.dump(2) + "\n";
}

std::vector<std::pair<std::string, std::string>> map_parameters(const collide::ExperimentConfig& cfg,
                                                                const DirectionMapConfig& mc, size_t eq16_directions,
                                                                size_t sim_directions) {
  const studies::RatioRows rr = studies::ratio_rows(cfg);
  std::vector<std::pair<std::string, std::string>> p = {
      {"experiment file", cfg.source},
      {"map file", mc.source},
      {"eq. (16) grid", std::to_string(mc.eq16_latitudes) + " latitudes x " + std::to_string(mc.eq16_longitudes) +
                            " longitudes = " + std::to_string(eq16_directions) + " directions"},
      {"simulated grid", std::to_string(mc.sim_latitudes) + " x " + std::to_string(mc.sim_longitudes) + " = " +
                             std::to_string(sim_directions) + " directions in |lat| <= " + fixed(mc.max_elevation_deg, 0, NonFinite::kNotAvailable) +
                             " deg, x " + std::to_string(2 * rr.scenarios.size()) + " Table I rows"}};
  for (const auto& pt : mc.points) p.push_back({"point " + pt.name, pt.point + ": " + pt.note});
  return p;
}

std::vector<Eq16Map> compute_eq16_maps(const collide::ExperimentConfig& cfg, const Robot& robot,
                                       const DirectionMapConfig& mc, const std::vector<studies::MapPoint>& points,
                                       const std::vector<MapDirection>& fine) {
  std::vector<Eq16Map> eq16;
  for (const auto& p : points)
    eq16.push_back(studies::compute_eq16_map(cfg, robot, p, fine, mc.max_elevation_deg, mc.leading_tolerance_m));
  return eq16;
}

SimMapPart simulate_map_part(const collide::ExperimentConfig& cfg, const Robot& robot, const DirectionMapConfig& mc,
                             const studies::RatioRows& rr, const std::string& header_json,
                             const studies::SimMapOptions& so) {
  const std::vector<MapDirection> sim_dirs = studies::band_grid(mc.sim_latitudes, mc.sim_longitudes, mc.max_elevation_deg);
  const auto t0 = std::chrono::steady_clock::now();
  const auto rows = studies::compute_sim_map(cfg, robot, mc, sim_dirs, so);
  SimMapPart part;
  part.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  part.directions = rows.size();
  part.csv = studies::sim_map_csv(rows, rr, header_json, static_cast<int>(sim_dirs.size()), so.shard, so.shard_count);
  return part;
}

DirectionMaps compute_direction_maps(const collide::ExperimentConfig& cfg, const Robot& robot,
                                     const DirectionMapConfig& mc, const studies::RatioRows& rr,
                                     const std::string& header_json, const std::vector<std::string>& merge,
                                     bool simulate, const studies::SimMapOptions& so) {
  DirectionMaps maps;
  maps.sim_dirs = studies::band_grid(mc.sim_latitudes, mc.sim_longitudes, mc.max_elevation_deg);
  // the simulated map: merged parts or a full run, both through the same CSV text
  if (!merge.empty()) {
    std::vector<SimMapCsv> parts;
    for (const auto& f : merge) {
      parts.push_back(studies::read_sim_map_csv(f));
      // a part (N > 1) is one file renamed into place whole; a complete map_sim.csv comes
      // from its result folder, which must be complete
      if (parts.back().shard_count == 1) io::check_result_file(f, "--merge input");
    }
    maps.sim = studies::merge_sim_map_parts(parts);
    if (maps.sim.header_json != header_json)
      throw InputError("--merge: the parts come from another map config, experiment or robot than this run's");
    maps.have_sim = true;
  } else if (simulate) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto rows = studies::compute_sim_map(cfg, robot, mc, maps.sim_dirs, so);
    maps.sim_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    maps.sim = studies::parse_sim_map_csv(studies::sim_map_csv(rows, rr, header_json, static_cast<int>(maps.sim_dirs.size())),
                                          "simulated map");
    maps.have_sim = true;
  }
  if (maps.have_sim) {
    check_sim_dirs(maps.sim, maps.sim_dirs);
    studies::check_sim_map_columns(maps.sim, rr);
  }
  // the eq. (16) maps, one per point
  maps.fine = studies::sphere_grid(mc.eq16_latitudes, mc.eq16_longitudes);
  maps.eq16 = compute_eq16_maps(cfg, robot, mc, mc.points, maps.fine);
  return maps;
}

void write_direction_map_folder(const fs::path& dir, const collide::ExperimentConfig& cfg, const DirectionMapConfig& mc,
                                const DirectionMaps& maps, bool plots, const std::string& command_line) {
  const SimMapCsv* sim = maps.have_sim ? &maps.sim : nullptr;
  std::vector<ReportFigure> figures;
  std::vector<std::string> files;
  for (const auto& m : maps.eq16) {
    const std::string name = "map_eq16_" + m.point.name + ".csv";
    write_text(dir / name, studies::eq16_map_csv(m));
    files.push_back(name);
  }
  if (sim) {
    write_text(dir / "map_sim.csv", studies::sim_map_csv_text(*sim));
    files.push_back("map_sim.csv");
  }
  if (plots) figures = draw_map_figures(dir, mc, maps.eq16, sim, maps.sim_dirs);
  write_text(dir / "summary.json", map_summary_json(cfg, mc, maps.eq16, sim, maps.sim_dirs));
  files.push_back("summary.json");
  files.push_back("manifest.json");  // the caller's commit writes it
  ReportInputs in;
  in.title = "Why the replay differs from Table I: direction and point map";
  in.suite_version = mrms::suite_version();
  in.mujoco_version = mj_versionString();
  in.command_line = command_line;
  in.data_files = files;
  in.why = map_explanation(mc, maps.eq16, sim, maps.sim_dirs, figures);
  in.parameters = map_parameters(cfg, mc, maps.fine.size(), maps.sim_dirs.size());
  if (!plots) in.notes.push_back("maps not drawn (--no-plots)");
  if (!sim) in.notes.push_back("no simulated map (--no-sim): eq. (16) maps only");
  write_text(dir / "report.md", report_markdown(in));
  write_text(dir / "report.html", report_html(in));
}

}  // namespace mrms::report
