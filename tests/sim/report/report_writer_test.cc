// Tests the report text: table1_md's tables carried into both formats, HTML escaping,
// relative links listed, no clock in the output (same inputs -> same bytes).
#include "sim/report/report_writer.h"

#include <gtest/gtest.h>

namespace {

using mrms::report::ReportInputs;

ReportInputs sample() {
  ReportInputs in;
  in.title = "Table I replay: scenario I";
  in.table1_markdown =
      "# Table I replay\n\nCover: hertz_layer <E>\n\nCover fitted on: none\n\n"
      "| scenario | configuration | paper F [N] |\n|---|---|---|\n| I | q_min | 121.84 +- 1.72 |\n";
  in.bar_chart_png = "plots/bars.png";
  in.bar_chart_svg = "plots/bars.svg";
  mrms::report::ReportRun r;
  r.row_name = "I:q_min";
  r.plot_png = "plots/force_I_q_min.png";
  r.still_png = "stills/I_q_min_peak.png";
  r.clip_mp4 = "clips/I_q_min.mp4";
  r.clip_width_px = 1280;
  r.clip_height_px = 480;
  r.clip_frames = 66;
  r.clip_fps = 30.0;
  r.facts = {{"peak force", "150 N"}};
  in.runs = {r};
  in.parameters = {{"a|b", "x & y"}};
  in.data_files = {"table1.json"};
  in.suite_version = "0.1.0 (git abc)";
  in.mujoco_version = "2.2.2";
  in.command_line = "collide --scenario I --render";
  return in;
}

TEST(ReportWriterTest, MarkdownCarriesTheTableAndTheLinks) {
  const std::string md = mrms::report::report_markdown(sample());
  EXPECT_EQ(md.rfind("# Table I replay: scenario I\n", 0), 0u);
  EXPECT_EQ(md.find("# Table I replay\n"), std::string::npos);  // table1_md's own title dropped
  EXPECT_NE(md.find("| scenario | configuration | paper F [N] |\n|---|---|---|\n| I | q_min | 121.84 +- 1.72 |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("Cover fitted on: none"), std::string::npos);
  EXPECT_NE(md.find("![I:q_min at the peak force](stills/I_q_min_peak.png)"), std::string::npos);
  EXPECT_NE(md.find("[clip (MP4, H.264)](clips/I_q_min.mp4)"), std::string::npos);
  EXPECT_NE(md.find("| a\\|b | x & y |"), std::string::npos);  // '|' escaped in a cell
  EXPECT_NE(md.find("```\ncollide --scenario I --render\n```"), std::string::npos);
  EXPECT_EQ(md, mrms::report::report_markdown(sample()));
}

TEST(ReportWriterTest, HtmlEscapesTextAndEmbedsImagesByRelativePath) {
  const std::string html = mrms::report::report_html(sample());
  EXPECT_NE(html.find("<td>121.84 +- 1.72</td>"), std::string::npos) << html;
  EXPECT_NE(html.find("Cover: hertz_layer &lt;E&gt;"), std::string::npos);
  EXPECT_NE(html.find("<td>x &amp; y</td>"), std::string::npos);
  // the clip plays in the page, its still as the poster, with the size and length encoded
  EXPECT_NE(html.find("<video controls muted playsinline preload=\"metadata\" poster=\"stills/I_q_min_peak.png\" "
                      "width=\"1280\" height=\"480\" data-frames=\"66\" data-fps=\"30\">"
                      "<source src=\"clips/I_q_min.mp4\" type=\"video/mp4\">"),
            std::string::npos)
      << html;
  EXPECT_EQ(html.find("<img src=\"stills/I_q_min_peak.png\""), std::string::npos);  // the poster, not an image
  EXPECT_NE(html.find("<a href=\"clips/I_q_min.mp4\">"), std::string::npos);
  EXPECT_EQ(html.find("<E>"), std::string::npos);
}

TEST(ReportWriterTest, AStillWithoutAClipStaysAnImage) {
  mrms::report::ReportInputs in = sample();
  in.runs[0].clip_mp4.clear();
  const std::string html = mrms::report::report_html(in);
  EXPECT_EQ(html.find("<video"), std::string::npos);
  EXPECT_NE(html.find("<img src=\"stills/I_q_min_peak.png\""), std::string::npos);
}

TEST(ReportWriterTest, LinksListEveryReferencedFile) {
  const auto links = mrms::report::report_links(sample());
  const std::vector<std::string> expected = {"plots/bars.png", "plots/bars.svg", "stills/I_q_min_peak.png",
                                             "plots/force_I_q_min.png", "clips/I_q_min.mp4", "table1.json"};
  EXPECT_EQ(links, expected);
}

}  // namespace
