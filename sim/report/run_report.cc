#include "sim/report/run_report.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "sim/collide/rig.h"
#include "sim/render/offscreen_context.h"
#include "sim/render/plot.h"
#include "src/common/staged_output.h"
#include "sim/render/video_encoder.h"
#include "sim/report/replay_plots.h"
#include "sim/report/report_writer.h"
#include "src/common/build_info.h"
#include "src/common/errors.h"
#include "src/common/number_format.h"

namespace mrms::report {
namespace {

namespace fs = std::filesystem;
using collide::ReplayResult;
using collide::RowSpec;

std::string list(const std::vector<double>& v, const char* format = "%.4g") {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + formatted(format, v[i]);
  return s;
}

std::vector<std::pair<std::string, std::string>> parameters(const collide::ExperimentConfig& cfg,
                                                            const std::vector<RowSpec>& rows,
                                                            const collide::Table1& t, const RunDescription& d,
                                                            const ReportOptions& o) {
  std::vector<std::pair<std::string, std::string>> p;
  p.push_back({"experiment file", d.experiment_path});
  p.push_back({"scenario", d.scenario});
  std::vector<std::string> seen;
  for (const auto& r : rows) {
    if (std::find(seen.begin(), seen.end(), r.configuration) == seen.end()) {
      seen.push_back(r.configuration);
      const Eigen::VectorXd& q = cfg.postures.at(r.configuration);
      p.push_back({"posture " + r.configuration + " [rad]", list(std::vector<double>(q.data(), q.data() + q.size()))});
    }
  }
  for (const auto& [sc, v] : cfg.scenario_velocity_mps) p.push_back({"v_r scenario " + sc, fixed(1e3 * v, 0) + " mm/s"});
  p.push_back({"robot", d.robot_json});
  p.push_back({"striking point", cfg.strike.point + ", direction " + to_string(cfg.strike.direction_mode) + ", impactor R = " +
                                     significant(1e3 * cfg.strike.impactor_radius_m, 4) + " mm"});
  const auto& pc = cfg.pendulum;
  p.push_back({"pendulum", "L = " + significant(pc.length_m, 4) + " m; arm " + significant(pc.arm_mass_kg, 4) + " kg, load " +
                               significant(pc.load_mass_kg, 4) + " kg, sensor " + significant(pc.sensor_mass_kg, 4) + " kg, plate " +
                               significant(pc.plate_mass_kg, 4) + " kg (" + significant(1e3 * pc.plate_side_m, 4) + " mm square)"});
  p.push_back({"cover", t.cover_summary});
  p.push_back({"cover fitted on", cfg.cover.fitted_on.empty() ? std::string("none (not fitted)") : [&] {
                 std::string s;
                 for (const auto& f : cfg.cover.fitted_on) s += (s.empty() ? "" : ", ") + f;
                 return s;
               }()});
  p.push_back({"F/T sensor", significant(cfg.sensor.rate_hz, 4) + " Hz, Butterworth cut-off " + significant(cfg.sensor.filter_cutoff_hz, 4) +
                                 " Hz, phase " + significant(cfg.sensor.phase_s, 4) + " s"});
  p.push_back({"controller", "joint impedance K = [" + list(cfg.controller.stiffness_Nm_per_rad) +
                                 "] Nm/rad, damping ratio " + significant(cfg.controller.damping_ratio, 4) +
                                 (cfg.controller.feedforward ? ", feed-forward" : "") +
                                 (cfg.controller.clamp_torque ? ", torques clamped" : "")});
  p.push_back({"approach", "ramp " + significant(cfg.approach.acceleration_time_s, 4) + " s, cruise " +
                               significant(cfg.approach.cruise_time_s, 4) + " s, after contact " +
                               significant(cfg.approach.after_contact_s, 4) + " s"});
  p.push_back({"simulation", "time step " + significant(cfg.sim.timestep_s, 4) + " s, state log every " +
                                 significant(cfg.sim.state_log_interval_s, 4) + " s (every step within 1 mm of contact)"});
  p.push_back({"repetitions", std::to_string(d.run_options.repeat) +
                                  (d.run_options.perturb ? ", perturbed, seed " + std::to_string(d.run_options.seed)
                                                         : ", nominal")});
  if (o.clips)
    p.push_back({"clips", std::to_string(o.clip.width_px) + "x" + std::to_string(o.clip.height_px) + ", " +
                              significant(o.clip.fps, 4) + " fps, " + significant(o.clip.slow_motion_factor, 4) + "x slow motion from " +
                              significant(1e3 * o.clip.contact_margin_s, 4) + " ms before to " + significant(1e3 * o.clip.contact_margin_s, 4) +
                              " ms after contact; wide view, close-up of the contact, force trace"});
  return p;
}

std::vector<std::pair<std::string, std::string>> facts(const ReplayResult& r) {
  return {{"MRM at the striking point", fixed(r.mrm_kg, 3) + " kg"},
          {"m_u along the motion", fixed(r.reflected_mass_normal_kg, 3) + " kg"},
          {"pendulum effective mass", fixed(r.pendulum_effective_mass_kg, 3) + " kg"},
          {"TCP speed at first contact", fixed(1e3 * r.v_contact_mps, 1) + " mm/s"},
          {"first contact", fixed(1e3 * r.t_contact_s, 1) + " ms after start"},
          {"peak force, cover, full rate", fixed(r.peak_force_N, 1) + " N at " +
                                               formatted("%+.2f", 1e3 * (r.t_peak_s - r.t_contact_s)) + " ms"},
          {"peak force, F/T sensor, full rate", fixed(r.peak_sensor_N, 1) + " N"},
          {"peak force, F/T sensor, 300 Hz", fixed(r.peak_sensor_300hz_N, 1) + " N"},
          {"impact duration (first contact)", fixed(1e3 * r.impact_duration_s, 2) + " ms"},
          {"max cover compression", fixed(1e3 * r.max_penetration_m, 2) + " mm"},
          {"plate speed at the end", fixed(1e3 * r.pendulum_speed_after_mps, 0) + " mm/s"}};
}

// The paper's own reading of its Table I, next to the ratios its numbers give.
std::vector<std::string> paper_text_paragraphs(const collide::Table1& t) {
  std::string ratios;
  for (const auto& r : t.ratios)
    ratios += (ratios.empty() ? "" : ", ") + r.scenario + ": " + r.high + "/" + r.low + " = " + fixed(r.paper, 3) +
              ", i.e. " + r.low + " " + fixed(100.0 * (1.0 - 1.0 / r.paper), 0) + " % lower";
  if (ratios.empty()) return {};
  return {"The paper's text (Sec. V) calls the force differences between the postures \"approximately 20 % in (I) "
          "and 30 % in (II)\"; its Table I means give " + ratios + "."};
}

}  // namespace

std::vector<std::string> check_report_tools(ReportOptions* o) {
  std::vector<std::string> notes;
  std::vector<std::string> missing;
  if (o->clips && !render::offscreen_rendering_built())
    throw InputError("--render: this build has no off-screen renderer (configured with -DMRMS_WITH_RENDERING=OFF)");
  if (o->clips) {
    const render::ToolStatus enc = render::VideoEncoder::check_encoder_available();
    if (!enc.available) missing.push_back(enc.message);
  }
  if (o->plots || o->clips) {
    const render::ToolStatus plot = render::check_plotter_available();
    if (!plot.available) {
      if (o->clips || o->plots_required) {
        missing.push_back(plot.message);
      } else {
        o->plots = false;
        notes.push_back("plots not drawn: " + plot.message);
      }
    }
  }
  if (!missing.empty()) {
    std::string m = "--render needs ffmpeg and gnuplot before any simulation runs: ";
    for (std::size_t i = 0; i < missing.size(); ++i) m += (i ? "; " : "") + missing[i];
    throw InputError(m);
  }
  if (!o->clips) notes.push_back("no clips or stills: run collide with --render to make them");
  return notes;
}

std::vector<std::string> report_output_files(const std::vector<RowSpec>& rows, const ReportOptions& o) {
  std::vector<std::string> f;
  if (o.plots) {
    for (const auto& r : rows)
      for (const char* ext : {".png", ".svg"}) f.push_back(force_plot_stem(r) + ext);
    for (const char* ext : {".png", ".svg"}) f.push_back(bar_chart_stem() + ext);
  }
  if (o.clips) {
    for (const auto& r : rows) {
      f.push_back(clip_path(r));
      f.push_back(still_path(r));
    }
  }
  f.push_back("report.md");
  f.push_back("report.html");
  return f;
}

std::vector<ClipTiming> write_run_report(const fs::path& out, const collide::ExperimentConfig& cfg, const Robot& robot,
                                         const std::vector<RowSpec>& rows, const collide::Table1& table,
                                         const std::vector<ReplayResult>& runs, const RunDescription& desc,
                                         const ReportOptions& o, std::vector<std::string>* explain_timings) {
  MRMS_CHECK(runs.size() == rows.size() && table.rows.size() == rows.size(), "one replay and table row per row");
  std::vector<ClipTiming> timings;
  ReportInputs in;
  in.title = "Table I replay: scenario " + desc.scenario;
  in.table1_markdown = collide::table1_md(table);
  in.table1_paragraphs = paper_text_paragraphs(table);
  in.suite_version = mrms::suite_version();
  in.mujoco_version = mj_versionString();
  in.command_line = desc.command_line;
  in.notes = desc.notes;
  in.data_files = desc.data_files;
  in.parameters = parameters(cfg, rows, table, desc, o);

  if (o.plots) fs::create_directories(out / "plots");
  // the rigs the replays ran on (repetition 0's configuration), for the clips
  std::vector<collide::Rig> rigs;
  std::vector<ClipJob> jobs;
  if (o.clips) {
    rigs.reserve(rows.size());
    for (std::size_t i = 0; i < rows.size(); ++i) {
      double v_scale = 1.0;
      const collide::ExperimentConfig c =
          desc.run_options.perturb ? collide::perturbed_config(cfg, desc.run_options.seed, 0, &v_scale) : cfg;
      rigs.push_back(collide::build_rig(c, robot, cfg.postures.at(rows[i].configuration)));
    }
    for (std::size_t i = 0; i < rows.size(); ++i) {
      ClipJob j;
      j.rig = &rigs[i];
      j.run = &runs[i];
      j.caption.scenario = "scenario " + rows[i].scenario;
      j.caption.posture = rows[i].configuration;
      j.caption.speed = fixed(1e3 * runs[i].v_r_mps, 0) + " mm/s";
      const collide::TableRow& t = table.rows[i];
      if (std::isfinite(t.paper_force_N) && t.paper_force_N > 0.0) j.paper = PaperForce{t.paper_force_N, t.paper_sd_N};
      j.mp4 = out / clip_path(rows[i]);
      j.still_png = out / still_path(rows[i]);
      jobs.push_back(j);
    }
  }
  std::vector<ClipStats> clip_stats;
  if (o.clips) {
    fs::create_directories(out / "clips");
    fs::create_directories(out / "stills");
    clip_stats = render_replay_clips(jobs, o.clip, o.clip_threads);
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const RowSpec& row = rows[i];
    ReportRun rr;
    rr.row_name = row.name();
    rr.facts = facts(runs[i]);
    rr.warnings = runs[i].warnings;
    if (o.plots) {
      write_force_time_figure(runs[i], table.rows[i], out / force_plot_stem(row));
      rr.plot_png = force_plot_stem(row) + ".png";
      rr.plot_svg = force_plot_stem(row) + ".svg";
    }
    if (o.clips) {
      timings.push_back({row.name(), clip_stats[i].frames, clip_stats[i].wall_s});
      rr.clip_mp4 = clip_path(row);
      rr.still_png = still_path(row);
      rr.clip_width_px = o.clip.width_px;
      rr.clip_height_px = o.clip.height_px;
      rr.clip_frames = clip_stats[i].frames;
      rr.clip_fps = o.clip.fps;
    }
    in.runs.push_back(rr);
  }
  if (o.plots) {
    write_table1_figure(table, out / bar_chart_stem());
    in.bar_chart_png = bar_chart_stem() + ".png";
    in.bar_chart_svg = bar_chart_stem() + ".svg";
  }
  // the explanation's data files and the report appear together, when both are complete
  StagedFiles staged(out);
  {
    ExplainOptions eo = o.explain;
    eo.plots = eo.plots && o.plots;
    const Explanation ex = write_explanation(&staged, cfg, robot, eo);
    in.why = ex.section;
    for (const auto& f : ex.data_files) in.data_files.push_back(f);
    for (const auto& p : ex.parameters) in.parameters.push_back(p);
    if (explain_timings) *explain_timings = ex.timings;
  }
  staged.write("report.md", report_markdown(in));
  staged.write("report.html", report_html(in));
  staged.commit();
  return timings;
}

}  // namespace mrms::report
