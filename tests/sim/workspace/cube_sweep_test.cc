// Tests sim/workspace/cube_sweep.h, cube_config.h and cube_results.h: thread-count and
// shard independence, the minimisers against a brute-force pass over the enumeration,
// round trips of the result files, and config validation.

#include "sim/workspace/cube_sweep.h"

#include <gtest/gtest.h>
#include "tests/support/tool_run.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "sim/workspace/cube_results.h"
#include "src/common/errors.h"
#include "src/io/result_manifest.h"
#include "src/metrics/collision_force.h"
#include "src/robot/posture_metrics.h"

namespace mrms::workspace {
namespace {

CubeConfig small_config() {
  CubeConfig c;
  c.grid_points = 3;  // 27 points: corners, edges, faces and the centre
  c.q7_samples = 24;
  return c;
}

SweepHeader header(const CubeConfig& c) { return {to_json_line(c), "{}", grid_size(c)}; }

TEST(CubeSweepTest, IdenticalWithOneAndTwoThreads) {
  const Robot robot{RobotOptions{}};
  const CubeConfig c = small_config();
  SweepOptions o1, o2;
  o1.threads = 1;
  o2.threads = 2;
  const std::string a = cube_csv(header(c), run_cube_sweep(robot, c, o1));
  const std::string b = cube_csv(header(c), run_cube_sweep(robot, c, o2));
  EXPECT_EQ(a, b);
  SweepOptions o3;
  o3.threads = 3;  // more threads than cores, uneven partition
  EXPECT_EQ(a, cube_csv(header(c), run_cube_sweep(robot, c, o3)));
}

TEST(CubeSweepTest, ShardsMergeIntoTheSingleRun) {
  const Robot robot{RobotOptions{}};
  const CubeConfig c = small_config();
  const auto all = run_cube_sweep(robot, c, {});
  const std::string single = cube_csv(header(c), all);
  const auto dir = mrms::testing::fresh_created_temp_dir("cube_sweep_test_shards");
  std::filesystem::create_directories(dir);
  std::vector<CubeCsv> parts;
  for (int k : {3, 1, 4, 2}) {  // any order
    SweepOptions o;
    o.shard = k;
    o.shard_count = 4;
    const auto path = dir / ("part" + std::to_string(k) + ".csv");
    std::ofstream(path) << cube_csv(header(c), run_cube_sweep(robot, c, o), k, 4);
    parts.push_back(read_cube_csv(path));
  }
  const CubeCsv merged = merge_cube_parts(parts);
  EXPECT_EQ(cube_csv(merged.header, merged.rows), single);
  // a missing or repeated part is an error
  std::vector<CubeCsv> three(parts.begin(), parts.begin() + 3);
  EXPECT_THROW(merge_cube_parts(three), InputError);
  three.push_back(parts[0]);
  EXPECT_THROW(merge_cube_parts(three), InputError);
}

TEST(CubeSweepTest, ShardRangesPartitionTheGrid) {
  for (int n : {1, 2, 7, 729, 1000}) {
    int next = 0;
    for (int k = 1; k <= n; ++k) {
      const ShardRange r = shard_range(729, k, n);
      EXPECT_EQ(r.begin, next);
      EXPECT_GE(r.end, r.begin);
      next = r.end;
    }
    EXPECT_EQ(next, 729);
  }
  EXPECT_THROW(shard_range(729, 0, 4), InputError);
  EXPECT_THROW(shard_range(729, 5, 4), InputError);
}

// The minimisers and values against a separate pass over the q7 grid samples (every one
// lies on an interval, so the exact minima can only be lower): the mean force from the
// MRM route (principal masses of posture_metrics) by a coarser, independent quadrature
// tolerance.
TEST(CubeSweepTest, MinimisersAgreeWithABruteForcePass) {
  const Robot robot{RobotOptions{}};
  RobotKinematics kin(robot);
  const CubeConfig c = small_config();
  SelfMotionOptions smo;
  smo.q7_samples = c.q7_samples;
  const PandaSelfMotion sm(robot, smo);
  const PointOfInterest tcp = robot.point("tcp");
  for (int index : {0, 13, 24}) {  // 26, the far top corner, is out of reach
    const CubePointResult r = evaluate_cube_point(kin, sm, tcp, c, index);
    EndEffectorPose pose{grid_point_W(c, index), tool_orientation_W(c.tool_yaw_rad)};
    double mrm_min = INFINITY, f_min = INFINITY, f_max = -INFINITY;
    int n = 0;
    for (const auto& cfg : sm.enumerate(pose)) {
      const PostureMetrics pm = posture_metrics(kin, cfg.q, tcp);
      ++n;
      mrm_min = std::min(mrm_min, pm.mrm_kg);
      // 1e-6 instead of the sweep's 1e-8: a different quadrature partition
      const double f = mean_collision_force_N(pm.principal.masses_kg, 4.5, 1e6, 1.0, 1e-6);
      f_min = std::min(f_min, f);
      f_max = std::max(f_max, f);
    }
    // the samples are the grid's plus the interval ends
    ASSERT_GE(r.configurations, n);
    ASSERT_GT(n, 0);
    EXPECT_LE(r.mrm_min_kg, mrm_min);
    EXPECT_LE(r.force_min_N, f_min * (1.0 + 1e-6));
    EXPECT_GE(r.force_max_N, f_max * (1.0 - 1e-6));
    EXPECT_GE(r.force_at_mrm_min_N, r.force_min_N);
    EXPECT_GE(r.force_at_gim_min_N, r.force_min_N);
    EXPECT_GE(r.mrm_at_gim_min_kg, r.mrm_min_kg);
    // the recorded minimiser reproduces the recorded minimum
    EXPECT_DOUBLE_EQ(posture_metrics(kin, r.q_mrm_min, tcp).mrm_kg, r.mrm_min_kg);
    EXPECT_DOUBLE_EQ(posture_metrics(kin, r.q_gim_min, tcp).gim_kg32, r.gim_min);
    EXPECT_LT(r.pose_error_max_m, 1e-6);
    EXPECT_LT(r.pose_error_max_rad, 1e-6);
  }
}

TEST(CubeSweepTest, CsvRoundTripIsExact) {
  const Robot robot{RobotOptions{}};
  const CubeConfig c = small_config();
  const auto rows = run_cube_sweep(robot, c, {});
  const auto path = mrms::testing::fresh_created_temp_dir("cube_sweep_test_roundtrip") / "cube.csv";
  std::ofstream(path) << cube_csv(header(c), rows);
  const CubeCsv back = read_cube_csv(path);
  EXPECT_EQ(cube_csv(back.header, back.rows), cube_csv(header(c), rows));
  EXPECT_EQ(cube_config_from_json_line(back.header.config_json).grid_points, 3);
  // the minima database carries the minimisers
  const auto db_path = path.parent_path() / "minima.csv";
  std::ofstream(db_path) << minima_csv(c, rows);
  // the database is read from a complete result folder only (issue 22): without its
  // manifest, or not listed in it, it is refused
  EXPECT_THROW(read_minima_csv(db_path), mrms::InputError);
  std::ofstream(path.parent_path() / mrms::io::kManifestName)
      << mrms::io::result_manifest_json({}, {{"cube.csv", std::filesystem::file_size(path)},
                                            {"minima.csv", std::filesystem::file_size(db_path)}});
  const auto db = read_minima_csv(db_path);
  ASSERT_FALSE(db.empty());
  EXPECT_EQ(db[0].q, rows[0].q_mrm_min);
}

TEST(CubeConfigTest, UnknownKeyAndBadValuesAreRejectedByName) {
  const auto path = mrms::testing::fresh_created_temp_dir("cube_config_test") / "cube.yaml";
  auto message = [&](const std::string& text) {
    std::ofstream(path) << text;
    try {
      load_cube_config(path.string());
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message("grid_point: 9\n").find("grid_point: unknown key"), std::string::npos);
  EXPECT_NE(message("grid_points: 0\n").find("grid_points"), std::string::npos);
  EXPECT_NE(message("centre_m: [1, 2]\n").find("centre_m"), std::string::npos);
  EXPECT_NE(message("region: elbow\n").find("region"), std::string::npos);
  EXPECT_NE(message("side_m: abc\n").find("side_m"), std::string::npos);
  EXPECT_NE(message("task: free\n").find("task"), std::string::npos);
  std::ofstream(path) << "grid_points: 5\nregion: chest\n";
  const CubeConfig c = load_cube_config(path.string());
  EXPECT_EQ(c.grid_points, 5);
  EXPECT_EQ(struck_body(c).key, "chest");
  // the shipped file is valid and holds the defaults
  const CubeConfig shipped = load_cube_config(std::string(MRMS_SOURCE_DIR) + "/experiments/cube.yaml");
  EXPECT_EQ(to_json_line(shipped), to_json_line(CubeConfig{}));
}

TEST(CubeConfigTest, GridSpansTheCubeAndToolPointsDown) {
  const CubeConfig c;
  EXPECT_TRUE(grid_point_W(c, 0).isApprox(Eigen::Vector3d(0.315, -0.2, 0.026), 1e-12));
  EXPECT_TRUE(grid_point_W(c, grid_size(c) - 1).isApprox(Eigen::Vector3d(0.715, 0.2, 0.426), 1e-12));
  EXPECT_TRUE(grid_point_W(c, grid_size(c) / 2).isApprox(c.centre_m, 1e-12));
  const Eigen::Matrix3d R = tool_orientation_W(c.tool_yaw_rad);
  EXPECT_TRUE(R.col(2).isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
  // hand frame (flange rotated by -pi/4 about z) has its x axis along the base x axis
  const Eigen::Matrix3d R_hand = R * Eigen::AngleAxisd(-M_PI / 4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  EXPECT_TRUE(R_hand.col(0).isApprox(Eigen::Vector3d::UnitX(), 1e-12));
}

}  // namespace
}  // namespace mrms::workspace
