#include "src/robot/urdf_to_mjcf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "src/common/errors.h"
#include "src/robot/mujoco_adapter.h"
#include "src/robot/posture_metrics.h"
#include "src/robot/robot.h"

namespace mrms {
namespace {

std::string test_data(const std::string& name) { return std::string(MRMS_SOURCE_DIR) + "/tests/src/robot/data/" + name; }

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(UrdfToMjcfTest, ForeignPlanarArmByHand) {
  RobotOptions o;
  o.urdf_path = test_data("planar_arm.urdf");
  o.flange_link = "link2";
  const Robot robot(o);
  ASSERT_EQ(robot.dof(), 2);
  EXPECT_FALSE(robot.joints()[0].limited);  // continuous
  EXPECT_TRUE(robot.joints()[1].limited);
  EXPECT_DOUBLE_EQ(robot.joints()[1].upper, 3.0);
  RobotKinematics kin(robot);
  // q = (0, pi/2): masses at (1, 0) and (1, 1). Point masses m at r1, r2 give
  // M11 = |r1|^2 + |r2|^2 = 1 + 2, M12 = (r2 - e1) . (r2) ... = 1, M22 = 1 (inertia 1e-9 negligible)
  const Eigen::Vector2d q(0.0, M_PI / 2);
  kin.set_posture(q);
  const Eigen::MatrixXd M = kin.mass_matrix();
  EXPECT_NEAR(M(0, 0), 3.0, 1e-8);
  EXPECT_NEAR(M(0, 1), 1.0, 1e-8);
  EXPECT_NEAR(M(1, 1), 1.0, 1e-8);
  // the tip (link2 frame + 1 m along x) cannot move along z: translational singularity
  const PostureMetrics pm = posture_metrics(kin, q, robot.point("link2:1,0,0"));
  EXPECT_EQ(pm.status, MetricsStatus::kSingular);
  EXPECT_TRUE(std::isinf(pm.mrm_kg));
  EXPECT_NEAR(pm.p_W.x(), 1.0, 1e-12);
  EXPECT_NEAR(pm.p_W.y(), 1.0, 1e-12);
  // in-plane, along x the tip reflects 1/(e_x^T J M^-1 J^T e_x); J at the tip =
  // [[-1, -1], [1, 0]] -> Lambda_inv_xx = [-1 -1] M^-1 [-1 -1]^T with M^-1 = [[1,-1],[-1,3]]/2
  EXPECT_NEAR(reflected_mass(pm.Lambda_v_inv, Eigen::Vector3d::UnitX()), 1.0, 1e-8);
}

TEST(UrdfToMjcfTest, HandIsDroppedAndArmatureWritten) {
  MjcfOptions o;
  o.drop_links = {"panda_hand"};
  o.armature = 0.25;
  const RobotMjcf r = urdf_to_mjcf(read(default_panda_urdf_path()), o);
  EXPECT_EQ(r.joints.size(), 7u);
  EXPECT_EQ(r.worldbody_xml.find("panda_hand"), std::string::npos);
  EXPECT_EQ(r.worldbody_xml.find("finger"), std::string::npos);
  EXPECT_NE(r.worldbody_xml.find("armature=\"0.25\""), std::string::npos);
  const MjModelPtr m = load_model_from_xml(standalone_mjcf(r));
  for (int j = 0; j < m->nv; ++j) EXPECT_DOUBLE_EQ(m->dof_armature[j], 0.25);
}

TEST(UrdfToMjcfTest, BadDescriptionsAreRejected) {
  EXPECT_THROW(urdf_to_mjcf("<robot name='x'><link name='a'/><joint", {}), InputError);
  EXPECT_THROW(urdf_to_mjcf("not xml at all", {}), InputError);
  const std::string floating =
      "<robot name='f'><link name='a'/><link name='b'><inertial><mass value='1'/>"
      "<inertia ixx='1' iyy='1' izz='1' ixy='0' ixz='0' iyz='0'/></inertial></link>"
      "<joint name='j' type='floating'><parent link='a'/><child link='b'/></joint></robot>";
  EXPECT_THROW(urdf_to_mjcf(floating, {}), InputError);
  const std::string massless =
      "<robot name='m'><link name='a'/><link name='b'/>"
      "<joint name='j' type='revolute'><parent link='a'/><child link='b'/><axis xyz='0 0 1'/>"
      "<limit lower='-1' upper='1' effort='1' velocity='1'/></joint></robot>";
  EXPECT_THROW(urdf_to_mjcf(massless, {}), InputError);
  MjcfOptions o;
  o.drop_links = {"no_such_link"};
  EXPECT_THROW(urdf_to_mjcf(read(default_panda_urdf_path()), o), InputError);
  o.drop_links.clear();
  o.armature = -1.0;
  EXPECT_THROW(urdf_to_mjcf(read(default_panda_urdf_path()), o), InputError);
}

}  // namespace
}  // namespace mrms
