// Tests sim/tools/trajectory_file.h: CSV and YAML trajectories read into the robot's joint
// order, and every malformed file rejected naming the file, line or sample and column.
#include "sim/tools/trajectory_file.h"

#include <gtest/gtest.h>

#include <string>

#include "src/common/errors.h"

namespace mrms::tools {
namespace {

const Robot& panda() {
  static const Robot r{RobotOptions{}};
  return r;
}

std::string error_of(const std::string& text, bool yaml = false) {
  try {
    if (yaml) {
      parse_trajectory_yaml(text, "t.yaml", panda());
    } else {
      parse_trajectory_csv(text, "t.csv", panda());
    }
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

const char* kHeader = "time,panda_joint1,panda_joint2,panda_joint3,panda_joint4,panda_joint5,panda_joint6,panda_joint7\n";

TEST(TrajectoryFileTest, CsvColumnsAreMappedByJointName) {
  // columns in reverse order, CRLF line ends, a blank line
  const std::string text =
      "t_s,panda_joint7,panda_joint6,panda_joint5,panda_joint4,panda_joint3,panda_joint2,panda_joint1\r\n"
      "0,7,6,5,4,3,2,1\r\n\r\n0.5,0.7,0.6,0.5,0.4,0.3,0.2,0.1\r\n";
  const JointTrajectory t = parse_trajectory_csv(text, "t.csv", panda());
  ASSERT_EQ(t.t_s.size(), 2u);
  EXPECT_EQ(t.t_s[1], 0.5);
  for (int j = 0; j < 7; ++j) {
    EXPECT_EQ(t.q(j, 0), j + 1.0);
    EXPECT_DOUBLE_EQ(t.q(j, 1), 0.1 * (j + 1));
  }
}

TEST(TrajectoryFileTest, YamlIsTheSameAsCsv) {
  const JointTrajectory c = parse_trajectory_csv(std::string(kHeader) + "0,1,2,3,4,5,6,7\n1,1,2,3,4,5,6,8\n", "t.csv", panda());
  const JointTrajectory y = parse_trajectory_yaml(
      "joints: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]\n"
      "samples:\n  - [0, 1, 2, 3, 4, 5, 6, 7]\n  - [1, 1, 2, 3, 4, 5, 6, 8]\n",
      "t.yaml", panda());
  EXPECT_EQ(c.t_s, y.t_s);
  EXPECT_EQ(c.q, y.q);
}

TEST(TrajectoryFileTest, MalformedFilesNameWhatIsWrong) {
  EXPECT_EQ(error_of(""), "t.csv: empty; expected a header TIME,JOINT,... and samples");
  EXPECT_NE(error_of("time,panda_joint1,elbow\n").find("t.csv: line 1: unknown joint 'elbow'; expected the robot's joints: panda_joint1"),
            std::string::npos);
  EXPECT_NE(error_of("time,panda_joint1,panda_joint1\n").find("joint 'panda_joint1' appears twice"), std::string::npos);
  EXPECT_NE(error_of("time,panda_joint1\n").find("joint 'panda_joint2' is missing"), std::string::npos);
  EXPECT_EQ(error_of(std::string(kHeader) + "0,1,2,3,4,5,6\n"), "t.csv: line 2: expected 8 comma-separated values, got 7");
  EXPECT_EQ(error_of(std::string(kHeader) + "0,1,2,3,x,5,6,7\n"), "t.csv: line 2, column 4: expected a finite number, got 'x'");
  EXPECT_EQ(error_of(std::string(kHeader) + "nan,1,2,3,4,5,6,7\n"), "t.csv: line 2, time: expected a finite number, got 'nan'");
  EXPECT_EQ(error_of(std::string(kHeader) + "0,1,2,3,4,5,6,1e999\n"),
            "t.csv: line 2, column 7: expected a finite number, got '1e999'");
  EXPECT_NE(error_of("joints: [panda_joint1]\nsamples: []\nspeed: 2\n", true).find("t.yaml: speed: unknown key"), std::string::npos);
  EXPECT_EQ(error_of("- 1\n- 2\n", true), "t.yaml: top level: expected a mapping");
  EXPECT_NE(error_of("joints: panda_joint1\nsamples: []\n", true).find("t.yaml: joints: expected a list of strings"),
            std::string::npos);
  EXPECT_NE(error_of("joints: [panda_joint1]\nsamples: 3\n", true).find("t.yaml: samples: expected a list of [t, q...] rows"),
            std::string::npos);
  EXPECT_NE(error_of("joints: [panda_joint1]\n", true).find("t.yaml: samples: missing (required)"), std::string::npos);
  EXPECT_NE(error_of("joints: panda_joint1\nsamples: []\n", true).find("t.yaml: joints: expected a list"), std::string::npos);
  EXPECT_NE(error_of("joints: [panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, "
                     "panda_joint7]\nsamples:\n  - [0, 1, 2]\n",
                     true)
                .find("t.yaml: samples[0]: expected a list of 8 numbers"),
            std::string::npos);
  EXPECT_NE(error_of("[1, 2]\n", true).find("expected a mapping"), std::string::npos);
}

}  // namespace
}  // namespace mrms::tools
