#include "sim/render/plot.h"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "tests/sim/render/png_check.h"
#include "tests/sim/render/test_support.h"

namespace mrms::render {
namespace {

using testing::ScratchDirectory;

// Name of the SVG's root element: the first element after the XML declaration, comments
// and the doctype.
std::string svg_root_element(const std::filesystem::path& path) {
  std::ifstream in(path);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  std::size_t pos = 0;
  while ((pos = text.find('<', pos)) != std::string::npos) {
    if (text.compare(pos, 2, "<?") == 0 || text.compare(pos, 2, "<!") == 0) {
      pos = text.find('>', pos);
      continue;
    }
    const std::size_t end = text.find_first_of(" \t\r\n>", pos + 1);
    return text.substr(pos + 1, end - pos - 1);
  }
  return "";
}

bool svg_is_closed(const std::filesystem::path& path) {
  std::ifstream in(path);
  const std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  return text.find("</svg>") != std::string::npos;
}

ForceTimePlot sample_force_plot() {
  ForceTimePlot plot;
  plot.title = "Robot I at q_min: pendulum 'impact' force";
  PlotSeries full{"q_min full rate", {}, {}};
  PlotSeries sampled{"q_min 300 Hz", {}, {}};
  for (int i = 0; i <= 200; ++i) {
    const double t_ms = 0.1 * i;
    // half-sine pulse of 8 ms and 150 N peak starting at 5 ms
    const double f_N = (t_ms > 5.0 && t_ms < 13.0) ? 150.0 * std::sin(M_PI * (t_ms - 5.0) / 8.0) : 0.0;
    full.x.push_back(t_ms);
    full.y.push_back(f_N);
    if (i % 33 == 0) {
      sampled.x.push_back(t_ms);
      sampled.y.push_back(f_N);
    }
  }
  plot.series = {full, sampled};
  plot.bands = {{"paper peak (mean ± sd)", 140.0, 12.0}};
  plot.lines = {{"prediction, MRM", 160.0}, {"prediction, m_u", 120.0}};
  return plot;
}

TEST(PlotTest, ReportsPlotterAvailability) {
  const ToolStatus present = check_plotter_available();
  EXPECT_TRUE(present.available) << present.message;
  const ToolStatus missing = check_plotter_available("mrms-no-such-gnuplot");
  EXPECT_FALSE(missing.available);
  EXPECT_NE(missing.message.find("mrms-no-such-gnuplot"), std::string::npos) << missing.message;
}

TEST(PlotTest, ForceTimePlotWritesPngAndSvg) {
  const ScratchDirectory dir("plot");
  PlotOutputOptions options;
  options.png_width_px = 1000;
  options.png_height_px = 620;
  write_force_time_plot(sample_force_plot(), dir.path() / "force", options);

  const testing::PngHeader png = testing::read_png_header(dir.path() / "force.png");
  ASSERT_TRUE(png.valid) << png.error;
  EXPECT_EQ(png.width, 1000u);
  EXPECT_EQ(png.height, 620u);
  EXPECT_EQ(svg_root_element(dir.path() / "force.svg"), "svg");
  EXPECT_TRUE(svg_is_closed(dir.path() / "force.svg"));
  // labels reach the SVG literally: underscores not turned into subscripts, quote intact
  std::ifstream in(dir.path() / "force.svg");
  const std::string svg{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_NE(svg.find("q_min 300 Hz"), std::string::npos);
  EXPECT_NE(svg.find("prediction, m_u"), std::string::npos);
  // only the two outputs remain: the staged temporaries were renamed
  int entries = 0;
  for ([[maybe_unused]] const auto& entry : std::filesystem::directory_iterator(dir.path())) {
    ++entries;
  }
  EXPECT_EQ(entries, 2);
}

TEST(PlotTest, GroupedBarChartWritesPngAndSvg) {
  const ScratchDirectory dir("bars");
  BarChart chart;
  chart.title = "Peak force by robot and posture";
  chart.groups = {"I q_min", "I q_max", "II q_min", "II q_max"};
  chart.series = {
      {"paper", {142.0, 96.0, 210.0, 130.0}, {12.0, 8.0, 15.0, 9.0}},
      {"sim full rate", {150.0, 101.0, 205.0, 128.0}, {}},
      {"sim 300 Hz", {131.0, 90.0, 188.0, NAN}, {}},
      {"prediction MRM", {160.0, 105.0, 220.0, 135.0}, {}},
      {"prediction m_u", {120.0, 85.0, 170.0, 110.0}, {NAN, NAN, 5.0, NAN}},
  };
  write_bar_chart(chart, dir.path() / "bars");
  const testing::PngHeader png = testing::read_png_header(dir.path() / "bars.png");
  ASSERT_TRUE(png.valid) << png.error;
  EXPECT_EQ(png.width, static_cast<std::uint32_t>(PlotOutputOptions{}.png_width_px));
  EXPECT_EQ(png.height, static_cast<std::uint32_t>(PlotOutputOptions{}.png_height_px));
  EXPECT_EQ(svg_root_element(dir.path() / "bars.svg"), "svg");
  EXPECT_TRUE(svg_is_closed(dir.path() / "bars.svg"));
}

// a smooth field with a known level set: value = 1 + x^2 + y^2 on [-1, 1]^2, so the
// contour at 1.25 is the circle of radius 0.5 around the origin
HeatMap sample_heat_map() {
  HeatMap h;
  h.title = "ratio q_max/q_min";
  h.x_label = "longitude [deg]";
  h.y_label = "latitude [deg]";
  h.value_label = "ratio";
  for (int i = 0; i < 41; ++i) h.x.push_back(-1.0 + 0.05 * i);
  for (int j = 0; j < 21; ++j) h.y.push_back(-1.0 + 0.1 * j);
  for (double y : h.y)
    for (double x : h.x) {
      h.values.push_back(y > 0.85 ? NAN : 1.0 + x * x + y * y);
      h.dimmed.push_back(x > 0.5);
    }
  h.contour_levels = {1.25};
  h.contour_labels = {"paper's ratio 1.25"};
  h.markers = {{"default", 0.0, 0.0}};
  return h;
}

TEST(PlotTest, HeatMapWritesPngAndSvgWithContourAndMarker) {
  const ScratchDirectory dir("heat");
  write_heat_map(sample_heat_map(), dir.path() / "heat");
  const testing::PngHeader png = testing::read_png_header(dir.path() / "heat.png");
  ASSERT_TRUE(png.valid) << png.error;
  EXPECT_EQ(png.width, static_cast<std::uint32_t>(PlotOutputOptions{}.png_width_px));
  EXPECT_EQ(svg_root_element(dir.path() / "heat.svg"), "svg");
  EXPECT_TRUE(svg_is_closed(dir.path() / "heat.svg"));
  std::ifstream in(dir.path() / "heat.svg");
  const std::string svg{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  // the contour and the marker reach the legend (the contour exists only if gnuplot found it)
  EXPECT_NE(svg.find("paper's ratio 1.25"), std::string::npos);
  EXPECT_NE(svg.find("default"), std::string::npos);
}

TEST(PlotTest, HeatMapRejectsInconsistentSizes) {
  const ScratchDirectory dir("heat_bad");
  HeatMap h = sample_heat_map();
  h.values.pop_back();
  EXPECT_THROW(write_heat_map(h, dir.path() / "bad"), std::invalid_argument);
  h = sample_heat_map();
  h.dimmed.resize(3);
  EXPECT_THROW(write_heat_map(h, dir.path() / "bad"), std::invalid_argument);
  h = sample_heat_map();
  h.contour_labels.clear();
  EXPECT_THROW(write_heat_map(h, dir.path() / "bad"), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "bad.png"));
}

TEST(PlotTest, BarChartRejectsMismatchedSeries) {
  const ScratchDirectory dir("bars-bad");
  BarChart chart;
  chart.groups = {"a", "b"};
  chart.series = {{"short", {1.0}, {}}};
  try {
    write_bar_chart(chart, dir.path() / "bad");
    FAIL();
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("short"), std::string::npos);
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(PlotTest, TornadoChartWritesPngAndSvgWithLabelsAndRejectsBadBars) {
  const ScratchDirectory dir("tornado");
  TornadoChart chart;
  chart.title = "One at a time: ratio II";
  chart.x_label = "q_max / q_min force ratio";
  chart.nominal = 1.06;
  chart.bars = {{"strike.azimuth_deg", 1.0, 1.08}, {"cover.thickness_m", 1.04, 1.05}};
  chart.lines = {{"paper", 1.44}};
  write_tornado_chart(chart, dir.path() / "tornado");
  const testing::PngHeader png = testing::read_png_header(dir.path() / "tornado.png");
  ASSERT_TRUE(png.valid) << png.error;
  EXPECT_EQ(svg_root_element(dir.path() / "tornado.svg"), "svg");
  std::ifstream in(dir.path() / "tornado.svg");
  const std::string svg{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  EXPECT_NE(svg.find("strike.azimuth_deg"), std::string::npos);
  EXPECT_NE(svg.find("paper"), std::string::npos);
  chart.bars.push_back({"broken", NAN, 1.0});
  EXPECT_THROW(write_tornado_chart(chart, dir.path() / "bad"), std::invalid_argument);
  chart.bars.clear();
  EXPECT_THROW(write_tornado_chart(chart, dir.path() / "bad"), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir.path() / "bad.png"));
}

TEST(PlotTest, MissingGnuplotFailsClearlyAndWritesNothing) {
  const ScratchDirectory dir("plot-missing");
  PlotOutputOptions options;
  options.gnuplot = "mrms-no-such-gnuplot";
  try {
    write_force_time_plot(sample_force_plot(), dir.path() / "force", options);
    FAIL();
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find("not found"), std::string::npos) << error.what();
  }
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(PlotTest, QuotingNeutralisesGnuplotSyntax) {
  EXPECT_EQ(gnuplot_quote("plain"), "'plain'");
  EXPECT_EQ(gnuplot_quote("it's"), "'it''s'");
  // a newline would end the command and let the rest run as gnuplot code
  EXPECT_EQ(gnuplot_quote("a\nsystem('rm x')"), "'a system(''rm x'')'");
  EXPECT_EQ(gnuplot_quote("q_min ± sd"), "'q_min ± sd'");
}

// The line plot keeps its data (one gnuplot index per curve, exactly the numbers given) and
// a script that redraws the figure from its own folder.
TEST(PlotTest, XyPlotKeepsItsDataAndARerunnableScript) {
  if (!check_plotter_available().available) GTEST_SKIP() << "gnuplot with pngcairo/svg not installed";
  const std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) / ("xy_plot_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  XyPlot p{"title", "x [m]", "y [N]", {{"a", {0.0, 0.5}, {1.0, 2.0}}, {"b", {0.0}, {0.25}}}, false};
  write_xy_plot(p, dir / "fig");
  std::ifstream dat(dir / "fig.dat");
  const std::string text((std::istreambuf_iterator<char>(dat)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "# a\n0 1\n0.5 2\n\n\n# b\n0 0.25\n\n\n");
  std::ifstream gp(dir / "fig.gp");
  const std::string script((std::istreambuf_iterator<char>(gp)), std::istreambuf_iterator<char>());
  EXPECT_NE(script.find("set output 'fig.png'"), std::string::npos) << script;
  EXPECT_NE(script.find("'fig.dat' index 1"), std::string::npos) << script;
  EXPECT_TRUE(std::filesystem::exists(dir / "fig.png"));
  EXPECT_TRUE(std::filesystem::exists(dir / "fig.svg"));
  p.curves[1].x.push_back(1.0);  // x and y of different lengths
  EXPECT_THROW(write_xy_plot(p, dir / "bad"), std::invalid_argument);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mrms::render
