#include "src/robot/urdf_to_mjcf.h"

#include <gtest/gtest.h>

#include <console_bridge/console.h>

#include <pthread.h>

#include <cmath>
#include <functional>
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
  // body ids are those of the metrics model, compiled here from the same document
  const MjModelPtr m = load_model_from_xml(robot.mjcf_text());
  EXPECT_EQ(robot.point("tip:0,0,0.01").body_id, mj_name2id(m.get(), mjOBJ_BODY, "forearm"));
  EXPECT_EQ(robot.point("bracket").body_id, mj_name2id(m.get(), mjOBJ_BODY, "upper"));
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


// ---- hostile descriptions: every one an InputError naming the culprit ----

// A small valid robot; each case below changes one thing in it.
const std::string kTiny =
    "<robot name='tiny'>"
    "<link name='base'/>"
    "<link name='arm'><inertial><origin xyz='0.1 0 0' rpy='0 0 0'/><mass value='1'/>"
    "<inertia ixx='0.01' iyy='0.01' izz='0.01' ixy='0' ixz='0' iyz='0'/></inertial>"
    "<collision><geometry><box size='0.1 0.1 0.1'/></geometry></collision></link>"
    "<joint name='j' type='revolute'><parent link='base'/><child link='arm'/><origin xyz='0 0 0.1'/>"
    "<axis xyz='0 0 1'/><limit lower='-1' upper='1' effort='10' velocity='1'/></joint>"
    "</robot>";

// kTiny with `from` replaced by `to`; `from` must be there (else the case would test the
// valid robot).
std::string edit(const std::string& from, const std::string& to, const std::string& base = kTiny) {
  const auto at = base.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at == std::string::npos) return base;
  return base.substr(0, at) + to + base.substr(at + from.size());
}

const std::string kMore = "</robot>";  // where extra links and joints go
std::string fixed_joint(const std::string& name, const std::string& parent, const std::string& child) {
  return "<joint name='" + name + "' type='fixed'><parent link='" + parent + "'/><child link='" + child + "'/></joint>";
}
std::string massive_link(const std::string& name) {
  return "<link name='" + name + "'><inertial><mass value='1'/><inertia ixx='0.01' iyy='0.01' izz='0.01' ixy='0' "
         "ixz='0' iyz='0'/></inertial></link>";
}

// A chain of n links, base + (n - 1) moving links.
std::string chain(int n) {
  std::string s = "<robot name='chain'><link name='l0'/>";
  for (int i = 1; i < n; ++i) {
    s += "<link name='l" + std::to_string(i) + "'><inertial><origin xyz='0 0 0.05'/><mass value='0.1'/>"
         "<inertia ixx='1e-4' iyy='1e-4' izz='1e-4' ixy='0' ixz='0' iyz='0'/></inertial></link>"
         "<joint name='j" + std::to_string(i) + "' type='revolute'><parent link='l" + std::to_string(i - 1) +
         "'/><child link='l" + std::to_string(i) + "'/><origin xyz='0 0 0.1'/><axis xyz='0 1 0'/>"
         "<limit lower='-1' upper='1' effort='1' velocity='1'/></joint>";
  }
  return s + "</robot>";
}

std::string message_of(const std::string& urdf) {
  try {
    urdf_to_mjcf(urdf, {});
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

struct BadCase {
  std::string what, urdf;
  std::vector<std::string> in_message;
};

void expect_rejected(const std::vector<BadCase>& cases) {
  for (const BadCase& c : cases) {
    const std::string m = message_of(c.urdf);
    for (const std::string& s : c.in_message) EXPECT_NE(m.find(s), std::string::npos) << c.what << ": " << m;
  }
}

TEST(UrdfToMjcfTest, TheBaseOfTheHostileCasesIsValid) {
  const RobotMjcf r = urdf_to_mjcf(kTiny, {});
  EXPECT_EQ(r.joints.size(), 1u);
  EXPECT_DOUBLE_EQ(r.total_mass_kg, 1.0);
  EXPECT_NO_THROW(load_model_from_xml(standalone_mjcf(r)));
}

TEST(UrdfToMjcfTest, BrokenInertialsAreErrorsNotMasslessLinks) {
  const std::string m = "<mass value='1'/>", I = "ixx='0.01' iyy='0.01' izz='0.01' ixy='0' ixz='0' iyz='0'";
  const std::string o = "<origin xyz='0.1 0 0' rpy='0 0 0'/>";
  expect_rejected({
      // urdfdom logs these and returns the link with its inertial zeroed
      {"mass nan", edit(m, "<mass value='nan'/>"), {"urdfdom", "mass [nan]", "Link [arm]"}},
      {"mass not a number", edit(m, "<mass value='1kg'/>"), {"mass [1kg]", "Link [arm]"}},
      {"no mass element", edit(m, ""), {"mass element", "Link [arm]"}},
      {"no mass value", edit(m, "<mass/>"), {"mass", "Link [arm]"}},
      {"ixx nan", edit("ixx='0.01'", "ixx='nan'"), {"ixx", "Link [arm]"}},
      {"no ixx", edit("ixx='0.01' ", ""), {"ixx", "Link [arm]"}},
      {"no inertia element", edit("<inertia " + I + "/>", ""), {"inertia", "Link [arm]"}},
      {"origin nan", edit(o, "<origin xyz='nan 0 0'/>"), {"[nan]", "Link [arm]"}},
      {"origin rpy short", edit(o, "<origin xyz='0 0 0' rpy='0 0'/>"), {"Link [arm]"}},
      // urdfdom accepts these
      {"negative mass", edit(m, "<mass value='-1'/>"), {"link 'arm'", "mass", "got -1"}},
      {"zero mass", edit(m, "<mass value='0'/>"), {"link 'arm'", "mass", "got 0", "no <inertial> element"}},
      {"mass beyond 1e5 kg", edit(m, "<mass value='2e5'/>"), {"link 'arm'", "mass"}},
      {"com far away", edit(o, "<origin xyz='0 1000 0'/>"), {"link 'arm'", "<origin> xyz"}},
      {"huge inertia", edit("ixx='0.01'", "ixx='1e300'"), {"link 'arm'", "<inertia>", "ixx=1e+300"}},
      {"negative moment", edit(I, "ixx='-0.01' iyy='0.01' izz='0.01' ixy='0' ixz='0' iyz='0'"),
       {"link 'arm'", "principal moments", "triangle"}},
      {"all negative", edit(I, "ixx='-0.01' iyy='-0.01' izz='-0.01' ixy='0' ixz='0' iyz='0'"),
       {"link 'arm'", "principal moments"}},
      // positive diagonal, indefinite: eigenvalues 0.01 -+ 0.02
      {"not positive definite", edit(I, "ixx='0.01' iyy='0.01' izz='0.01' ixy='0.02' ixz='0' iyz='0'"),
       {"link 'arm'", "principal moments"}},
      {"triangle violated", edit(I, "ixx='0.01' iyy='0.01' izz='0.03' ixy='0' ixz='0' iyz='0'"),
       {"link 'arm'", "triangle"}},
  });
}

TEST(UrdfToMjcfTest, PhysicalLimitsOfInertiaAreAcceptedWithinTheirTolerance) {
  const std::string I = "ixx='0.01' iyy='0.01' izz='0.01' ixy='0' ixz='0' iyz='0'";
  // a flat plate (I3 = I1 + I2 exactly) and a thin rod (I1 = 0): bodies, at the boundary
  EXPECT_NO_THROW(urdf_to_mjcf(edit(I, "ixx='0.01' iyy='0.02' izz='0.03' ixy='0' ixz='0' iyz='0'"), {}));
  EXPECT_NO_THROW(urdf_to_mjcf(edit(I, "ixx='0' iyy='0.01' izz='0.01' ixy='0' ixz='0' iyz='0'"), {}));
  // the plate printed to 6 digits, rounded the wrong way: I3 - I1 - I2 = 1e-7, 1.7e-6 of the
  // sum, inside kInertiaTolerance (1e-5); 1.2e-6 over is 2e-5 of the sum, outside
  EXPECT_NO_THROW(urdf_to_mjcf(edit(I, "ixx='0.01' iyy='0.02' izz='0.0300001' ixy='0' ixz='0' iyz='0'"), {}));
  EXPECT_THROW(urdf_to_mjcf(edit(I, "ixx='0.01' iyy='0.02' izz='0.0300012' ixy='0' ixz='0' iyz='0'"), {}), InputError);
  // the same plate rotated (off-diagonal terms): the check is on principal moments
  // R = rotation by 30 deg about z of diag(0.01, 0.02, 0.03): ixx = 0.0125, iyy = 0.0175,
  // ixy = (0.01 - 0.02) sin 30 cos 30 = -0.00433012701892219
  EXPECT_NO_THROW(urdf_to_mjcf(
      edit(I, "ixx='0.0125' iyy='0.0175' izz='0.03' ixy='-0.00433012701892219' ixz='0' iyz='0'"), {}));
  EXPECT_THROW(urdf_to_mjcf(edit(I, "ixx='0.0125' iyy='0.0175' izz='0.031' ixy='-0.00433012701892219' ixz='0' iyz='0'"), {}),
               InputError);
}

TEST(UrdfToMjcfTest, BrokenJointsAreErrors) {
  const std::string lim = "<limit lower='-1' upper='1' effort='10' velocity='1'/>";
  expect_rejected({
      {"inverted limits", edit(lim, "<limit lower='1' upper='-1' effort='10' velocity='1'/>"),
       {"joint 'j'", "lower < upper", "lower = 1, upper = -1"}},
      {"empty range", edit(lim, "<limit lower='0.5' upper='0.5' effort='10' velocity='1'/>"), {"joint 'j'", "lower < upper"}},
      {"no lower and upper", edit(lim, "<limit effort='10' velocity='1'/>"), {"joint 'j'", "lower < upper"}},
      {"lower nan", edit(lim, "<limit lower='nan' upper='1' effort='10' velocity='1'/>"), {"lower value (nan)", "joint [j]"}},
      {"upper inf", edit(lim, "<limit lower='-1' upper='inf' effort='10' velocity='1'/>"), {"upper value (inf)", "joint [j]"}},
      {"negative effort", edit(lim, "<limit lower='-1' upper='1' effort='-10' velocity='1'/>"), {"joint 'j'", "effort"}},
      {"negative velocity", edit(lim, "<limit lower='-1' upper='1' effort='10' velocity='-1'/>"), {"joint 'j'", "velocity"}},
      {"no limit", edit(lim, ""), {"Joint [j]", "limits"}},
      {"zero axis", edit("<axis xyz='0 0 1'/>", "<axis xyz='0 0 0'/>"), {"joint 'j'", "<axis>", "non-zero"}},
      {"axis nan", edit("<axis xyz='0 0 1'/>", "<axis xyz='0 nan 1'/>"), {"axis", "joint [j]"}},
      {"origin overflow", edit("<origin xyz='0 0 0.1'/>", "<origin xyz='0 0 1e999'/>"), {"1e999", "joint [j]"}},
      {"origin far away", edit("<origin xyz='0 0 0.1'/>", "<origin xyz='0 0 1e30'/>"), {"joint 'j'", "<origin> xyz"}},
      {"origin rpy nan", edit("<origin xyz='0 0 0.1'/>", "<origin xyz='0 0 0.1' rpy='0 nan 0'/>"), {"nan", "joint [j]"}},
      {"floating", edit("type='revolute'", "type='floating'"), {"joint 'j'", "floating"}},
      {"planar", edit("type='revolute'", "type='planar'"), {"joint 'j'", "planar"}},
      {"unknown type", edit("type='revolute'", "type='spinning'"), {"spinning"}},
      {"continuous with a negative effort", edit("type='revolute'", "type='continuous'",
                                                 edit(lim, "<limit effort='-1' velocity='1'/>")),
       {"joint 'j'", "effort"}},
  });
  // a continuous joint has no range: limits other than effort and velocity do not apply
  const RobotMjcf r = urdf_to_mjcf(edit("type='revolute'", "type='continuous'", edit(lim, "<limit effort='1' velocity='1'/>")), {});
  ASSERT_EQ(r.joints.size(), 1u);
  EXPECT_FALSE(r.joints[0].limited);
  // huge and tiny finite axes are directions like any other
  for (const char* axis : {"0 0 1e300", "0 0 1e-300", "1e-310 0 0"}) {
    const RobotMjcf a = urdf_to_mjcf(edit("<axis xyz='0 0 1'/>", std::string("<axis xyz='") + axis + "'/>"), {});
    const std::string xml = a.worldbody_xml;
    EXPECT_NE(xml.find("axis=\"0 0 1\"") == std::string::npos ? xml.find("axis=\"1 0 0\"") : 0, std::string::npos) << axis;
  }
}

TEST(UrdfToMjcfTest, NonTreesAreErrorsNotEndlessWalks) {
  expect_rejected({
      // arm -> c -> arm: 'arm' is the child of j and of the loop joint (urdfdom keeps the last)
      {"loop through the root's chain",
       edit(kMore, massive_link("c") + fixed_joint("jc", "arm", "c") + fixed_joint("back", "c", "arm") + kMore),
       {"link 'arm'", "child of two joints", "'back'"}},
      // c <-> d: a loop of its own, no link without a parent in it, so the root is still 'base'
      {"loop cut off from the root",
       edit(kMore, massive_link("c") + massive_link("d") + fixed_joint("jcd", "c", "d") + fixed_joint("jdc", "d", "c") + kMore),
       {"'c', 'd'", "not connected to the root link 'base'"}},
      {"joint from a link to itself", edit(kMore, massive_link("c") + fixed_joint("self", "c", "c") + kMore),
       {"joint 'self'", "to itself"}},
      {"parent link missing", edit(kMore, massive_link("c") + fixed_joint("jc", "nowhere", "c") + kMore),
       {"parent link [nowhere]", "joint [jc]"}},
      {"two roots", edit(kMore, massive_link("c") + kMore), {"Two root links"}},
      {"duplicate link", edit(kMore, massive_link("arm") + kMore), {"link 'arm' is not unique"}},
      {"too deep", chain(kMaxChainDepth + 1), {"link 'l64'", "65 links from the root", "at most 64"}},
  });
  // the deepest chain accepted loads into MuJoCo, in both forms
  const std::string deepest = chain(kMaxChainDepth);
  for (MjcfForm form : {MjcfForm::kScene, MjcfForm::kDynamics}) {
    MjcfOptions o;
    o.form = form;
    const RobotMjcf r = urdf_to_mjcf(deepest, o);
    EXPECT_EQ(load_model_from_xml(standalone_mjcf(r))->nv, kMaxChainDepth - 1);
  }
}

// Runs f on a thread with a stack of `bytes` (the main thread's 8 MB would hide recursion
// on inputs small enough for a unit test).
void run_on_small_stack(size_t bytes, const std::function<void()>& f) {
  pthread_attr_t attr;
  ASSERT_EQ(pthread_attr_init(&attr), 0);
  ASSERT_EQ(pthread_attr_setstacksize(&attr, bytes), 0);
  pthread_t thread;
  auto call = [](void* p) -> void* {
    (*static_cast<const std::function<void()>*>(p))();
    return nullptr;
  };
  ASSERT_EQ(pthread_create(&thread, &attr, call, const_cast<std::function<void()>*>(&f)), 0);
  pthread_join(thread, nullptr);
  pthread_attr_destroy(&attr);
}

TEST(UrdfToMjcfTest, VeryDeepChainsAndNestingAreRejectedWithoutRecursion) {
  // 20000 links in one chain, on a 256 kB stack: a walk that recursed per link would need
  // megabytes (a recursive walk of ours, or urdfdom's model freeing each link from its
  // parent's destructor: 200000 links crash it on the main thread's 8 MB). Rejected by the
  // depth bound, and nothing on the way recurses per link.
  const std::string deep = chain(20000);
  std::string m;
  run_on_small_stack(256 << 10, [&] { m = message_of(deep); });
  EXPECT_NE(m.find("links from the root"), std::string::npos) << m.substr(0, 300);
  // XML nested a million elements deep (tinyxml, under urdfdom, recurses per level)
  std::string nested = "<robot name='n'>";
  for (int i = 0; i < 1000000; ++i) nested += "<a>";
  for (int i = 0; i < 1000000; ++i) nested += "</a>";
  nested += "</robot>";
  std::string n;
  run_on_small_stack(256 << 10, [&] { n = message_of(nested); });
  EXPECT_NE(n.find("nested deeper than 100"), std::string::npos) << n;
  EXPECT_NE(message_of("<robot name='x'><link name='a'/><joint").find("not well-formed XML"), std::string::npos);
}

TEST(UrdfToMjcfTest, NamesMustBeUtf8WithoutControlCharacters) {
  expect_rejected({
      {"link name not UTF-8", edit("name='arm'", "name='arm\xFF'", edit("child link='arm'", "child link='arm\xFF'")),
       {"URDF link name", "UTF-8", "\\xFF"}},
      {"joint name not UTF-8", edit("joint name='j'", "joint name='j\xC3'"), {"URDF joint name", "UTF-8"}},
      {"robot name not UTF-8", edit("robot name='tiny'", "robot name='t\xE2\x82'"), {"URDF robot name", "UTF-8"}},
      {"empty joint name", edit("joint name='j'", "joint name=''"), {"URDF joint name", "non-empty"}},
      {"tab in a name", edit("joint name='j'", "joint name='a&#9;b'"), {"URDF joint name", "control characters"}},
  });
  // UTF-8 names are fine
  EXPECT_NO_THROW(urdf_to_mjcf(edit("name='arm'", "name='arm_\xC3\xBC'", edit("child link='arm'", "child link='arm_\xC3\xBC'")), {}));
}

TEST(UrdfToMjcfTest, BrokenGeometryIsAnError) {
  const std::string box = "<box size='0.1 0.1 0.1'/>";
  expect_rejected({
      {"box size nan", edit(box, "<box size='0.1 nan 0.1'/>"), {"collision", "Link [arm]"}},
      {"negative box", edit(box, "<box size='0.1 -0.1 0.1'/>"), {"link 'arm' <collision>", "box size y"}},
      {"sphere radius 0", edit(box, "<sphere radius='0'/>"), {"link 'arm' <collision>", "sphere radius"}},
      {"huge cylinder", edit(box, "<cylinder radius='0.1' length='1e9'/>"), {"link 'arm' <collision>", "cylinder length"}},
      {"visual nan", edit("</link><joint", "<visual><geometry><sphere radius='nan'/></geometry></visual></link><joint"),
       {"visual", "Link [arm]"}},
  });
}

// console_bridge has one process-wide handler: urdf_to_mjcf must capture urdfdom's output
// only while it parses and give the previous handler back, also when it throws.
TEST(UrdfToMjcfTest, UrdfdomLogIsCapturedDuringTheParseOnly) {
  struct Recorder : console_bridge::OutputHandler {
    void log(const std::string& text, console_bridge::LogLevel, const char*, int) override { seen.push_back(text); }
    std::vector<std::string> seen;
  } recorder;
  console_bridge::OutputHandler* const before = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&recorder);
  const console_bridge::LogLevel level = console_bridge::getLogLevel();
  console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
  EXPECT_THROW(urdf_to_mjcf(edit("<mass value='1'/>", "<mass value='nan'/>"), {}), InputError);
  EXPECT_TRUE(recorder.seen.empty()) << recorder.seen.front();  // urdfdom's errors went into the exception
  EXPECT_EQ(console_bridge::getLogLevel(), console_bridge::CONSOLE_BRIDGE_LOG_ERROR);
  CONSOLE_BRIDGE_logError("after the parse");
  ASSERT_EQ(recorder.seen.size(), 1u);
  EXPECT_EQ(recorder.seen[0], "after the parse");
  EXPECT_EQ(console_bridge::getOutputHandler(), &recorder);
  console_bridge::setLogLevel(level);
  console_bridge::useOutputHandler(before);
}

}  // namespace
}  // namespace mrms
