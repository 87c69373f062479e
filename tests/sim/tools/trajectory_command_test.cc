// Tests `mrm --trajectory` (sim/tools/trajectory_command.h) as a user runs it: a CSV
// trajectory gives per-sample results that agree with its summary, and bad input exits 2
// naming the file or flag, with nothing written.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "tests/support/hostile_cases.h"
#include "tests/support/tool_run.h"

namespace {

namespace fs = std::filesystem;
using mrms::testing::ToolRun;
ToolRun run(const std::string& args) { return mrms::testing::run_tool("mrm", args); }

// q_min with joint 1 swung by 0.8 rad on a cosine profile over duration_s
std::string csv(double duration_s, int n) {
  std::ostringstream s;
  s.precision(17);
  s << "time,panda_joint1,panda_joint2,panda_joint3,panda_joint4,panda_joint5,panda_joint6,panda_joint7\n";
  for (int i = 0; i < n; ++i) {
    const double t = duration_s * i / (n - 1), a = 0.5 - 0.5 * std::cos(M_PI * t / duration_s);
    s << t << "," << 1.81 - 0.8 * a << ",-1.76,-0.75,-2.43,-2.35,1.86,-2.27\n";
  }
  return s.str();
}

TEST(TrajectoryCommandTest, WritesPerSampleResultsThatAgreeWithTheSummary) {
  const fs::path d = mrms::testing::fresh_temp_dir("mrm_traj_ok");
  fs::create_directories(d);
  std::ofstream(d / "t.csv") << csv(0.12, 301);
  const ToolRun r = run("--trajectory " + (d / "t.csv").string() + " --region hand --no-plots --out " + (d / "out").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = nlohmann::json::parse(mrms::testing::read_file(d / "out/trajectory.json"));
  EXPECT_EQ(j["samples"].get<int>(), 301);
  const auto& hand = j["regions"][0];
  EXPECT_EQ(hand["region"], "hand");
  // count the violations in the CSV: speed (column 3) above the limit (column 5)
  std::istringstream rows(mrms::testing::read_file(d / "out/trajectory.csv"));
  std::string line;
  std::getline(rows, line);
  EXPECT_EQ(line, "t_s,mrm_kg,speed_mps,reflected_mass_along_velocity_kg,limit_hand_mps,violation_hand");
  int violations = 0, flagged = 0, samples = 0;
  while (std::getline(rows, line)) {
    std::vector<std::string> f;
    std::stringstream ls(line);
    for (std::string x; std::getline(ls, x, ',');) f.push_back(x);
    ASSERT_EQ(f.size(), 6u) << line;
    violations += std::stod(f[2]) > std::stod(f[4]);
    flagged += f[5] == "1";
    ++samples;
  }
  EXPECT_EQ(samples, 301);
  EXPECT_EQ(violations, flagged);
  EXPECT_EQ(hand["violations"].get<int>(), flagged);
  EXPECT_GT(flagged, 0);  // 0.8 rad in 0.12 s: the TCP moves at several m/s mid-swing, above the hand's ~1.5 m/s
  EXPECT_EQ(j["pass"].get<bool>(), false);
}

TEST(TrajectoryCommandTest, BadInputExits2AndWritesNothing) {
  const fs::path d = mrms::testing::fresh_temp_dir("mrm_traj_bad");
  fs::create_directories(d);
  std::ofstream(d / "ok.csv") << csv(1.0, 11);
  std::ofstream(d / "bad.csv") << "time,panda_joint1\n0,1\n";
  std::ofstream(d / "back.csv") << csv(1.0, 3) << "0.5,1.81,-1.76,-0.75,-2.43,-2.35,1.86,-2.27\n";
  const std::string out = " --out " + (d / "out").string();
  struct Case {
    std::string args, message;
  };
  const std::vector<Case> cases = {
      {"--trajectory " + (d / "none.csv").string(), "none.csv"},
      {"--trajectory " + (d / "bad.csv").string(), "bad.csv: line 1: joint 'panda_joint2' is missing"},
      {"--trajectory " + (d / "back.csv").string(), "times must increase strictly; sample 4"},
      {"--trajectory " + (d / "ok.csv").string() + " --region knee", "--region: unknown body region 'knee'"},
      {"--trajectory " + (d / "ok.csv").string() + " --q 0,0,0,0,0,0,0", "--trajectory takes its postures"},
      {"--trajectory " + (d / "ok.csv").string() + " --point elbow", "unknown point 'elbow'"},
      {"--trajectory " + d.string(), "directory"},
  };
  for (const auto& c : cases) {
    const ToolRun r = run(c.args + out);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << c.args << ": " << r.err;
    EXPECT_FALSE(fs::exists(d / "out")) << c.args;
  }
  EXPECT_EQ(run("--q 1.81,-1.76,-0.75,-2.43,-2.35,1.86,-2.27" + out).status, 2);  // --out without --trajectory
  ASSERT_EQ(run("--trajectory " + (d / "ok.csv").string() + " --no-plots --quiet" + out).status, 0);
  const ToolRun again = run("--trajectory " + (d / "ok.csv").string() + " --no-plots" + out);
  EXPECT_EQ(again.status, 2);
  EXPECT_NE(again.err.find("exists; use --force"), std::string::npos);
}

// Trajectories a planner's bug or an attacker could write: exit 2 naming the sample or
// the limit, nothing written (issue 22). Before: -nan speeds with exit 0 (times of 1e300 s),
// an internal error (1e-200 s steps), a YAML file of 1e6 samples read for 38 s and 4.3 GB
// then refused as "aliases expanding?", and --save-mjcf dropping the trajectory unseen.
TEST(TrajectoryCommandTest, HostileTrajectoriesExit2NamingTheSample) {
  const fs::path out = mrms::testing::fresh_temp_dir("mrm_traj_hostile");
  const fs::path in = mrms::testing::fresh_temp_dir("mrm_traj_hostile_in");
  fs::create_directories(out / "previous");
  std::ofstream(out / "previous" / "trajectory.csv") << "an earlier result\n";
  fs::create_directories(in);
  const std::string head = "time,panda_joint1,panda_joint2,panda_joint3,panda_joint4,panda_joint5,panda_joint6,panda_joint7\n";
  const std::string q = ",1.81,-1.76,-0.75,-2.43,-2.35,1.86,-2.27\n", q2 = ",1.71,-1.76,-0.75,-2.43,-2.35,1.86,-2.27\n";
  std::ofstream(in / "huge_times.csv") << head << "0" << q << "1e300" << q2 << "1.5e300" << q;
  std::ofstream(in / "tiny_steps.csv") << head << "0" << q << "1e-200" << q2 << "2e-200" << q;
  // steps of 1e-12 s within a 1 s span: rounding, not sampling
  std::ofstream(in / "rounding_step.csv") << head << "0" << q << "1e-12" << q2 << "1" << q;
  {
    // 1.1 million values in 2.2 MB: refused before yaml-cpp builds a node per number
    std::ofstream y(in / "long.yaml");
    y << "joints: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]\n"
      << "samples: [";
    for (int i = 0; i < 137500; ++i) y << (i ? "," : "") << "[" << i << ",1,1,1,1,1,1,1]";
    y << "]\n";
  }
  std::ofstream(in / "ok.csv") << csv(1.0, 11);
  const std::string dest = " --no-plots --out {out}/t";
  mrms::testing::expect_hostile_cases(
      "mrm",
      {
          {"--trajectory " + (in / "huge_times.csv").string() + dest, 2,
           "trajectory: time of sample 2 is 1e+300 s; expected |t| <= 1e+09 s"},
          {"--trajectory " + (in / "tiny_steps.csv").string() + dest, 2,
           "trajectory: step from sample 1 to 2 is 1e-200 s; expected steps of at least 1e-09 s"},
          {"--trajectory " + (in / "rounding_step.csv").string() + dest, 2, "step from sample 1 to 2 is 1e-12 s"},
          {"--trajectory " + (in / "long.yaml").string() + dest, 2,
           "long.yaml: a YAML trajectory is limited to 8 MiB and 1000000 values"},
          {"--trajectory " + (in / "long.yaml").string() + dest, 2, "give it as CSV"},
          {"--trajectory " + (in / "ok.csv").string() + " --save-mjcf {out}/robot.xml", 2,
           "--save-mjcf writes the robot and exits: --trajectory would be ignored"},
          {"--save-mjcf {out}/robot.xml --out {out}/t", 2, "--out would be ignored"},
          {"--trajectory " + (in / "ok.csv").string() + " --no-plots --out {out}/previous", 2,
           "output '{out}/previous' exists; use --force"},
      },
      out);
  fs::remove_all(out);
  fs::remove_all(in);
}

}  // namespace

namespace {

// The shipped Panda exported with --save-mjcf and read back with --robot: the MJCF route
// gives the URDF route's metrics (the 17-digit JSON numbers agree to 1e-12).
TEST(TrajectoryCommandTest, SavedMjcfGivesTheUrdfRoutesMetrics) {
  const fs::path d = mrms::testing::fresh_temp_dir("mrm_save_mjcf");
  fs::create_directories(d);
  ASSERT_EQ(run("--save-mjcf " + (d / "panda.xml").string()).status, 0);
  const std::string q = " --posture q_max --point tcp --direction 1,0,0 --json";
  // (another file than the shipped Panda: its flange and TCP are named)
  const ToolRun u = run(q), m = run("--robot " + (d / "panda.xml").string() + " --flange panda_link8 --tcp-offset 0,0,0.1034" + q);
  ASSERT_EQ(u.status, 0) << u.err;
  ASSERT_EQ(m.status, 0) << m.err;
  const auto ju = nlohmann::json::parse(u.out), jm = nlohmann::json::parse(m.out);
  for (const char* k : {"mrm_kg", "gim", "reflected_mass_kg", "manipulability"})
    EXPECT_NEAR(jm[k].get<double>(), ju[k].get<double>(), 1e-12 * std::abs(ju[k].get<double>())) << k;
  for (int i = 0; i < 3; ++i)
    EXPECT_NEAR(jm["principal_masses_kg"][i].get<double>(), ju["principal_masses_kg"][i].get<double>(),
                1e-12 * ju["principal_masses_kg"][i].get<double>());
  // refuses to overwrite without --force
  EXPECT_EQ(run("--save-mjcf " + (d / "panda.xml").string()).status, 2);
}

// A trajectory of a robot with locked joints names the other joints; a column of a locked
// joint is refused, saying it is locked. The locked Panda's joint 7 held at -2.27 (q_min's
// value): the same check as the full trajectory.
TEST(TrajectoryCommandTest, ATrajectoryOfALockedRobotNamesItsOtherJoints) {
  const fs::path d = mrms::testing::fresh_temp_dir("mrm_trajectory_lock");
  fs::create_directories(d);
  std::string full = csv(0.8, 200), six;
  {
    std::istringstream in(full);
    for (std::string line; std::getline(in, line);) six += line.substr(0, line.rfind(',')) + "\n";  // drop panda_joint7
  }
  std::ofstream(d / "full.csv") << full;
  std::ofstream(d / "six.csv") << six;
  const ToolRun a = run("--trajectory " + (d / "full.csv").string() + " --region hand --no-plots --quiet --out " + (d / "a").string());
  const ToolRun b = run("--trajectory " + (d / "six.csv").string() + " --lock panda_joint7=-2.27 --region hand --no-plots --quiet --out " +
                        (d / "b").string());
  ASSERT_EQ(a.status, 0) << a.err;
  ASSERT_EQ(b.status, 0) << b.err;
  // A locked joint takes a freedom away, so the reflected mass can only grow (M^-1 of the
  // reduced chain is a Schur complement): b's MRM is at least a's at every sample. Each of
  // b's samples is what mrm --lock --q says at that posture (the same reduced robot by the
  // posture route; robot_tests compare the reduction with the joint made fixed by hand).
  std::istringstream ra(mrms::testing::read_file(d / "a" / "trajectory.csv")), rb(mrms::testing::read_file(d / "b" / "trajectory.csv"));
  std::istringstream rq(six);
  std::string la, lb, lq;
  std::getline(ra, la);
  std::getline(rb, lb);
  std::getline(rq, lq);
  EXPECT_EQ(la, lb);
  int rows = 0;
  while (std::getline(ra, la) && std::getline(rb, lb) && std::getline(rq, lq)) {
    const double mrm_a = std::stod(la.substr(la.find(',') + 1)), mrm_b = std::stod(lb.substr(lb.find(',') + 1));
    EXPECT_GE(mrm_b, mrm_a * (1.0 - 1e-12)) << la << "\n" << lb;
    if (rows % 99 == 0) {
      const ToolRun q = run("--lock panda_joint7=-2.27 --point tcp --json --q " + lq.substr(lq.find(',') + 1));
      ASSERT_EQ(q.status, 0) << q.err;
      EXPECT_NEAR(nlohmann::json::parse(q.out)["mrm_kg"].get<double>(), mrm_b, 1e-12 * mrm_b) << lq;
    }
    ++rows;
  }
  EXPECT_EQ(rows, 200);
  const ToolRun bad = run("--trajectory " + (d / "full.csv").string() + " --lock panda_joint7=-2.27 --region hand --no-plots --out " +
                          (d / "c").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("joint 'panda_joint7' is locked (--lock); expected the robot's other joints"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(d / "c"));
}

}  // namespace
