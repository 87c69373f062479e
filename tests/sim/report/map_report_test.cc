// Tests sim/report/map_report.h's folder of `collide map`: the simulated map merged from
// the parts of a split run equals the one simulated in one go (byte for byte, through the
// same CSV text), a part of another run is refused, the eq. (16) maps are the direct ones,
// and the folder holds exactly the files its layout names.
#include "sim/report/map_report.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "src/common/data_path.h"
#include "src/common/errors.h"
#include "src/common/staged_output.h"
#include "tests/support/tool_run.h"

namespace mrms::report {
namespace {

namespace fs = std::filesystem;
using studies::DirectionMapConfig;

const collide::ExperimentConfig& shipped() {
  static const collide::ExperimentConfig c = collide::load_experiment(default_experiment_path());
  return c;
}
const Robot& robot() {
  static const Robot r(shipped().robot);
  return r;
}
// the shipped map's first and last point on small grids: 5 x 8 eq. (16) directions, a
// 2 x 2 simulated grid (16 replays)
DirectionMapConfig small_map() {
  DirectionMapConfig mc = studies::load_direction_map_config(studies::default_direction_map_path());
  mc.eq16_latitudes = 5;
  mc.eq16_longitudes = 8;
  mc.sim_latitudes = 2;
  mc.sim_longitudes = 2;
  mc.points = {mc.points.front(), mc.points.back()};
  return mc;
}

TEST(report_MapFolder, MergedPartsEqualTheSingleRunAndTheFolderHoldsItsLayout) {
  const DirectionMapConfig mc = small_map();
  const studies::RatioRows rr = studies::ratio_rows(shipped());
  const std::string header = "{\"run\":\"test\"}";
  studies::SimMapOptions so;
  so.threads = 2;
  const DirectionMaps single = compute_direction_maps(shipped(), robot(), mc, rr, header, {}, true, so);
  ASSERT_TRUE(single.have_sim);
  EXPECT_EQ(single.sim_dirs.size(), 4u);
  ASSERT_EQ(single.eq16.size(), 2u);
  EXPECT_EQ(single.fine.size(), 40u);
  // the eq. (16) maps are the direct ones, point by point
  for (size_t i = 0; i < mc.points.size(); ++i)
    EXPECT_EQ(studies::eq16_map_csv(single.eq16[i]),
              studies::eq16_map_csv(studies::compute_eq16_map(shipped(), robot(), mc.points[i], single.fine,
                                                              mc.max_elevation_deg, mc.leading_tolerance_m)));

  const fs::path dir = mrms::testing::fresh_temp_dir("map_report_parts");
  fs::create_directories(dir);
  std::vector<std::string> parts;
  size_t directions = 0;
  for (int k = 2; k >= 1; --k) {
    studies::SimMapOptions ok = so;
    ok.threads = 1;
    ok.shard = k;
    ok.shard_count = 2;
    const SimMapPart part = simulate_map_part(shipped(), robot(), mc, rr, header, ok);
    directions += part.directions;
    parts.push_back((dir / ("part" + std::to_string(k) + ".csv")).string());
    write_text_file_atomically(parts.back(), part.csv);
  }
  EXPECT_EQ(directions, 4u);
  const DirectionMaps merged = compute_direction_maps(shipped(), robot(), mc, rr, header, parts, true, so);
  ASSERT_TRUE(merged.have_sim);
  EXPECT_EQ(merged.sim_s, 0.0);  // nothing simulated
  EXPECT_EQ(studies::sim_map_csv_text(merged.sim), studies::sim_map_csv_text(single.sim));
  // parts of another run (another header) are refused
  EXPECT_THROW(compute_direction_maps(shipped(), robot(), mc, rr, "{\"run\":\"other\"}", parts, true, so), InputError);
  // no simulated map asked for: none
  const DirectionMaps eq16_only = compute_direction_maps(shipped(), robot(), mc, rr, header, {}, false, so);
  EXPECT_FALSE(eq16_only.have_sim);
  EXPECT_EQ(eq16_only.eq16.size(), 2u);

  // the folder, without plots: the layout of map_report.h and nothing else
  const fs::path out = dir / "map";
  write_direction_map_folder(out, shipped(), mc, single, false, "collide map (test)");
  std::set<std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(out))
    if (e.is_regular_file()) files.insert(fs::relative(e.path(), out).string());
  const std::set<std::string> expected = {"map_eq16_" + mc.points.front().name + ".csv",
                                          "map_eq16_" + mc.points.back().name + ".csv",
                                          "map_sim.csv",
                                          "summary.json",
                                          "report.md",
                                          "report.html"};
  EXPECT_EQ(files, expected);
  EXPECT_EQ(mrms::testing::read_file(out / "map_sim.csv"), studies::sim_map_csv_text(single.sim));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mrms::report
