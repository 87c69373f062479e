// The regression suite of real arms (tests/data/robots: the published parameters of the
// seven MuJoCo Menagerie arms, with their source): each arm written as MJCF in today's style
// (what a user downloads: classes, autolimits unstated, attributes newer than MuJoCo 2.2.2,
// actuator defaults, meshes, a camera), in the older style (degrees, euler and axisangle
// orientations, a ref on the first joint of the chain) and as URDF, read by the suite, and
// compared with the second route of tests/support/reference_arm.h (M(q), Jacobian and
// position from the data, no MuJoCo) at seeded postures and the arm's points; locked joints
// against the reference with those joints held; couplings and effort limits as published.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <fstream>
#include <random>
#include <string>

#include "src/robot/posture_metrics.h"
#include "src/robot/robot.h"
#include "tests/support/reference_arm.h"
#include "tests/support/tool_run.h"

namespace mrms {
namespace {

using testing::ArmData;
using testing::MjcfStyle;

const char* const kArms[] = {"ur5e", "iiwa14", "gen3", "fr3", "xarm7", "sawyer", "panda"};

ArmData arm(const std::string& name) { return testing::load_arm(testing::test_data("robots/" + name + ".json").string()); }

std::string write(const std::string& name, const std::string& text) {
  const auto d = testing::fresh_created_temp_dir("reference_arms_test_" + name);
  std::ofstream(d / name) << text;
  return (d / name).string();
}

// Seeded postures inside the joint limits (a joint without limits: within +-pi)
std::vector<Eigen::VectorXd> postures(const Robot& robot, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<Eigen::VectorXd> out;
  for (int k = 0; k < count; ++k) {
    Eigen::VectorXd q(robot.dof());
    for (int j = 0; j < robot.dof(); ++j) {
      const JointInfo& info = robot.joints()[static_cast<std::size_t>(j)];
      q[j] = info.limited ? std::uniform_real_distribution<double>(info.lower, info.upper)(rng)
                          : std::uniform_real_distribution<double>(-M_PI, M_PI)(rng);
    }
    out.push_back(q);
  }
  return out;
}

// Agreement of the suite with the reference. Both routes sum the same terms in other orders:
// ~10 ulp of the largest entry of M (~1e-15 relative); Lambda_v^-1 = J M^-1 J^T loses the
// condition number of M (up to ~1e4 on these arms at their worst seeded postures).
void expect_agrees(const Robot& robot, const ArmData& a, const std::map<std::string, double>& locked, bool armature,
                   const std::string& what) {
  RobotKinematics kin(robot);
  for (const Eigen::VectorXd& q : postures(robot, 5, 21)) {
    kin.set_posture(q);
    for (const std::string& point : a.points) {
      const testing::ReferenceState ref = testing::reference_state(a, q, point, locked, armature);
      ASSERT_EQ(ref.joints.size(), static_cast<std::size_t>(robot.dof())) << what;
      for (int j = 0; j < robot.dof(); ++j) ASSERT_EQ(ref.joints[static_cast<std::size_t>(j)], robot.joints()[static_cast<std::size_t>(j)].name);
      const Eigen::MatrixXd M = kin.mass_matrix();
      const double scale = ref.M.cwiseAbs().maxCoeff();
      EXPECT_LE((M - ref.M).cwiseAbs().maxCoeff(), 1e-13 * scale) << what << " M at " << point;
      const PointOfInterest poi = robot.point(point);
      Matrix3Xd Jv;
      kin.point_jacobian(poi, &Jv, nullptr);
      EXPECT_LE((Jv - ref.J_v).cwiseAbs().maxCoeff(), 1e-14) << what << " J_v at " << point;
      EXPECT_LE((kin.point_position_W(poi) - ref.p_W).norm(), 1e-14) << what << " position of " << point;
      const Eigen::Matrix3d L_ref = ref.J_v * ref.M.llt().solve(ref.J_v.transpose());
      const Eigen::Matrix3d L = posture_metrics(kin, q, poi).Lambda_v_inv;
      EXPECT_LE((L - L_ref).cwiseAbs().maxCoeff(), 1e-11 * L_ref.cwiseAbs().maxCoeff()) << what << " Lambda_v^-1 at " << point;
    }
  }
}

TEST(ReferenceArmsTest, EveryArmInTodaysStyleLoadsAndAgreesWithTheReference) {
  for (const char* name : kArms) {
    const ArmData a = arm(name);
    RobotOptions o;
    o.urdf_path = write(std::string(name) + ".xml", testing::arm_mjcf(a, MjcfStyle::kToday));
    const Robot robot(o);
    const auto& w = robot.mjcf().warnings;
    ASSERT_GE(w.size(), 2u) << name;
    for (const char* dropped : {"joint actuatorgravcomp (MuJoCo 3.1.4)", "default <position>", "<camera>", "<actuator>",
                                "geoms that need mesh or height-field files", "joint damping"})
      EXPECT_NE(w[0].find(dropped), std::string::npos) << name << ": " << dropped << " in " << w[0];
    EXPECT_NE(w[1].find("does not state compiler/autolimits"), std::string::npos) << name;
    // the file's armature is the joints' own; effort limits as published (actuatorfrcrange)
    const auto joints = a.joints();
    for (std::size_t j = 0; j < joints.size(); ++j) {
      EXPECT_EQ(robot.joints()[j].armature_file, joints[j].armature) << name << " " << joints[j].name;
      EXPECT_EQ(robot.joints()[j].effort_limit, joints[j].effort) << name << " " << joints[j].name;
      EXPECT_EQ(robot.joints()[j].limited, joints[j].range.has_value()) << name << " " << joints[j].name;
    }
    expect_agrees(robot, a, {}, true, std::string(name) + " (today)");
  }
}

// The armature option adds to the file's own (one documented meaning): Menagerie's 0.1
// passed again is counted twice, and the warning says so
TEST(ReferenceArmsTest, TheArmatureOptionAddsToTheFilesOwnAndSaysSo) {
  const ArmData a = arm("ur5e");
  RobotOptions o;
  o.urdf_path = write("ur5e.xml", testing::arm_mjcf(a, MjcfStyle::kToday));
  o.armature_kgm2 = 0.1;
  const Robot robot(o);
  EXPECT_NE(robot.mjcf().warnings.back().find("armature: 0.1 kg m^2 is added to the file's own armature (up to 0.1 on 6 of 6 joints)"),
            std::string::npos) << robot.mjcf().warnings.back();
  RobotKinematics kin(robot);
  const Eigen::VectorXd q = postures(robot, 1, 3)[0];
  kin.set_posture(q);
  const testing::ReferenceState ref = testing::reference_state(a, q, a.points[0]);
  EXPECT_LE((kin.mass_matrix() - ref.M - 0.1 * Eigen::MatrixXd::Identity(6, 6)).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_EQ(robot.joints()[0].armature_file, 0.1);
  EXPECT_EQ(robot.joints()[0].armature_added, 0.1);
}

TEST(ReferenceArmsTest, EveryArmInTheOlderStyleAgreesWithTheReference) {
  for (const char* name : kArms) {
    const ArmData a = arm(name);
    RobotOptions o;
    o.urdf_path = write(std::string(name) + "_degrees.xml", testing::arm_mjcf(a, MjcfStyle::kDegrees));
    const Robot robot(o);
    expect_agrees(robot, a, {}, true, std::string(name) + " (degrees, ref)");
  }
}

TEST(ReferenceArmsTest, EveryArmAsUrdfAgreesWithTheReference) {
  for (const char* name : kArms) {
    const ArmData a = arm(name);
    RobotOptions o;
    o.urdf_path = write(std::string(name) + ".urdf", testing::arm_urdf(a));
    const Robot robot(o);
    expect_agrees(robot, a, {}, false, std::string(name) + " (URDF)");
    // the maker's couplings are named (URDF <mimic>)
    bool named = a.couplings.empty();
    for (const std::string& w : robot.mjcf().warnings) named = named || w.find("mimic") != std::string::npos;
    EXPECT_TRUE(named) << name;
  }
}

TEST(ReferenceArmsTest, GrippersLockedAreTheReferenceWithThoseJointsHeld) {
  // the Panda's fingers at 0.02 m (the target), the xArm7's six-joint linkage at 0
  const std::map<std::string, std::map<std::string, double>> locks = {
      {"panda", {{"finger_joint1", 0.02}, {"finger_joint2", 0.02}}},
      {"xarm7",
       {{"left_driver_joint", 0.0}, {"left_finger_joint", 0.0}, {"left_inner_knuckle_joint", 0.0}, {"right_driver_joint", 0.0},
        {"right_finger_joint", 0.0}, {"right_inner_knuckle_joint", 0.0}}}};
  for (const auto& [name, locked] : locks) {
    const ArmData a = arm(name);
    for (const MjcfStyle style : {MjcfStyle::kToday, MjcfStyle::kDegrees}) {
      RobotOptions o;
      o.urdf_path = write(name + ".xml", testing::arm_mjcf(a, style));
      for (const auto& [joint, value] : locked) o.locked_joints.push_back({joint, value});
      const Robot robot(o);
      EXPECT_EQ(robot.dof(), 7) << name;
      expect_agrees(robot, a, locked, true, name + " locked");
      // the coupling warning is gone once every coupled joint is locked
      for (const std::string& w : robot.mjcf().warnings) EXPECT_EQ(w.find("coupled"), std::string::npos) << w;
    }
    RobotOptions u;
    u.urdf_path = write(name + ".urdf", testing::arm_urdf(a));
    for (const auto& [joint, value] : locked) u.locked_joints.push_back({joint, value});
    expect_agrees(Robot(u), a, locked, false, name + " locked (URDF)");
  }
  // unlocked, the Menagerie Panda's coupled fingers are named for the user
  RobotOptions o;
  o.urdf_path = write("panda.xml", testing::arm_mjcf(arm("panda"), MjcfStyle::kToday));
  const Robot free(o);
  EXPECT_EQ(free.dof(), 9);
  EXPECT_NE(free.mjcf().warnings.back().find(": finger_joint1, finger_joint2; lock them"), std::string::npos)
      << free.mjcf().warnings.back();
}

}  // namespace
}  // namespace mrms
