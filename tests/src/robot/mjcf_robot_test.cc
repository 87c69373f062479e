// Tests src/robot/mjcf_robot.h: a small MJCF arm written here (degrees, euler angles,
// default classes, geom-derived inertia) against its hand-computed M(q) and Jacobian; the
// shipped Panda exported to MJCF against the URDF route (the same metrics to 1e-12); and
// hostile MJCF rejected with messages naming the element, body or joint.
#include "src/robot/mjcf_robot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "src/common/errors.h"
#include "src/robot/mjcf_dialect.h"
#include "src/robot/mujoco_adapter.h"
#include "src/robot/posture_metrics.h"
#include "src/robot/robot.h"
#include "tests/support/tool_run.h"

namespace mrms {
namespace {

namespace fs = std::filesystem;

fs::path write_temp(const std::string& name, const std::string& text) {
  const fs::path d = testing::fresh_temp_dir("mjcf_robot_test");
  fs::create_directories(d);
  std::ofstream(d / name) << text;
  return d / name;
}

Robot load(const std::string& text, const std::string& flange = "tip") {
  RobotOptions o;
  o.urdf_path = write_temp("arm.xml", text).string();
  o.flange_link = flange;
  return Robot(o);
}

std::string error_of(const std::string& body) {
  try {
    load("<mujoco model=\"bad\">" + body + "</mujoco>");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A planar arm in the x-y plane: hinge j1 at the origin, hinge j2 at (1, 0, 0) in link1,
// point-like masses m1 = 1 kg at 1 m, m2 = 2 kg at 0.5 m beyond j2 (izz 1e-9 each). In
// degrees, with link2 placed by an euler rotation of 0 and a default class for the joints.
const char* kPlanarArm = R"(<?xml version="1.0"?>
<!-- a test arm -->
<mujoco model="planar">
  <compiler angle="degree" eulerseq="xyz"/>
  <default><joint type="hinge" axis="0 0 1" armature="0"/><default class="wide"><joint range="-170 170"/></default></default>
  <asset><mesh name="m" file="/nonexistent/link.stl"/></asset>
  <worldbody>
    <geom type="plane" size="1 1 0.1"/>
    <body name="link1">
      <joint name="j1" limited="false"/>
      <inertial pos="1 0 0" mass="1" diaginertia="1e-9 1e-9 1e-9"/>
      <geom type="capsule" fromto="0 0 0 1 0 0" size="0.02" mass="0"/>
      <geom type="mesh" mesh="m"/>
      <body name="link2" pos="1 0 0" euler="0 0 0">
        <joint name="j2" class="wide" limited="true"/>
        <inertial pos="0.5 0 0" mass="2" diaginertia="1e-9 1e-9 1e-9"/>
        <body name="tip" pos="0.5 0 0"/>
      </body>
    </body>
  </worldbody>
  <actuator><motor joint="j1"/><motor joint="j2" gear="2" forcelimited="true" forcerange="-5 4"/></actuator>
</mujoco>
)";

TEST(MjcfRobotTest, SmallArmMatchesItsHandComputedDynamics) {
  const Robot r = load(kPlanarArm);
  ASSERT_EQ(r.dof(), 2);
  EXPECT_EQ(r.joints()[0].name, "j1");
  EXPECT_FALSE(r.joints()[0].limited);
  EXPECT_TRUE(r.joints()[1].limited);
  EXPECT_NEAR(r.joints()[1].upper, 170.0 * M_PI / 180.0, 1e-12);  // degrees compiled to radians
  EXPECT_NEAR(r.total_mass_kg(), 3.0, 1e-12);
  // effort limits from force-limited motors: |gear| max |forcerange|; none without a limit
  EXPECT_EQ(r.joints()[0].effort_limit, 0.0);
  EXPECT_EQ(r.joints()[1].effort_limit, 10.0);
  EXPECT_FALSE(r.mjcf().warnings.empty());  // the mesh geom, the asset and the actuator
  RobotKinematics kin(r);
  const PointOfInterest p = r.point("tip");
  for (double q2 : {0.0, 0.7, -2.1}) {
    const double q1 = 0.4;
    kin.set_posture(Eigen::Vector2d(q1, q2));
    const Eigen::MatrixXd M = kin.mass_matrix();
    const double m1 = 1, m2 = 2, l1 = 1, l2 = 0.5, izz = 1e-9;
    EXPECT_NEAR(M(0, 0), m1 * l1 * l1 + m2 * (l1 * l1 + l2 * l2 + 2 * l1 * l2 * std::cos(q2)) + 2 * izz, 1e-12);
    EXPECT_NEAR(M(0, 1), m2 * (l2 * l2 + l1 * l2 * std::cos(q2)) + izz, 1e-12);
    EXPECT_NEAR(M(1, 1), m2 * l2 * l2 + izz, 1e-12);
    Matrix3Xd Jv, Jw;
    kin.point_jacobian(p, &Jv, &Jw);
    EXPECT_NEAR(Jv(0, 0), -l1 * std::sin(q1) - l2 * std::sin(q1 + q2), 1e-12);
    EXPECT_NEAR(Jv(1, 0), l1 * std::cos(q1) + l2 * std::cos(q1 + q2), 1e-12);
    EXPECT_NEAR(Jv(0, 1), -l2 * std::sin(q1 + q2), 1e-12);
    EXPECT_NEAR(Jv(1, 1), l2 * std::cos(q1 + q2), 1e-12);
  }
}

// Agreement of two metrics values: the routes differ only in rounding (the exported text
// carries 17 digits, MuJoCo re-diagonalises the inertias it reads back), ~10 ulp in M and
// J. Lambda_v_inv and positions agree to 1e-12; a mass is an inverse eigenvalue of
// Lambda_v_inv, whose rounding error grows with the principal-mass ratio (Weyl: relative
// error <= |dLambda| / lambda_min = eps m3/m1): 1e-12 plus 1e-15 m3/m1 (~1e-12 at the TCP,
// ratio ~10; 5e-9 at a point near panda_link4's axis, ratio ~5e6).
void expect_same(double a, double b, const std::string& what, double mass_ratio = 0.0) {
  EXPECT_NEAR(a, b, (1e-12 + 1e-15 * mass_ratio) * std::max(1.0, std::abs(b))) << what;
}

TEST(MjcfRobotTest, ExportedPandaGivesTheUrdfRoutesMetrics) {
  for (bool hand : {true, false}) {
    RobotOptions uo;
    uo.hand = hand;
    const Robot urdf(uo);
    // the Panda's scene form (every link a body, with its geoms) as a standalone MJCF file
    const Robot full{RobotOptions{}};
    RobotOptions mo;
    mo.urdf_path = write_temp("panda.xml", export_robot_mjcf(full.mjcf())).string();
    if (!hand) mo.drop_subtrees = {"panda_hand"};
    // the exported Panda is another file than the shipped one: its flange and TCP are named
    mo.flange_link = "panda_link8";
    mo.tcp_offset_F = Eigen::Vector3d(0.0, 0.0, 0.1034);
    const Robot mjcf(mo);
    ASSERT_EQ(mjcf.dof(), 7);
    EXPECT_NEAR(mjcf.total_mass_kg(), urdf.total_mass_kg(), 1e-12);
    for (int j = 0; j < 7; ++j) {
      EXPECT_EQ(mjcf.joints()[j].name, urdf.joints()[j].name);
      EXPECT_EQ(mjcf.joints()[j].lower, urdf.joints()[j].lower);
      EXPECT_EQ(mjcf.joints()[j].upper, urdf.joints()[j].upper);
      EXPECT_EQ(mjcf.joints()[j].effort_limit, urdf.joints()[j].effort_limit);
    }
    RobotKinematics ku(urdf), km(mjcf);
    std::mt19937_64 rng(11);
    for (const char* point : {"tcp", "flange", "panda_link4:0.05,0,0.1"}) {
      if (!hand && std::string(point) == "tcp") continue;
      const PointOfInterest pu = urdf.point(point), pm = mjcf.point(point);
      for (int k = 0; k < 20; ++k) {
        Eigen::VectorXd q(7);
        for (int j = 0; j < 7; ++j)
          q[j] = std::uniform_real_distribution<double>(urdf.joints()[j].lower, urdf.joints()[j].upper)(rng);
        const PostureMetrics a = posture_metrics(ku, q, pu), b = posture_metrics(km, q, pm);
        const double ratio = a.principal.mass_ratio;
        expect_same(b.mrm_kg, a.mrm_kg, std::string(point) + " MRM", ratio);
        for (int i = 0; i < 3; ++i) {
          expect_same(b.principal.masses_kg[i], a.principal.masses_kg[i], "principal mass", ratio);
          expect_same(b.p_W[i], a.p_W[i], "position");
          for (int c = 0; c < 3; ++c) expect_same(b.Lambda_v_inv(i, c), a.Lambda_v_inv(i, c), "Lambda_v_inv");
        }
        expect_same(b.gim_kg32, a.gim_kg32, "GIM", ratio);
        const Eigen::MatrixXd Mu = (ku.set_posture(q), ku.mass_matrix()), Mm = (km.set_posture(q), km.mass_matrix());
        EXPECT_LE((Mu - Mm).cwiseAbs().maxCoeff(), 1e-12) << point;
      }
    }
  }
}

TEST(MjcfRobotTest, HostileFilesAreRejectedNamingWhatIsWrong) {
  const std::string arm =
      "<worldbody><body name=\"a\"><joint name=\"j\" axis=\"0 0 1\"/>"
      "<inertial pos=\"0 0 0\" mass=\"1\" diaginertia=\"0.1 0.1 0.1\"/></body></worldbody>";
  EXPECT_EQ(error_of(arm), "");
  EXPECT_NE(error_of("<include file=\"/etc/passwd\"/>" + arm).find("line 1: <include>: refused: it reads another file"), std::string::npos);
  EXPECT_NE(error_of("<worldbody><body name=\"a\"><freejoint name=\"f\"/><inertial pos=\"0 0 0\" mass=\"1\" "
                     "diaginertia=\"0.1 0.1 0.1\"/></body></worldbody>")
                .find("MJCF joint 'f' (body 'a'): a free or ball joint"),
            std::string::npos);
  EXPECT_NE(error_of("<worldbody><body><joint name=\"j\"/><inertial pos=\"0 0 0\" mass=\"1\" diaginertia=\"0.1 0.1 0.1\"/>"
                     "</body></worldbody>")
                .find("MJCF body #1 has no name"),
            std::string::npos);
  EXPECT_NE(error_of("<worldbody><body name=\"a\"><joint/><inertial pos=\"0 0 0\" mass=\"1\" diaginertia=\"0.1 0.1 0.1\"/>"
                     "</body></worldbody>")
                .find("has no name; expected every joint named"),
            std::string::npos);
  EXPECT_NE(error_of("<actuator><motor joint=\"j\" forcelimited=\"true\" forcerange=\"-1 x\"/></actuator>" + arm)
                .find("line 1: <motor> forcerange=\"-1 x\": expected numbers"),
            std::string::npos);
  EXPECT_NE(error_of("<worldbody><body name=\"a\"></worldbody>").find("MJCF: not well-formed XML"), std::string::npos);
  EXPECT_NE(error_of("<worldbody><body name=\"a\"/></worldbody>").find("no joint"), std::string::npos);
  // a moving body without mass: MuJoCo's own check, passed on
  EXPECT_NE(error_of("<worldbody><body name=\"a\"><joint name=\"j\"/></body></worldbody>").find("MuJoCo rejected the model"),
            std::string::npos);
  EXPECT_NE(error_of("<worldbody><body name=\"a\" pos=\"1e3 0 0\"><joint name=\"j\"/><inertial pos=\"0 0 0\" mass=\"1\" "
                     "diaginertia=\"0.1 0.1 0.1\"/></body></worldbody>")
                .find("MJCF body 'a': pos is not within 100 m"),
            std::string::npos);
  EXPECT_NE(error_of("<worldbody><body name=\"a\"><joint name=\"j\"/><inertial pos=\"0 0 0\" mass=\"1e7\" "
                     "diaginertia=\"0.1 0.1 0.1\"/></body></worldbody>")
                .find("line 1: <inertial> mass=\"1e7\": expected a finite value in (0, 100000] kg"),
            std::string::npos);
  std::string deep = "<worldbody>";
  for (int i = 0; i < 120; ++i) deep += "<body name=\"b" + std::to_string(i) + "\">";
  for (int i = 0; i < 120; ++i) deep += "</body>";
  EXPECT_NE(error_of(deep + "</worldbody>").find("nested deeper than"), std::string::npos);
  try {
    RobotOptions o;
    o.urdf_path = write_temp("arm.xml", "<mujoco>" + arm + "</mujoco>").string();
    o.flange_link = "a";
    o.drop_subtrees = {"nothere"};
    Robot r(o);
    ADD_FAILURE() << "dropping a body that does not exist was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("robot MJCF '"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("no body named 'nothere'"), std::string::npos) << e.what();
  }
}

TEST(MjcfRobotTest, AMeshThatCarriesALinksMassIsRefusedNotDropped) {
  // link a's mass comes from its geoms (no <inertial>): without the mesh it would be the
  // capsule's alone, a lighter link and a smaller reflected mass than the file describes
  const std::string mesh_mass =
      "<asset><mesh name=\"m\" file=\"/nonexistent/a.stl\"/></asset><worldbody><body name=\"a\">"
      "<joint name=\"j\" type=\"hinge\"/><geom type=\"capsule\" fromto=\"0 0 0 0.3 0 0\" size=\"0.02\"/>"
      "<geom type=\"mesh\" mesh=\"m\"/><body name=\"tip\" pos=\"0.3 0 0\"/></body></worldbody>";
  const std::string e = error_of(mesh_mass);
  EXPECT_NE(e.find("line 1: <geom> mesh=\"m\": body 'a' is moved by a joint and its mass and inertia come from its geoms"),
            std::string::npos) << e;
  EXPECT_NE(e.find("expected an <inertial> element"), std::string::npos) << e;
  // with an <inertial> the mesh carries no mass (inertiafromgeom "auto"): dropped, accepted
  std::string with_inertial = mesh_mass;
  with_inertial.replace(with_inertial.find("<geom type=\"capsule\""), 0,
                        "<inertial pos=\"0.15 0 0\" mass=\"1\" diaginertia=\"0.01 0.01 0.01\"/>");
  EXPECT_EQ(error_of(with_inertial), "");
  // inertiafromgeom="true" makes the geoms count even then
  const std::string forced = error_of("<compiler inertiafromgeom=\"true\"/>" + with_inertial);
  EXPECT_NE(forced.find("its mass and inertia come from its geoms"), std::string::npos) << forced;
  EXPECT_EQ(error_of("<compiler inertiafromgeom=\"false\"/>" + with_inertial), "");
  // MuJoCo reads every <compiler>, in order, each setting only its own attributes (checked on
  // 2.2.2: a later inertiafromgeom="true" makes a stated link mass come from its geoms)
  const std::string later = error_of("<compiler inertiafromgeom=\"false\"/><compiler inertiafromgeom=\"true\"/>" + with_inertial);
  EXPECT_NE(later.find("its mass and inertia come from its geoms"), std::string::npos) << later;
  const std::string kept = error_of("<compiler inertiafromgeom=\"true\"/><compiler angle=\"radian\"/>" + with_inertial);
  EXPECT_NE(kept.find("its mass and inertia come from its geoms"), std::string::npos) << kept;
  EXPECT_EQ(error_of("<compiler inertiafromgeom=\"true\"/><compiler inertiafromgeom=\"false\"/>" + with_inertial), "");
}

// fusestatic is forced off in every <compiler>: a later one cannot fuse a body a point names
// away (the massless 'tip' would be fused into 'a')
TEST(MjcfRobotTest, EveryCompilerKeepsStaticBodies) {
  const std::string arm =
      "<compiler angle=\"radian\"/><compiler fusestatic=\"true\"/><worldbody><body name=\"a\">"
      "<joint name=\"j\" type=\"hinge\"/><inertial pos=\"0.15 0 0\" mass=\"1\" diaginertia=\"0.01 0.01 0.01\"/>"
      "<body name=\"tip\" pos=\"0.3 0 0\"/></body></worldbody>";
  const Robot robot = load("<mujoco>" + arm + "</mujoco>");
  EXPECT_NO_THROW(robot.point("flange"));  // the flange link, load's 'tip'
  EXPECT_NO_THROW(robot.point("tip"));
}

// An arm whose joints have anchors off the body origin, a non-zero ref and a slide: MuJoCo
// turns a hinge about its anchor by q - ref
const char* kJointsOffOrigin = R"(<mujoco model="off_origin">
  <compiler angle="radian" autolimits="true"/>
  <worldbody>
    <body name="a" pos="0.1 0 0.2" quat="0.9 0.1 0.2 0.3">
      <joint name="h1" axis="0 1 1" pos="0.05 -0.02 0.1" ref="0.4" range="-2 2"/>
      <inertial pos="0.2 0.01 0" mass="1.5" diaginertia="0.01 0.02 0.025"/>
      <body name="b" pos="0.4 0 0" euler="0.3 0.2 0.1">
        <joint name="s" type="slide" axis="1 0.5 0" pos="0.3 0 0" ref="0.01" range="-0.1 0.2"/>
        <joint name="h2" axis="0 0 1" pos="0 0.03 0"/>
        <inertial pos="0.1 0 0.02" mass="0.8" diaginertia="0.004 0.005 0.006"/>
        <site name="tip" pos="0.3 0.02 0" quat="0 1 0 0"/>
      </body>
    </body>
  </worldbody>
</mujoco>
)";

// positions of bodies as MuJoCo itself places them, from the file as reduced (not rewritten)
Eigen::Vector3d mujoco_position(const std::string& text, const std::string& body, const Eigen::VectorXd& q,
                                const Eigen::Vector3d& p_B = Eigen::Vector3d::Zero()) {
  const MjModelPtr m = load_model_from_xml(reduce_mjcf(text).text);
  const MjDataPtr d = make_data(m.get());
  set_posture_and_factor_inertia(m.get(), d.get(), q);
  return point_W(d.get(), body_id(m.get(), body), p_B);
}

TEST(MjcfRobotTest, TheFilesJointZeroIsHonoured) {
  // a hostile ref used to be dropped: the rewrite put the bodies elsewhere than MuJoCo does
  const Robot r = load(kJointsOffOrigin, "b");
  RobotKinematics kin(r);
  for (const Eigen::Vector3d& q : {Eigen::Vector3d(0.4, 0.01, 0.0), Eigen::Vector3d(-1.1, 0.15, 2.0)}) {
    kin.set_posture(q);
    for (const char* body : {"a", "b"}) {
      const Eigen::Vector3d ours = kin.point_position_W(r.point(std::string(body) + ":0.1,0.2,0.3"));
      EXPECT_LE((ours - mujoco_position(kJointsOffOrigin, body, q, Eigen::Vector3d(0.1, 0.2, 0.3))).norm(), 1e-14) << body;
    }
    // a site is a point: its frame in its body
    const Eigen::Isometry3d T = kin.body_pose_W(r.point("b").body_id);
    EXPECT_LE((kin.point_position_W(r.point("tip:0,0,0.1")) - T * Eigen::Vector3d(0.3, 0.02, -0.1)).norm(), 1e-14);
  }
}

// The arm with joints locked, written by hand: h1 at 0.9 folded into a's pose (about its
// anchor, by 0.9 - ref), s at 0.12 into b's (along its axis, by 0.12 - ref)
std::string locked_by_hand() {
  const Eigen::Quaterniond qa = Eigen::Quaterniond(0.9, 0.1, 0.2, 0.3).normalized();
  const Eigen::Vector3d anchor(0.05, -0.02, 0.1);
  const Eigen::AngleAxisd rot(0.9 - 0.4, Eigen::Vector3d(0, 1, 1).normalized());
  const Eigen::Vector3d pa = Eigen::Vector3d(0.1, 0, 0.2) + qa * (anchor - rot * anchor);
  const Eigen::Quaterniond qa2 = qa * Eigen::Quaterniond(rot);
  // b's frame from euler "0.3 0.2 0.1" (eulerseq xyz: rotating axes); the slide axis is in it
  const Eigen::Matrix3d Rb = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()) * Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()) *
                              Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ())).toRotationMatrix();
  const Eigen::Vector3d pb = Eigen::Vector3d(0.4, 0, 0) + Rb * Eigen::Vector3d(1, 0.5, 0).normalized() * (0.12 - 0.01);
  std::ostringstream s;
  s.precision(17);
  s << "<mujoco><compiler angle=\"radian\" autolimits=\"true\"/><worldbody><body name=\"a\" pos=\"" << pa.x() << " "
    << pa.y() << " " << pa.z() << "\" quat=\"" << qa2.w() << " " << qa2.x() << " " << qa2.y() << " " << qa2.z()
    << "\"><inertial pos=\"0.2 0.01 0\" mass=\"1.5\" diaginertia=\"0.01 0.02 0.025\"/><body name=\"b\" pos=\"" << pb.x()
    << " " << pb.y() << " " << pb.z() << "\" euler=\"0.3 0.2 0.1\"><joint name=\"h2\" axis=\"0 0 1\" pos=\"0 0.03 0\"/>"
    << "<inertial pos=\"0.1 0 0.02\" mass=\"0.8\" diaginertia=\"0.004 0.005 0.006\"/></body></body></worldbody></mujoco>";
  return s.str();
}

TEST(MjcfRobotTest, ALockedJointIsTheJointRemovedAtItsValue) {
  RobotOptions o;
  o.urdf_path = write_temp("off_origin.xml", kJointsOffOrigin).string();
  o.flange_link = "b";
  o.locked_joints = {{"h1", 0.9}, {"s", 0.12}};
  const Robot locked(o);
  const Robot by_hand = load(locked_by_hand(), "b");
  ASSERT_EQ(locked.dof(), 1);
  EXPECT_EQ(locked.joints()[0].name, "h2");
  RobotKinematics ka(locked), kb(by_hand);
  for (double q : {-2.0, 0.3, 1.7}) {
    const Eigen::VectorXd v = Eigen::VectorXd::Constant(1, q);
    ka.set_posture(v);
    kb.set_posture(v);
    EXPECT_NEAR(ka.mass_matrix()(0, 0), kb.mass_matrix()(0, 0), 1e-15);
    Matrix3Xd Ja, Jb;
    ka.point_jacobian(locked.point("b:0.1,0,0"), &Ja, nullptr);
    kb.point_jacobian(by_hand.point("b:0.1,0,0"), &Jb, nullptr);
    EXPECT_LE((Ja - Jb).cwiseAbs().maxCoeff(), 1e-14);
    EXPECT_LE((ka.point_position_W(locked.point("b")) - kb.point_position_W(by_hand.point("b"))).norm(), 1e-14);
  }
  // and it is MuJoCo's own placement of the unlocked file at those values
  const Eigen::Vector3d full(0.9, 0.12, 0.5);
  ka.set_posture(Eigen::VectorXd::Constant(1, 0.5));
  EXPECT_LE((ka.point_position_W(locked.point("b:0.1,0.2,0.3")) -
             mujoco_position(kJointsOffOrigin, "b", full, Eigen::Vector3d(0.1, 0.2, 0.3))).norm(), 1e-14);
  // a lock after a free joint of the same body cannot be folded into the body's pose
  o.urdf_path = write_temp("off_origin.xml", kJointsOffOrigin).string();  // (write_temp starts a fresh folder)
  o.locked_joints = {{"h2", 0.0}};
  try {
    Robot r(o);
    ADD_FAILURE() << "a lock after a free joint was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("joint 'h2' is locked but follows a joint that is not"), std::string::npos) << e.what();
  }
  o.locked_joints = {{"s", 0.3}};
  try {
    Robot r(o);
    ADD_FAILURE() << "a lock outside the range was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("locked joint 's' = 0.3: outside its limits [-0.1, 0.2] m"), std::string::npos) << e.what();
  }
}

TEST(MjcfRobotTest, MjcfIsRecognisedByItsRootElement) {
  EXPECT_TRUE(looks_like_mjcf("<mujoco/>"));
  EXPECT_TRUE(looks_like_mjcf("<?xml version=\"1.0\"?>\n<!-- c -->\n<mujoco model=\"x\">"));
  EXPECT_FALSE(looks_like_mjcf("<?xml version=\"1.0\"?><robot name=\"r\">"));
  EXPECT_FALSE(looks_like_mjcf("<mujocox>"));
  EXPECT_FALSE(looks_like_mjcf(""));
}

}  // namespace
}  // namespace mrms
