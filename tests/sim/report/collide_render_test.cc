// End-to-end tests of `collide --render`: the clips decode with the frame count, size, codec
// and duration the clip timeline predicts; the peak stills show the robot and the pendulum
// where the camera projection puts them; the plots are valid images; every link of the
// report resolves; it all works without DISPLAY; missing programs and existing outputs are
// refused before any simulation, writing nothing.
//
// `ctest -L report` selects these tests (tests/CMakeLists.txt labels them by folder).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <string>

#include "sim/collide/table1.h"
#include "sim/render/free_camera.h"
#include "sim/render/subprocess.h"
#include "sim/report/clip_frame.h"
#include "sim/report/replay_clip.h"
#include "sim/report/replay_plots.h"
#include "tests/sim/render/png_check.h"
#include "tests/support/tool_run.h"

namespace {

namespace fs = std::filesystem;
using mrms::render::ProcessExit;
using mrms::render::run_process;

std::string collide_bin() {
  const char* d = std::getenv("MRMS_BIN_DIR");
  return fs::absolute(fs::path(d ? d : ".") / "collide").string();
}

std::string read(const fs::path& p) { return mrms::testing::read_file(p); }
fs::path fresh_dir(const std::string& name) { return mrms::testing::fresh_temp_dir("collide_render_test_" + name); }

// collide with an environment: "env -u DISPLAY [VAR=...] collide args" (no shell)
ProcessExit collide(const std::vector<std::string>& env, const std::vector<std::string>& args) {
  std::vector<std::string> argv = {"/usr/bin/env", "-u", "DISPLAY", "-u", "WAYLAND_DISPLAY"};
  argv.insert(argv.end(), env.begin(), env.end());
  argv.push_back(collide_bin());
  argv.insert(argv.end(), args.begin(), args.end());
  return run_process(argv);
}

// RGB pixels of a PNG decoded by ffmpeg (independent of the libpng writer)
struct Rgb {
  int width{0}, height{0};
  std::string bytes;
  const unsigned char* at(int x, int y) const {
    return reinterpret_cast<const unsigned char*>(bytes.data()) + 3 * (static_cast<std::size_t>(y) * width + x);
  }
};
Rgb decode_png(const fs::path& png, int width, int height) {
  const fs::path raw = png.string() + ".rgb";
  const ProcessExit e = run_process({"ffmpeg", "-v", "error", "-y", "-i", png.string(), "-f", "rawvideo", "-pix_fmt",
                                     "rgb24", raw.string()});
  EXPECT_TRUE(e.succeeded()) << e.stderr_text;
  Rgb img{width, height, read(raw)};
  fs::remove(raw);
  EXPECT_EQ(img.bytes.size(), 3u * width * height);
  return img;
}

// Fraction of pixels in the (2h+1)^2 window around p that satisfy is_colour.
template <class Pred>
double fraction_near(const Rgb& img, const std::array<double, 2>& p, int h, Pred is_colour) {
  int hits = 0, total = 0;
  for (int y = static_cast<int>(p[1]) - h; y <= static_cast<int>(p[1]) + h; ++y)
    for (int x = static_cast<int>(p[0]) - h; x <= static_cast<int>(p[0]) + h; ++x) {
      if (x < 0 || y < 0 || x >= img.width || y >= img.height) continue;
      ++total;
      const unsigned char* c = img.at(x, y);
      if (is_colour(c[0], c[1], c[2])) ++hits;
    }
  return total ? static_cast<double>(hits) / total : 0.0;
}

// The rig's colours under the renderer's lighting: the pendulum is orange (0.85 0.45 0.10),
// the cover blue (0.10 0.35 0.80), the robot's links mid-grey (0.62 0.65 0.70, replay_clip.cc)
// and the background/floor near-white (>= 0.84). Thresholds leave room for shading.
bool orange(int r, int g, int b) { return r > g + 40 && g > b + 20; }
bool blue(int r, int g, int b) { return b > r + 60 && b > g + 20; }
bool robot_grey(int r, int g, int b) {
  return std::abs(r - g) < 30 && b >= r - 10 && b - r < 50 && r + g + b < 3 * 200 && r + g + b > 3 * 50;
}

// The clip options of the test runs: the default frame size (the layout and the projections
// the checks use) at a third of the default frame rate. The frame rate only spaces the
// frames in time (clip_timeline.h); a third of the frames keeps the test cheap for CI.
constexpr double kTestFps = 10.0;
const std::vector<std::string> kCheapRender = {"--scenario", "I", "--render", "--fps", "10", "--explain", "none",
                                               "--quiet"};
mrms::report::ClipOptions test_clip_options() {
  mrms::report::ClipOptions o;  // the tool's defaults: 1280x480, 20x slow motion
  o.fps = kTestFps;
  return o;
}
std::vector<std::string> cheap_render(std::vector<std::string> more) {
  std::vector<std::string> a = kCheapRender;
  a.insert(a.end(), more.begin(), more.end());
  return a;
}

// One `collide --scenario I --render` run, checked by the helpers below. ctest runs every
// test in its own process, so the checks share one test to render the clips once.
struct RenderRun {
  fs::path out;
  ProcessExit run;
  mrms::collide::ExperimentConfig cfg;
  mrms::Robot robot;
  // the same replays in process, for the expected timeline and the camera
  mrms::collide::ReplayResult replay(const std::string& conf) const {
    return mrms::collide::run_replay(cfg, robot, cfg.postures.at(conf), cfg.scenario_velocity_mps.at("I"));
  }
};

void RunsWithoutDisplay(const RenderRun& R) {
  for (const char* f : {"table1.json", "report.md", "report.html", "clips/I_q_min.mp4", "clips/I_q_max.mp4",
                        "stills/I_q_min_peak.png", "stills/I_q_max_peak.png", "plots/force_I_q_min.png",
                        "plots/force_I_q_max.svg", "plots/table1_peak_forces.png"})
    EXPECT_TRUE(fs::exists(R.out / f)) << f;
  // no staging leftovers
  for (const auto& e : fs::recursive_directory_iterator(R.out))
    EXPECT_NE(e.path().filename().string()[0], '.') << e.path();
}

void ClipsDecodeWithTheTimelinesFrameCount(const RenderRun& R) {
  const mrms::report::ClipOptions o = test_clip_options();
  for (const char* conf : {"q_min", "q_max"}) {
    const auto r = R.replay(conf);
    const std::size_t expected = mrms::report::replay_timeline(r, o).size();
    // slow motion makes the clip much longer than the simulated span in real time
    const double t_span_s = r.states.back().t_s - r.states.front().t_s;
    EXPECT_GT(static_cast<double>(expected), 1.5 * t_span_s * o.fps) << conf;
    const fs::path clip = R.out / ("clips/I_" + std::string(conf) + ".mp4");
    const ProcessExit probe = run_process({"ffprobe", "-v", "error", "-select_streams", "v:0", "-count_frames",
                                           "-show_streams", "-of", "json", clip.string()});
    ASSERT_TRUE(probe.succeeded()) << probe.stderr_text;
    const nlohmann::json v = nlohmann::json::parse(probe.stdout_text).at("streams").at(0);
    EXPECT_EQ(v.at("codec_name"), "h264");
    EXPECT_EQ(v.at("pix_fmt"), "yuv420p");
    EXPECT_EQ(v.at("width"), 1280);
    EXPECT_EQ(v.at("height"), 480);
    EXPECT_EQ(v.at("r_frame_rate"), "10/1");
    EXPECT_EQ(std::stoul(v.at("nb_read_frames").get<std::string>()), expected) << conf;
    // the container rounds to its time base, far below one frame
    EXPECT_NEAR(std::stod(v.at("duration").get<std::string>()), expected / o.fps, 0.5 / o.fps) << conf;
  }
}

void StillsShowRobotAndPendulumWhereTheCameraProjectsThem(const RenderRun& R) {
  const mrms::report::ClipOptions o;
  for (const char* conf : {"q_min", "q_max"}) {
    const auto r = R.replay(conf);
    const mrms::collide::Rig rig = mrms::collide::build_rig(R.cfg, R.robot, R.cfg.postures.at(conf));
    // the wide view is the left half of the composite (clip_frame.h): 640x480 at the origin
    const mrms::report::ClipLayout layout = mrms::report::clip_layout(o.width_px, o.height_px);
    ASSERT_EQ(layout.wide.width_px, 640);
    ASSERT_EQ(layout.wide.height_px, 480);
    const mrms::render::FreeCamera cam = mrms::report::replay_camera(rig, r, 640.0 / 480.0);
    const fs::path still = R.out / ("stills/I_" + std::string(conf) + "_peak.png");
    const auto header = mrms::render::testing::read_png_header(still);
    ASSERT_TRUE(header.valid) << header.error;
    ASSERT_EQ(header.width, 1280u);
    ASSERT_EQ(header.height, 480u);
    const Rgb img = decode_png(still, 1280, 480);
    const auto project = [&](const Eigen::Vector3d& p_W) {
      const auto px = mrms::render::project_to_pixel(cam, {p_W.x(), p_W.y(), p_W.z()}, 640, 480);
      EXPECT_TRUE(px.has_value());
      EXPECT_GE((*px)[0], 0.0);
      EXPECT_LT((*px)[0], 640.0);
      EXPECT_GE((*px)[1], 0.0);
      EXPECT_LT((*px)[1], 480.0);
      return px.value_or(std::array<double, 2>{0, 0});
    };
    // at the peak the pendulum has barely moved: its load hangs where the rig put it
    const Eigen::Vector3d load_W = r.p_contact_W + r.u_W * (R.cfg.pendulum.plate_thickness_m +
                                                            R.cfg.cover.thickness_m + R.cfg.pendulum.sensor_thickness_m +
                                                            R.cfg.pendulum.load_radius_m);
    EXPECT_GT(fraction_near(img, project(load_W), 4, orange), 0.5) << conf << " pendulum load";
    // the cover: just beyond the contact point along u (blue face, seen obliquely)
    EXPECT_GT(fraction_near(img, project(r.p_contact_W + 0.005 * r.u_W), 3, blue), 0.3) << conf << " cover";
    // the robot: around the midpoints of its links (between consecutive joint origins)
    mjData* d = mj_makeData(rig.model.get());
    for (int i = 0; i < rig.robot_dof; ++i) d->qpos[i] = r.q_contact[i];
    mj_kinematics(rig.model.get(), d);
    int robot_hits = 0;
    for (int b = 2; b <= 6; ++b) {
      const Eigen::Vector3d mid_W = 0.5 * (Eigen::Map<Eigen::Vector3d>(d->xpos + 3 * b) +
                                           Eigen::Map<Eigen::Vector3d>(d->xpos + 3 * (b + 1)));
      if (fraction_near(img, project(mid_W), 3, robot_grey) > 0.5) ++robot_hits;
    }
    mj_deleteData(d);
    EXPECT_GE(robot_hits, 4) << conf << " robot links";
    // negative control: no pendulum orange at the robot base, no robot far above the pivot
    EXPECT_LT(fraction_near(img, project(Eigen::Vector3d(0, 0, 0.05)), 6, orange), 0.05) << conf;
    EXPECT_LT(fraction_near(img, project(rig.pivot_W + Eigen::Vector3d(0, 0, 0.12)), 6, robot_grey), 0.2) << conf;
  }
}

// The close-up (right half, upper part) shows the striking sphere (red) and the cover (blue)
// where its camera projects them; the wide view's cover is a few pixels, the close-up's many.
void CloseUpShowsTheContact(const RenderRun& R) {
  const mrms::report::ClipOptions o;
  const mrms::report::ClipLayout layout = mrms::report::clip_layout(o.width_px, o.height_px);
  const auto r = R.replay("q_min");
  const mrms::collide::Rig rig = mrms::collide::build_rig(R.cfg, R.robot, R.cfg.postures.at("q_min"));
  const double aspect = static_cast<double>(layout.close_up.width_px) / layout.close_up.height_px;
  const mrms::render::FreeCamera cam = mrms::report::close_up_camera(rig, r, aspect);
  const Rgb img = decode_png(R.out / "stills/I_q_min_peak.png", o.width_px, o.height_px);
  const auto in_close_up = [&](const Eigen::Vector3d& p_W) {
    const auto px = mrms::render::project_to_pixel(cam, {p_W.x(), p_W.y(), p_W.z()}, layout.close_up.width_px,
                                                   layout.close_up.height_px);
    EXPECT_TRUE(px.has_value());
    const std::array<double, 2> p = px.value_or(std::array<double, 2>{0, 0});
    return std::array<double, 2>{p[0] + layout.close_up.left_px, p[1] + layout.close_up.top_px};
  };
  const double R_m = R.cfg.strike.impactor_radius_m;
  const auto red = [](int r_, int g_, int b_) { return r_ > g_ + 50 && r_ > b_ + 50; };
  // the sphere's centre, half a radius behind the surface it presses into
  EXPECT_GT(fraction_near(img, in_close_up(r.p_contact_W - 1.5 * R_m * r.u_W), 6, red), 0.5) << "sphere";
  // the cover, a few mm beyond the contact point along the strike, above the sphere's top
  EXPECT_GT(fraction_near(img, in_close_up(r.p_contact_W + 0.004 * r.u_W + Eigen::Vector3d(0, 0, 1.3 * R_m)), 4, blue),
            0.5)
      << "cover";
}

// A second run with one thread: clips and stills are the same bytes as with two.
void ClipBytesDoNotDependOnTheThreadCount(const RenderRun& R) {
  const fs::path one = fresh_dir("one_thread");
  const ProcessExit e = collide({}, cheap_render({"--threads", "1", "--out", one.string()}));
  ASSERT_TRUE(e.succeeded()) << e.stderr_text;
  for (const char* f : {"clips/I_q_min.mp4", "clips/I_q_max.mp4", "stills/I_q_min_peak.png", "stills/I_q_max_peak.png"})
    EXPECT_TRUE(read(one / f) == read(R.out / f)) << f << " differs between --threads 1 and 2";
  fs::remove_all(one);
}

void PlotsAreValidImages(const RenderRun& R) {
  for (const std::string stem : {"plots/force_I_q_min", "plots/force_I_q_max", "plots/table1_peak_forces"}) {
    const auto h = mrms::render::testing::read_png_header(R.out / (stem + ".png"));
    EXPECT_TRUE(h.valid) << stem << ": " << h.error;
    EXPECT_EQ(h.width, 1200u);
    EXPECT_EQ(h.height, 750u);
    const std::string svg = read(R.out / (stem + ".svg"));
    EXPECT_NE(svg.find("<svg"), std::string::npos) << stem;
    EXPECT_NE(svg.find("</svg>"), std::string::npos) << stem;
  }
}

void ReportLinksResolve(const RenderRun& R) {
  const std::string md = read(R.out / "report.md");
  const std::regex link(R"(\]\(([^)]+)\))");
  int links = 0;
  for (auto it = std::sregex_iterator(md.begin(), md.end(), link); it != std::sregex_iterator(); ++it, ++links)
    EXPECT_TRUE(fs::exists(R.out / (*it)[1].str())) << (*it)[1].str();
  // table1 (6 results files per row pair + manifest), 2 plots + 2 SVG, 2 stills, 2 clips, bar chart + SVG
  EXPECT_GE(links, 20);
  const std::string html = read(R.out / "report.html");
  const std::regex ref(R"re((?:src|href|poster)="([^"]+)")re");
  int refs = 0;
  for (auto it = std::sregex_iterator(html.begin(), html.end(), ref); it != std::sregex_iterator(); ++it, ++refs)
    EXPECT_TRUE(fs::exists(R.out / (*it)[1].str())) << (*it)[1].str();
  // each clip is a <video> (poster: the still, <source>, a fallback link) where report.md has
  // the still and the link: two references more per clip
  int videos = 0;
  for (std::size_t p = html.find("<video "); p != std::string::npos; p = html.find("<video ", p + 1)) ++videos;
  EXPECT_EQ(videos, 2);
  EXPECT_EQ(refs, links + 2 * videos);
  for (const char* s : {"clips/I_q_min.mp4", "stills/I_q_max_peak.png", "Cover fitted on", MRMS_VERSION,
                        "--scenario I --render", "| I | q_min |", "experiments/table1.yaml"})
    EXPECT_NE(md.find(s), std::string::npos) << s;
}

void ResultsMatchARunWithoutRender(const RenderRun& R) {
  const fs::path plain = fresh_dir("plain");
  const ProcessExit e = collide({}, {"--scenario", "I", "--quiet", "--explain", "none", "--out", plain.string()});
  ASSERT_TRUE(e.succeeded()) << e.stderr_text;
  for (const char* f : {"table1.json", "table1.csv", "table1.md", "run_I_q_min_series.csv", "run_I_q_max_300hz.csv",
                        "run_I_q_max.json"})
    EXPECT_EQ(read(plain / f), read(R.out / f)) << f;
  EXPECT_FALSE(fs::exists(plain / "clips"));
  EXPECT_TRUE(fs::exists(plain / "plots/force_I_q_min.png"));
  EXPECT_NE(read(plain / "report.md").find("run collide with --render"), std::string::npos);
  fs::remove_all(plain);
}

void ExistingOutputRefusedBeforeSimulating(const RenderRun& R) {
  const std::string before = read(R.out / "report.md");
  const ProcessExit again = collide({}, {"--scenario", "I", "--render", "--out", R.out.string()});
  EXPECT_EQ(again.exit_code, 2);
  EXPECT_NE(again.stderr_text.find("exists; use --force"), std::string::npos) << again.stderr_text;
  EXPECT_EQ(read(R.out / "report.md"), before);
  // a folder holding only a clip of an earlier run is refused as a whole (a results folder
  // is replaced whole or not at all: --force), and nothing else gets written
  const fs::path d = fresh_dir("lone_clip");
  fs::create_directories(d / "clips");
  std::ofstream(d / "clips/I_q_max.mp4") << "old";
  const ProcessExit lone = collide({}, {"--scenario", "I", "--render", "--out", d.string()});
  EXPECT_EQ(lone.exit_code, 2);
  EXPECT_NE(lone.stderr_text.find("output '" + d.string() + "' exists; use --force"), std::string::npos) << lone.stderr_text;
  EXPECT_FALSE(fs::exists(d / "table1.json"));
  EXPECT_EQ(read(d / "clips/I_q_max.mp4"), "old");
  fs::remove_all(d);
}

TEST(CollideRenderTest, ClipsStillsPlotsAndReportOfScenarioI) {
  const fs::path out = fresh_dir("I");
  const ProcessExit run = collide({}, cheap_render({"--threads", "2", "--out", out.string()}));
  ASSERT_TRUE(run.succeeded()) << run.describe() << ": " << run.stderr_text;
  const auto cfg = mrms::collide::load_experiment(std::string(MRMS_SOURCE_DIR) + "/experiments/table1.yaml");
  const RenderRun R{out, run, cfg, mrms::Robot(cfg.robot)};
  {
    SCOPED_TRACE("RunsWithoutDisplay");
    RunsWithoutDisplay(R);
  }
  {
    SCOPED_TRACE("ClipsDecodeWithTheTimelinesFrameCount");
    ClipsDecodeWithTheTimelinesFrameCount(R);
  }
  {
    SCOPED_TRACE("StillsShowRobotAndPendulumWhereTheCameraProjectsThem");
    StillsShowRobotAndPendulumWhereTheCameraProjectsThem(R);
  }
  {
    SCOPED_TRACE("CloseUpShowsTheContact");
    CloseUpShowsTheContact(R);
  }
  {
    SCOPED_TRACE("ClipBytesDoNotDependOnTheThreadCount");
    ClipBytesDoNotDependOnTheThreadCount(R);
  }
  {
    SCOPED_TRACE("PlotsAreValidImages");
    PlotsAreValidImages(R);
  }
  {
    SCOPED_TRACE("ReportLinksResolve");
    ReportLinksResolve(R);
  }
  {
    SCOPED_TRACE("ResultsMatchARunWithoutRender");
    ResultsMatchARunWithoutRender(R);
  }
  {
    SCOPED_TRACE("ExistingOutputRefusedBeforeSimulating");
    ExistingOutputRefusedBeforeSimulating(R);
  }
  if (!std::getenv("MRMS_KEEP_TEST_OUTPUT")) fs::remove_all(out);
}

TEST(CollideRenderTest, MissingEncoderFailsBeforeSimulationWritingNothing) {
  const fs::path empty = fresh_dir("empty_path");
  fs::create_directories(empty);
  const fs::path d = fresh_dir("no_tools");
  const ProcessExit e = collide({"PATH=" + empty.string()}, {"--scenario", "I", "--render", "--out", d.string()});
  EXPECT_EQ(e.exit_code, 2) << e.describe();
  EXPECT_NE(e.stderr_text.find("before any simulation"), std::string::npos) << e.stderr_text;
  EXPECT_NE(e.stderr_text.find("'ffmpeg' not found on PATH; install the Debian package ffmpeg"), std::string::npos)
      << e.stderr_text;
  EXPECT_NE(e.stderr_text.find("Debian package gnuplot-nox"), std::string::npos) << e.stderr_text;
  EXPECT_TRUE(e.stdout_text.empty()) << e.stdout_text;  // no table: nothing was simulated
  EXPECT_FALSE(fs::exists(d));
  // without --render a missing gnuplot only drops the plots, and the report says so
  const ProcessExit plain = collide({"PATH=" + empty.string()}, {"--scenario", "I", "--quiet", "--out", d.string()});
  EXPECT_TRUE(plain.succeeded()) << plain.stderr_text;
  EXPECT_FALSE(fs::exists(d / "plots"));
  EXPECT_NE(read(d / "report.md").find("plots not drawn: 'gnuplot' not found"), std::string::npos);
  fs::remove_all(d);
  fs::remove_all(empty);
}

TEST(CollideRenderTest, BadClipOptionsExit2) {
  const fs::path d = fresh_dir("bad_opts");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--clip-size", "641x480"}, {"--clip-size", "big"}, {"--fps", "0"},
        {"--slow-motion", "0.5"}, {"--clip-size", "4000x1000"}, {"--clip-size", "200x100"}}) {
    std::vector<std::string> a = {"--scenario", "I", "--render", "--out", d.string()};
    a.insert(a.end(), args.begin(), args.end());
    const ProcessExit e = collide({}, a);
    EXPECT_EQ(e.exit_code, 2) << args[0] << " " << args[1];
    EXPECT_NE(e.stderr_text.find(args[0]), std::string::npos) << e.stderr_text;
  }
  EXPECT_FALSE(fs::exists(d));
}

}  // namespace
