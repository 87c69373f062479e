#include "src/robot/urdf_to_mjcf.h"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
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

// The dynamics form (welded links merged, inertias combined here) must describe the same
// rigid bodies as the scene form (every link a body): same M(q), same pose and point
// Jacobian of every link, at random postures.
void expect_forms_agree(const std::string& urdf, const std::vector<std::string>& drop, int moving_links) {
  MjcfOptions o;
  o.drop_links = drop;
  const RobotMjcf scene = urdf_to_mjcf(urdf, o);
  o.form = MjcfForm::kDynamics;
  const RobotMjcf dyn = urdf_to_mjcf(urdf, o);
  const MjModelPtr ms = load_model_from_xml(standalone_mjcf(scene)), md = load_model_from_xml(standalone_mjcf(dyn));
  ASSERT_EQ(ms->nv, md->nv);
  EXPECT_EQ(md->nbody, 1 + moving_links);  // the world and one body per moving link
  EXPECT_EQ(md->ngeom, 0);
  EXPECT_GT(ms->ngeom, 0);
  EXPECT_EQ(dyn.total_mass_kg, scene.total_mass_kg);
  ASSERT_EQ(dyn.links.size(), scene.links.size());
  ASSERT_EQ(dyn.joints.size(), scene.joints.size());
  for (size_t j = 0; j < dyn.joints.size(); ++j) EXPECT_EQ(dyn.joints[j].name, scene.joints[j].name);
  const MjDataPtr ds = make_data(ms.get()), dd = make_data(md.get());
  const int n = ms->nv;
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  auto frame_W = [](const mjModel* m, const mjData* d, const LinkFrame& f) {
    const int b = f.body.empty() ? 0 : mj_name2id(m, mjOBJ_BODY, f.body.c_str());
    EXPECT_GE(b, 0) << f.link;
    Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
    T.translation() = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * b);
    T.linear() = Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>>(d->xmat + 9 * b);
    Eigen::Isometry3d T_BL = Eigen::Isometry3d::Identity();
    T_BL.linear() = f.q_BL.toRotationMatrix();
    T_BL.translation() = f.p_BL;
    return std::make_pair(b, T * T_BL);
  };
  std::mt19937_64 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    for (int i = 0; i < n; ++i) {
      const JointInfo& j = scene.joints[i];
      const double lo = j.limited ? j.lower : -3.0, hi = j.limited ? j.upper : 3.0;
      ds->qpos[i] = dd->qpos[i] = std::uniform_real_distribution<double>(lo, hi)(rng);
    }
    for (auto [m, d] : {std::pair{ms.get(), ds.get()}, std::pair{md.get(), dd.get()}}) {
      mj_kinematics(m, d);
      mj_comPos(m, d);
      mj_crb(m, d);
    }
    RowMajor Ms(n, n), Md(n, n);
    mj_fullM(ms.get(), Ms.data(), ds->qM);
    mj_fullM(md.get(), Md.data(), dd->qM);
    // the same sums of the same rigid bodies, grouped differently: round-off only
    EXPECT_LT((Ms - Md).cwiseAbs().maxCoeff(), 1e-13 * Ms.cwiseAbs().maxCoeff()) << "trial " << trial;
    for (size_t k = 0; k < scene.links.size(); ++k) {
      ASSERT_EQ(scene.links[k].link, dyn.links[k].link);
      const auto [bs, Ts] = frame_W(ms.get(), ds.get(), scene.links[k]);
      const auto [bd, Td] = frame_W(md.get(), dd.get(), dyn.links[k]);
      EXPECT_LT((Ts.matrix() - Td.matrix()).cwiseAbs().maxCoeff(), 1e-13) << scene.links[k].link;
      // Jacobian of a point 5 cm off the link origin
      const Eigen::Vector3d p = Ts * Eigen::Vector3d(0.05, -0.03, 0.04);
      RowMajor Js(3, n), Jd(3, n), Rs(3, n), Rd(3, n);
      mj_jac(ms.get(), ds.get(), Js.data(), Rs.data(), p.data(), bs);
      mj_jac(md.get(), dd.get(), Jd.data(), Rd.data(), p.data(), bd);
      EXPECT_LT((Js - Jd).cwiseAbs().maxCoeff(), 1e-13) << scene.links[k].link;
      EXPECT_LT((Rs - Rd).cwiseAbs().maxCoeff(), 1e-13) << scene.links[k].link;
    }
  }
}

TEST(UrdfToMjcfTest, DynamicsFormMatchesSceneFormOnPanda) {
  const std::string urdf = read(default_panda_urdf_path());
  expect_forms_agree(urdf, {}, 7);
  expect_forms_agree(urdf, {"panda_hand"}, 7);
  // the scene form is the one scenes embed; its text must not depend on the other form
  MjcfOptions o;
  o.form = MjcfForm::kDynamics;
  const RobotMjcf dyn = urdf_to_mjcf(urdf, o);
  EXPECT_EQ(dyn.worldbody_xml.find("panda_link0"), std::string::npos);  // welded to the base
  EXPECT_EQ(dyn.worldbody_xml.find("panda_hand"), std::string::npos);   // merged into link 7
  EXPECT_EQ(dyn.body_names.size(), 7u);
}

TEST(UrdfToMjcfTest, DynamicsFormMatchesSceneFormOnWeldedChains) {
  // fixed joints with offsets and rotations before, between and after the moving ones
  expect_forms_agree(read(test_data("welded_arm.urdf")), {}, 3);
  expect_forms_agree(read(test_data("welded_arm.urdf")), {"tool"}, 3);
  // a point named on a welded link is carried by the moving body before it
  RobotOptions ro;
  ro.urdf_path = test_data("welded_arm.urdf");
  ro.flange_link = "tip";
  const Robot robot(ro);
  EXPECT_EQ(robot.point("tip:0,0,0.01").body_id, mj_name2id(robot.model(), mjOBJ_BODY, "forearm"));
  EXPECT_EQ(robot.point("bracket").body_id, mj_name2id(robot.model(), mjOBJ_BODY, "upper"));
  EXPECT_EQ(robot.point("mount").body_id, 0);  // welded to the base: does not move
  EXPECT_NEAR(robot.total_mass_kg(), 3 + 0.5 + 2 + 0.8 + 1.2 + 1 + 0.4, 1e-12);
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
