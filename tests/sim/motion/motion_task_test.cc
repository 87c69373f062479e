// Tests sim/motion/motion_task.h and tcp_path.h: the task file read strictly (every bad key
// or value refused naming it), and the path's geometry against hand-worked values (lengths,
// arcs, the orientation turn integrated back from its rate).

#include "sim/motion/motion_task.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "sim/motion/tcp_path.h"
#include "sim/workspace/cube_config.h"
#include "src/common/errors.h"
#include "tests/support/tool_run.h"

namespace mrms::motion {
namespace {

const std::string kLimits = std::string(MRMS_SOURCE_DIR) + "/experiments/motions/panda_limits.yaml";

std::string task_text(const std::string& waypoints, const std::string& extra = "") {
  return "limits: " + kLimits + "\nwaypoints:\n" + waypoints + extra;
}
const std::string kLine =
    "  - {position_m: [0.4, 0.0, 0.2], tool_down_yaw_rad: 0.7853981633974483}\n  - {position_m: [0.6, 0.0, 0.2]}\n";

// the InputError message of parsing text, or "" if it parses
std::string error_of(const std::string& text) {
  try {
    parse_motion_task(text, "task.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MotionTaskTest, ShippedTasksLoadWithTheirDocumentedSettings) {
  for (const char* name : {"pick_and_place", "straight_pass", "vertical_lift"}) {
    const MotionTask t = load_motion_task(std::string(MRMS_SOURCE_DIR) + "/experiments/motions/" + name + ".yaml");
    EXPECT_EQ(t.name, name);
    EXPECT_EQ(t.regions.size(), 10u);  // all: the ten regions that permit transient contact
    EXPECT_EQ(t.mass, MassMode::kDirectional);
    EXPECT_EQ(t.human_speed_mps, 0.0);
    EXPECT_EQ(t.samples, 1000);
    EXPECT_EQ(t.limits.joints.size(), 7u);
    EXPECT_DOUBLE_EQ(t.limits.acceleration_rad_s2[1], 7.5);  // libfranka's joint 2
    EXPECT_NE(t.limits.acceleration_source.find("libfranka"), std::string::npos);
    // every waypoint inside the ISO 9283 cube (centre (0.515, 0, 0.226), side 0.4)
    for (const Waypoint& w : t.waypoints) {
      EXPECT_LE((w.p_tcp_W - Eigen::Vector3d(0.515, 0.0, 0.226)).cwiseAbs().maxCoeff(), 0.2 + 1e-12) << name;
      EXPECT_NEAR(w.tool_axis_W.z(), -1.0, 1e-12) << name;  // tool down
    }
  }
}

TEST(MotionTaskTest, RegionSets) {
  EXPECT_EQ(parse_region_set("all", "r").size(), 10u);
  const auto two = parse_region_set("chest,hand", "r");
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[1]->key, "hand");
  // skull and face: refused with the reason
  for (const char* k : {"skull", "face", "chest,face"}) {
    try {
      parse_region_set(k, "--region");
      ADD_FAILURE() << k;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("no transient contact"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("--region"), std::string::npos);
    }
  }
  EXPECT_THROW(parse_region_set("knee", "r"), InputError);
  EXPECT_THROW(parse_region_set("chest,chest", "r"), InputError);
  EXPECT_THROW(parse_region_set("", "r"), InputError);
}

TEST(MotionTaskTest, BadFilesAreRefusedNamingTheKey) {
  EXPECT_EQ(error_of(task_text(kLine)), "");
  const std::pair<std::string, std::string> cases[] = {
      {task_text(kLine, "speed: 2\n"), "speed: unknown key"},
      {task_text(kLine, "mass: heavy\n"), "mass: expected directional, mrm or max"},
      {task_text(kLine, "human_speed_mps: 3\n"), "human_speed_mps: expected a value in [0, 2]"},
      {task_text(kLine, "samples: 5\n"), "samples: expected an integer in [10, 100000]"},
      {task_text(kLine, "regions: [chest, skull]\n"), "no transient contact"},
      {task_text(kLine, "redundancy: {local_gain: -1}\n"), "redundancy.local_gain"},
      {task_text(kLine, "redundancy: {locl_gain: 1}\n"), "redundancy.locl_gain: unknown key"},
      {task_text("  - {position_m: [0.4, 0.0, 0.2]}\n  - {position_m: [0.6, 0.0, 0.2]}\n"),
       "waypoints[0].position_m: the first waypoint needs an orientation"},
      {task_text("  - {position_m: [0.4, 0.0, 0.2], tool_down_yaw_rad: 0, rpy_rad: [0, 0, 0]}\n  - {position_m: [0.6, 0.0, 0.2]}\n"),
       "give one of"},
      {task_text("  - {position_m: [0.4, 0.0, 0.2], tool_axis: [0, 0, -1]}\n  - {position_m: [0.6, 0.0, 0.2]}\n"),
       "needs `orientation: tool_axis`"},
      {task_text("  - {position_m: [0.4, 0.0, 3.2], tool_down_yaw_rad: 0}\n  - {position_m: [0.6, 0.0, 0.2]}\n"),
       "waypoints[0].position_m: expected a value in [-2, 2]"},
      {task_text("  - {position_m: [0.4, 0.0, 0.2], tool_down_yaw_rad: 0}\n"), "waypoints: expected a list of at least 2"},
      {task_text("  - {position_m: [0.4, 0.0, 0.2], tool_down_yaw_rad: 0}\n  - {position_m: [0.4, 0.0, 0.2]}\n"),
       "waypoints[0] and waypoints[1]: a zero-length segment"},
      {task_text("  - {position_m: [0.4, 0.0, 0.2], tool_down_yaw_rad: 0}\n  - {position_m: [0.45, 0.0, 0.2], blend_m: 0.06}\n"
                 "  - {position_m: [0.45, 0.1, 0.2]}\n"),
       "do not fit the segment"},
      {task_text("  - {position_m: [0.4, 0.0, 0.2], tool_down_yaw_rad: 0}\n  - {position_m: [0.6, 0.0, 0.2], blend_m: 0.01}\n"
                 "  - {position_m: [0.5, 0.0, 0.2]}\n"),
       "waypoints[1]: the path reverses there"},
      {"waypoints:\n" + kLine, "limits: missing (required)"},
  };
  for (const auto& [text, expected] : cases) {
    const std::string e = error_of(text);
    EXPECT_NE(e.find(expected), std::string::npos) << "expected '" << expected << "' in: " << e;
    EXPECT_EQ(e.rfind("task.yaml", 0), 0u) << e;  // every message starts with the file
  }
  // tool-axis tasks: opposite axes cannot be turned into each other about one axis
  const std::string axes =
      "orientation: tool_axis\nlimits: " + kLimits +
      "\nwaypoints:\n  - {position_m: [0.4, 0.0, 0.2], tool_axis: [0, 0, -1]}\n  - {position_m: [0.6, 0.0, 0.2], tool_axis: [0, 0, 1]}\n";
  EXPECT_NE(error_of(axes).find("opposite ways"), std::string::npos);
  // the limits file is read strictly too, and named
  const std::filesystem::path dir = mrms::testing::fresh_created_temp_dir("motion_task_limits");
  std::ofstream(dir / "limits.yaml") << "joints: [a]\nposition_rad: {lower: [-1], upper: [1]}\nvelocity_rad_s: {values: [1]}\n"
                                        "acceleration_rad_s2: {values: [1], source: x}\n";
  try {  // a limits file is found beside the task file
    parse_motion_task("limits: limits.yaml\nwaypoints:\n" + kLine, (dir / "task.yaml").string());
    ADD_FAILURE();
  } catch (const InputError& err) {
    EXPECT_NE(std::string(err.what()).find("position_rad.source: missing"), std::string::npos) << err.what();
  }
}

TEST(MotionTaskTest, PathGeometryOfABlendedCorner) {
  // an L in the horizontal plane: 0.2 m along x, then 0.1 m along y, a 90 degree corner
  // blended 0.03 m from the waypoint: arc radius 0.03 / tan(45 deg) = 0.03 m, length pi/2 * 0.03
  const MotionTask t = parse_motion_task(
      task_text("  - {position_m: [0.3, 0.0, 0.2], tool_down_yaw_rad: 0.5}\n  - {position_m: [0.5, 0.0, 0.2], blend_m: 0.03}\n"
                "  - {position_m: [0.5, 0.1, 0.2], tool_down_yaw_rad: 1.5}\n"),
      "task.yaml");
  const TcpPath path(t);
  const double arc = 0.5 * M_PI * 0.03;
  EXPECT_NEAR(path.length_m(), 0.17 + arc + 0.07, 1e-15);
  ASSERT_EQ(path.stops_m().size(), 2u);  // no stop at a blended corner
  EXPECT_NEAR(path.waypoint_s(1), 0.17 + 0.5 * arc, 1e-15);
  // on the arc: distance to the centre (0.47, 0.03) is the radius, curvature 1 / R towards it
  const PathPoint mid = path.at(path.waypoint_s(1));
  EXPECT_NEAR((mid.p_W - Eigen::Vector3d(0.47, 0.03, 0.2)).norm(), 0.03, 1e-14);
  EXPECT_NEAR(mid.d2p_ds2.norm(), 1.0 / 0.03, 1e-9);
  EXPECT_NEAR(mid.dp_ds.norm(), 1.0, 1e-14);
  // tangent continuous at the arc's ends, positions continuous everywhere (central differences)
  for (const double s : {0.17, 0.17 + arc, 0.05, 0.2, 0.25}) {
    const double h = 1e-6;
    const PathPoint a = path.at(s - h), b = path.at(s + h), c = path.at(s);
    EXPECT_LT((a.dp_ds - b.dp_ds).norm(), 1e-4) << s;
    // a difference across an arc's end errs by h / (4 R) (half the curvature jump): 8e-6
    EXPECT_LT(((b.p_W - a.p_W) / (2 * h) - c.dp_ds).norm(), 1e-5) << s;
  }
  // waypoint 1 keeps waypoint 0's yaw; from waypoint 1 to 2 the tool turns by 1 rad about
  // its axis (-z0) with a rate that vanishes at both: integrating the rate (midpoint rule,
  // error ~1e-10 for 20000 steps of a quintic) gives the whole turn
  const double w1 = path.waypoint_s(1), L = path.length_m();
  EXPECT_LT(path.at(0.5 * w1).omega_W.norm(), 1e-12);
  double angle = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double s = w1 + (L - w1) * (i + 0.5) / n;
    angle += path.at(s).omega_W.dot(Eigen::Vector3d(0, 0, -1)) * (L - w1) / n;
  }
  EXPECT_NEAR(angle, 1.0, 1e-8);
  EXPECT_LT(path.at(w1).omega_W.norm(), 1e-12);
  EXPECT_LT(path.at(L).omega_W.norm(), 1e-12);
  EXPECT_TRUE(path.at(path.length_m()).R_WF.isApprox(workspace::tool_orientation_W(1.5), 1e-12));
  // an unblended corner is a stop
  const MotionTask stop = parse_motion_task(
      task_text("  - {position_m: [0.3, 0.0, 0.2], tool_down_yaw_rad: 0}\n  - {position_m: [0.5, 0.0, 0.2]}\n"
                "  - {position_m: [0.5, 0.1, 0.2]}\n"),
      "task.yaml");
  const TcpPath sp(stop);
  ASSERT_EQ(sp.stops_m().size(), 3u);
  EXPECT_NEAR(sp.stops_m()[1], 0.2, 1e-15);
  EXPECT_NE(sp.where(0.25).find("between waypoints 1 and 2"), std::string::npos);
}

}  // namespace
}  // namespace mrms::motion
