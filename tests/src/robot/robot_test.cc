#include "src/robot/robot.h"

#include <gtest/gtest.h>
#include "tests/support/tool_run.h"

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "src/common/errors.h"
#include "src/robot/mujoco_adapter.h"
#include "src/robot/posture_metrics.h"

namespace mrms {
namespace {

const Eigen::VectorXd kQmin = (Eigen::VectorXd(7) << 1.81, -1.76, -0.75, -2.43, -2.35, 1.86, -2.27).finished();
const Eigen::VectorXd kQmax = (Eigen::VectorXd(7) << 1.06, -0.98, -0.78, -2.30, -2.08, 2.63, -1.70).finished();

// Modified (Craig) DH forward kinematics written from the table of Gaz et al. 2019:
// an independent route to the flange pose.
Eigen::Isometry3d dh_flange(const Eigen::VectorXd& q) {
  const double a[7] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};
  const double d[7] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
  const double alpha[7] = {0, -M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2, M_PI / 2};
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 7; ++i) {
    T = T * Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX()) * Eigen::Translation3d(a[i], 0, 0) *
        Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(0, 0, d[i]);
  }
  return T * Eigen::Translation3d(0, 0, 0.107);
}

TEST(RobotTest, FlangePoseMatchesPublishedCheckValues) {
  const Robot robot(RobotOptions{});
  ASSERT_EQ(robot.dof(), 7);
  RobotKinematics kin(robot);
  const PointOfInterest flange = robot.point("flange");
  // DH check values printed to 5 decimals, hence 1e-5 m and 1e-5 on the axis
  struct Case {
    Eigen::VectorXd q;
    Eigen::Vector3d p, z;
  };
  for (const Case& c : {Case{kQmin, {0.39967, 0.00430, 0.65883}, {0.99996, 0.00891, 0.00176}},
                        Case{kQmax, {0.39974, -0.00040, 0.66325}, {0.99999, -0.00134, 0.00364}}}) {
    kin.set_posture(c.q);
    const Eigen::Isometry3d T = kin.link_pose_W(flange);
    EXPECT_LT((T.translation() - c.p).cwiseAbs().maxCoeff(), 1e-5 + 1e-12);
    EXPECT_LT((T.linear().col(2) - c.z).cwiseAbs().maxCoeff(), 1e-5 + 1e-12);
    // and the DH route agrees with the URDF/MuJoCo route to round-off
    const Eigen::Isometry3d T_dh = dh_flange(c.q);
    EXPECT_LT((T.matrix() - T_dh.matrix()).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(RobotTest, TcpIsOffsetAlongFlangeZ) {
  const Robot robot(RobotOptions{});
  RobotKinematics kin(robot);
  kin.set_posture(kQmin);
  const Eigen::Isometry3d F = kin.link_pose_W(robot.point("flange"));
  const Eigen::Vector3d p_tcp = kin.point_position_W(robot.point("tcp"));
  EXPECT_LT((p_tcp - (F.translation() + 0.1034 * F.linear().col(2))).norm(), 1e-12);
  const Eigen::Vector3d p_off = kin.point_position_W(robot.point("panda_link8:0,0,0.05"));
  EXPECT_LT((p_off - (F.translation() + 0.05 * F.linear().col(2))).norm(), 1e-12);
}

TEST(RobotTest, MassMatchesTheFacts) {
  // franka_description inertials: links 0-7 16.6919 kg, with hand and fingers 17.4519 kg
  // (link 0, 0.629769 kg, is welded to the base: the metrics model leaves it out)
  const Robot with_hand(RobotOptions{});
  EXPECT_NEAR(with_hand.total_mass_kg(), 17.4519, 1e-4);
  EXPECT_NEAR(mj_getTotalmass(load_model_from_xml(with_hand.mjcf_text()).get()), 17.4519 - 0.629769, 1e-4);
  RobotOptions o;
  o.hand = false;
  const Robot no_hand(o);
  EXPECT_NEAR(no_hand.total_mass_kg(), 16.6919, 1e-4);
  EXPECT_NEAR(mj_getTotalmass(load_model_from_xml(no_hand.mjcf_text()).get()), 16.6919 - 0.629769, 1e-4);
}

TEST(RobotTest, JacobianMatchesFiniteDifferencesOfPosition) {
  const Robot robot(RobotOptions{});
  RobotKinematics kin(robot);
  const PointOfInterest tcp = robot.point("tcp");
  kin.set_posture(kQmax);
  Matrix3Xd J_v, J_w;
  kin.point_jacobian(tcp, &J_v, &J_w);
  for (int k = 0; k < 7; ++k) {
    // central difference, h = 1e-6 rad: truncation ~h^2 * 1 m = 1e-12, round-off 1e-16/1e-6
    const double h = 1e-6;
    Eigen::VectorXd qp = kQmax, qm = kQmax;
    qp[k] += h;
    qm[k] -= h;
    kin.set_posture(qp);
    const Eigen::Vector3d pp = kin.point_position_W(tcp);
    kin.set_posture(qm);
    const Eigen::Vector3d pm = kin.point_position_W(tcp);
    EXPECT_LT(((pp - pm) / (2 * h) - J_v.col(k)).norm(), 1e-8) << "joint " << k;
  }
}

TEST(RobotTest, ArmatureAddsToTheDiagonal) {
  const Robot plain(RobotOptions{});
  RobotOptions o;
  o.armature_kgm2 = 0.1;
  const Robot with_rotor(o);
  RobotKinematics a(plain), b(with_rotor);
  a.set_posture(kQmin);
  b.set_posture(kQmin);
  const Eigen::MatrixXd d = b.mass_matrix() - a.mass_matrix();
  EXPECT_LT((d - 0.1 * Eigen::MatrixXd::Identity(7, 7)).cwiseAbs().maxCoeff(), 1e-12);
  // more inertia everywhere: the MRM can only grow
  const double m0 = posture_metrics(a, kQmin, plain.point("tcp")).mrm_kg;
  const double m1 = posture_metrics(b, kQmin, with_rotor.point("tcp")).mrm_kg;
  EXPECT_GT(m1, m0);
}

std::string robot_test_data(const std::string& name) {
  return std::string(MRMS_SOURCE_DIR) + "/tests/src/robot/data/" + name;
}

TEST(RobotTest, HalfSolveEqualsMujocosAndGivesLambda) {
  // our three-right-hand-side half solve against mj_solveM2 (bit for bit: same operations
  // in the same order), on serial chains with welded links and a prismatic joint, and on a
  // branched tree; then H H^T against the dense route J_v M^-1 J_v^T
  struct Case {
    std::string urdf, flange, point;
  };
  for (const Case& c : {Case{"", "panda_link8", "tcp"}, Case{robot_test_data("welded_arm.urdf"), "tip", "tip:0,0.01,0.02"},
                        Case{robot_test_data("branched_arms.urdf"), "left_lower", "left_lower:0.25,0,0"},
                        Case{robot_test_data("branched_arms.urdf"), "right_lower", "right_lower:0.2,0,0"}}) {
    RobotOptions o;
    o.urdf_path = c.urdf;
    o.flange_link = c.flange;
    const Robot robot(o);
    RobotKinematics kin(robot);
    const PointOfInterest poi = robot.point(c.point);
    const int n = robot.dof();
    // the reference: MuJoCo's own calls on the same document, compiled and factorised here
    const MjModelPtr m = load_model_from_xml(robot.mjcf_text());
    const MjDataPtr d = make_data(m.get());
    std::mt19937_64 rng(21);
    for (int trial = 0; trial < 10; ++trial) {
      Eigen::VectorXd q(n);
      for (int i = 0; i < n; ++i) {
        const JointInfo& j = robot.joints()[i];
        q[i] = std::uniform_real_distribution<double>(j.limited ? j.lower : -3.0, j.limited ? j.upper : 3.0)(rng);
      }
      kin.set_posture(q);
      kin.compute_point_jacobian(poi);
      kin.half_solve_point_jacobian();
      for (int i = 0; i < n; ++i) d->qpos[i] = q[i];
      mj_kinematics(m.get(), d.get());
      mj_comPos(m.get(), d.get());
      mj_crb(m.get(), d.get());
      mj_factorM(m.get(), d.get());
      std::vector<mjtNum> jac(kin.jacobian_v().data(), kin.jacobian_v().data() + 3 * n), ref(3 * n);
      mj_solveM2(m.get(), d.get(), ref.data(), jac.data(), 3);
      const auto H = kin.half_solved_jacobian_v();
      for (int k = 0; k < 3 * n; ++k) EXPECT_EQ(H.data()[k], ref[k]) << c.point << " entry " << k;
      const Matrix3Xd J_v = kin.jacobian_v();
      const Eigen::Matrix3d dense = lambda_v_inv(kin.mass_matrix(), J_v);
      const Eigen::Matrix3d from_half = H * H.transpose();
      EXPECT_LT((from_half - dense).cwiseAbs().maxCoeff(), 1e-12 * dense.cwiseAbs().maxCoeff()) << c.point;
    }
  }
}

TEST(RobotTest, PostureMetricsMatchDenseRoutesForAnyDofCount) {
  // the pipeline's fixed-size products (6 and 7 dofs) and its general loop (other n)
  // against the dense routes: Lambda_v_inv = J_v M^-1 J_v^T by Cholesky of the full M, and
  // the manipulabilities from the Jacobians themselves
  std::ifstream in(default_panda_urdf_path());
  std::stringstream text;
  text << in.rdbuf();
  std::string six = text.str();
  const std::string j7 = "<joint name=\"panda_joint7\" type=\"revolute\">";
  ASSERT_NE(six.find(j7), std::string::npos);
  six.replace(six.find(j7), j7.size(), "<joint name=\"panda_joint7\" type=\"fixed\">");
  const std::string six_path = (mrms::testing::fresh_created_temp_dir("robot_test_six_dof") / "panda_six_dof.urdf").string();
  std::ofstream(six_path) << six;
  struct Case {
    std::string urdf, flange, point;
    int dof;
  };
  for (const Case& c : {Case{"", "panda_link8", "tcp", 7}, Case{six_path, "panda_link8", "tcp", 6},
                        Case{robot_test_data("welded_arm.urdf"), "tip", "tip:0,0.01,0.02", 3},
                        Case{robot_test_data("branched_arms.urdf"), "left_lower", "left_lower:0.25,0,0", 5}}) {
    RobotOptions o;
    o.urdf_path = c.urdf;
    o.flange_link = c.flange;
    if (c.point == "tcp") o.tcp_offset_F = Eigen::Vector3d(0.0, 0.0, 0.1034);  // a copy of the Panda names its TCP
    const Robot robot(o);
    ASSERT_EQ(robot.dof(), c.dof);
    RobotKinematics kin(robot);
    const PointOfInterest poi = robot.point(c.point);
    std::mt19937_64 rng(23);
    for (int trial = 0; trial < 10; ++trial) {
      Eigen::VectorXd q(c.dof);
      for (int i = 0; i < c.dof; ++i) {
        const JointInfo& j = robot.joints()[i];
        q[i] = std::uniform_real_distribution<double>(j.lower, j.upper)(rng);
      }
      const PostureMetrics pm = posture_metrics(kin, q, poi);
      Matrix3Xd J_v, J_w;
      kin.point_jacobian(poi, &J_v, &J_w);
      const Eigen::Matrix3d dense = lambda_v_inv(kin.mass_matrix(), J_v);
      EXPECT_LT((pm.Lambda_v_inv - dense).cwiseAbs().maxCoeff(), 1e-12 * dense.cwiseAbs().maxCoeff()) << c.dof;
      EXPECT_EQ(pm.Lambda_v_inv, pm.Lambda_v_inv.transpose());
      // both go through det(J J^T), which squares the condition of J: near a singularity
      // (the 6-dof arm reaches w ~ 1e-4 here) the absolute error is ~1e-14, not relative
      const double w = manipulability(J_v, J_w), wc = coupled_manipulability(J_v, J_w);
      EXPECT_NEAR(pm.manipulability, w, 1e-12 * w + 1e-13) << c.dof;
      EXPECT_NEAR(pm.coupled_manipulability, wc, 1e-12 * std::abs(wc) + 1e-13) << c.dof;
      EXPECT_LT((pm.p_W - kin.point_position_W(poi)).norm(), 1e-15);
    }
  }
}

TEST(RobotTest, LambdaFromSparseFactorMatchesDenseRoute) {
  const Robot robot(RobotOptions{});
  RobotKinematics kin(robot);
  kin.set_posture(kQmin);
  Matrix3Xd J_v, J_w;
  kin.point_jacobian(robot.point("tcp"), &J_v, &J_w);
  const Eigen::Matrix3d sparse = kin.lambda_v_inv(J_v);
  const Eigen::Matrix3d dense = lambda_v_inv(kin.mass_matrix(), J_v);
  EXPECT_LT((sparse - dense).cwiseAbs().maxCoeff(), 1e-12 * dense.cwiseAbs().maxCoeff());
}

TEST(RobotTest, BadInputIsRejectedWithAMessage) {
  const Robot robot(RobotOptions{});
  EXPECT_THROW(robot.point("no_such_link"), InputError);
  EXPECT_THROW(robot.point("panda_link8:1,2"), InputError);
  EXPECT_THROW(robot.point("panda_link8:1,x,2"), InputError);
  Eigen::VectorXd q = kQmin;
  q[3] = 0.5;  // joint 4 range is [-3.0718, -0.0698]
  try {
    robot.check_posture(q, false);
    FAIL() << "posture outside the limits accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("panda_joint4"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(robot.check_posture(q, true));
  EXPECT_THROW(robot.check_posture(Eigen::VectorXd::Zero(6), true), InputError);
  q[3] = std::nan("");
  EXPECT_THROW(robot.check_posture(q, true), InputError);
  RobotOptions o;
  o.urdf_path = "/nonexistent/robot.urdf";
  EXPECT_THROW(Robot{o}, InputError);
}


std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A folder of this test process under the temp dir: tests of other checkouts may run at
// the same time and write files of the same names.
std::string own_temp_dir() {
  const std::string d = ::testing::TempDir() + "mrms_" + std::to_string(::getpid()) + "/";
  std::filesystem::create_directories(d);
  return d;
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = own_temp_dir() + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string message_of(const RobotOptions& o) {
  try {
    const Robot robot(o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

// The Panda's URDF with the mass of `link` set to `value`; empty if the link has no mass.
std::string panda_with_mass(const std::string& link, const std::string& value) {
  std::string urdf = read_file(default_panda_urdf_path());
  const auto at = urdf.find("<link name=\"" + link + "\">");
  const auto end = urdf.find("</link>", at);
  const auto mass = urdf.find("<mass value=\"", at);
  if (at == std::string::npos || mass == std::string::npos || mass > end) return "";
  const auto v = mass + std::string("<mass value=\"").size();
  return urdf.replace(v, urdf.find('"', v) - v, value);
}

// A broken inertial used to load as a massless link: with mass="nan" on a Panda link, the
// q_min MRM at the TCP came out 1.19 kg instead of 1.69 kg (a lower mass looks safer).
// Every link, every kind of broken mass: an error naming the file, the link and the mass.
TEST(RobotTest, BrokenMassOnAnyPandaLinkIsAnErrorNamingFileLinkAndMass) {
  const std::vector<std::string> links = {"panda_link0", "panda_link1", "panda_link2",    "panda_link3",
                                          "panda_link4", "panda_link5", "panda_link6",    "panda_link7",
                                          "panda_hand",  "panda_leftfinger", "panda_rightfinger"};
  int cases = 0;
  for (const std::string& link : links) {
    for (const char* value : {"nan", "-0.5", "0", "", "1e999", "one"}) {
      const std::string urdf = panda_with_mass(link, value);
      ASSERT_FALSE(urdf.empty()) << link;
      RobotOptions o;
      o.urdf_path = write_file("broken_mass.urdf", urdf);
      const std::string m = message_of(o);
      EXPECT_NE(m.find("broken_mass.urdf"), std::string::npos) << link << " " << value << ": " << m;
      EXPECT_NE(m.find(link), std::string::npos) << link << " " << value << ": " << m;
      EXPECT_NE(m.find("mass"), std::string::npos) << link << " " << value << ": " << m;
      ++cases;
    }
  }
  EXPECT_EQ(cases, 66);
  // the copy itself, unedited but for the written-back mass, is the shipped robot
  RobotOptions o;
  o.urdf_path = write_file("panda_copy.urdf", panda_with_mass("panda_link2", "0.646926"));
  o.flange_link = "panda_link8";  // a copy is another file: its flange and TCP are named
  o.tcp_offset_F = Eigen::Vector3d(0.0, 0.0, 0.1034);
  const Robot copy(o), shipped(RobotOptions{});
  RobotKinematics kc(copy), ks(shipped);
  EXPECT_EQ(posture_metrics(kc, kQmin, copy.point("tcp")).mrm_kg, posture_metrics(ks, kQmin, shipped.point("tcp")).mrm_kg);
}

TEST(RobotTest, AMasslessLinkHasNoInertialAndMustNotMove) {
  // without its <inertial> the hand is a massless welded link: the total loses its 0.73 kg
  std::string urdf = read_file(default_panda_urdf_path());
  const auto hand = urdf.find("<link name=\"panda_hand\">");
  const auto from = urdf.find("<inertial>", hand), to = urdf.find("</inertial>", hand) + std::string("</inertial>").size();
  RobotOptions o;
  o.urdf_path = write_file("massless_hand.urdf", std::string(urdf).erase(from, to - from));
  EXPECT_NEAR(Robot(o).total_mass_kg(), 17.4519 - 0.73, 1e-4);  // franka_description: the hand's 0.73 kg
  // a moving link without mass of its own or welded to it
  const auto link2 = urdf.find("<link name=\"panda_link2\">");
  const auto f2 = urdf.find("<inertial>", link2), t2 = urdf.find("</inertial>", link2) + std::string("</inertial>").size();
  o.urdf_path = write_file("massless_link2.urdf", std::string(urdf).erase(f2, t2 - f2));
  const std::string m = message_of(o);
  EXPECT_NE(m.find("'panda_link2' is moved by a joint but has no mass"), std::string::npos) << m;
}

TEST(RobotTest, OptionsOutsideTheirRangesAreRejected) {
  struct Case {
    std::string what;
    RobotOptions options;
    std::string in_message;
  };
  std::vector<Case> cases;
  auto with = [](auto change) {
    RobotOptions o;
    change(o);
    return o;
  };
  const std::string dir = mrms::testing::fresh_created_temp_dir("robot_test_options").string() + "/";
  cases.push_back({"negative armature", with([](RobotOptions& o) { o.armature_kgm2 = -1.0; }), "armature_kgm2"});
  cases.push_back({"huge armature", with([](RobotOptions& o) { o.armature_kgm2 = 1e300; }), "[0, 1000] kg m^2"});
  cases.push_back({"armature above the bound", with([](RobotOptions& o) { o.armature_kgm2 = 1000.5; }), "armature_kgm2"});
  cases.push_back({"armature nan", with([](RobotOptions& o) { o.armature_kgm2 = std::nan(""); }), "armature_kgm2"});
  cases.push_back({"huge TCP", with([](RobotOptions& o) { o.tcp_offset_F = {0, 0, 1e300}; }), "TCP offset"});
  cases.push_back({"TCP beyond 10 m", with([](RobotOptions& o) { o.tcp_offset_F = {0, -10.5, 0}; }), "within +-10 m"});
  cases.push_back({"TCP nan", with([](RobotOptions& o) { o.tcp_offset_F = {0, std::nan(""), 0}; }), "TCP offset"});
  cases.push_back({"flange not UTF-8", with([](RobotOptions& o) { o.flange_link = "panda_link8\xFF"; }), "flange link"});
  cases.push_back({"path not UTF-8", with([&](RobotOptions& o) { o.urdf_path = dir + "robot\xC3.urdf"; }), "robot URDF path"});
  cases.push_back({"a directory", with([&](RobotOptions& o) { o.urdf_path = dir; }), "is a directory"});
  cases.push_back({"an endless file", with([](RobotOptions& o) { o.urdf_path = "/dev/zero"; }), "larger than 64 MiB"});
  cases.push_back({"an empty file", with([&](RobotOptions& o) { o.urdf_path = write_file("empty.urdf", ""); }),
                   "not well-formed XML"});
  for (const Case& c : cases) {
    const std::string m = message_of(c.options);
    EXPECT_NE(m.find(c.in_message), std::string::npos) << c.what << ": " << m;
  }
  // the bounds themselves are accepted
  RobotOptions edge;
  edge.armature_kgm2 = kMaxArmature;
  edge.tcp_offset_F = {kMaxPointOffset_m, -kMaxPointOffset_m, kMaxPointOffset_m};
  EXPECT_NO_THROW(Robot{edge});
}

TEST(RobotTest, PointsAndPosturesOutsideTheirRangesAreRejected) {
  const Robot robot(RobotOptions{});
  EXPECT_NO_THROW(robot.point("panda_link7:10,-10,10"));
  for (const char* spec : {"panda_link7:0,0,10.01", "panda_link7:1e300,0,0", "panda_link7:0,-11,0"}) {
    try {
      robot.point(spec);
      ADD_FAILURE() << spec << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("within +-10 m"), std::string::npos) << e.what();
    }
  }
  // limits not enforced: still a bound on what a joint value can mean
  Eigen::VectorXd q = kQmin;
  q[2] = 99.0;
  EXPECT_NO_THROW(robot.check_posture(q, true));
  for (double v : {100.5, -1e300}) {
    q[2] = v;
    try {
      robot.check_posture(q, true);
      ADD_FAILURE() << v << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("panda_joint3"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("+-100 rad"), std::string::npos) << e.what();
    }
  }
}

// The largest options and offsets accepted keep every metric finite (no overflow for the
// output guard of the tools to catch): armature and TCP at their bounds, postures at the
// joint limits and far outside them.
TEST(RobotTest, ExtremeAcceptedOptionsGiveFiniteMetrics) {
  RobotOptions o;
  o.armature_kgm2 = kMaxArmature;
  o.tcp_offset_F = {kMaxPointOffset_m, -kMaxPointOffset_m, kMaxPointOffset_m};
  const Robot robot(o);
  RobotKinematics kin(robot);
  int regular = 0;
  for (const Eigen::VectorXd& q : {kQmin, Eigen::VectorXd(Eigen::VectorXd::Constant(7, kMaxJointValue)),
                                   Eigen::VectorXd(Eigen::VectorXd::Constant(7, -kMaxJointValue))}) {
    for (const char* point : {"tcp", "panda_link1:10,10,-10", "flange"}) {
      const PostureMetrics pm = posture_metrics(kin, q, robot.point(point));
      if (pm.status == MetricsStatus::kSingular) continue;  // unbounded values are reported as such
      ++regular;
      EXPECT_TRUE(std::isfinite(pm.mrm_kg) && pm.mrm_kg > 0.0) << point;
      EXPECT_TRUE(pm.principal.masses_kg.allFinite()) << point;
      EXPECT_TRUE(std::isfinite(pm.gim_kg32)) << point;
      EXPECT_TRUE(std::isfinite(pm.manipulability)) << point;
      EXPECT_TRUE(std::isfinite(pm.coupled_manipulability)) << point;
      EXPECT_TRUE(pm.Lambda_v_inv.allFinite()) << point;
    }
  }
  EXPECT_GE(regular, 3);  // at least q_min, a regular posture, at all three points
}

// A caller that names the file's kind gets the other kind refused (RobotFormatError) from
// the one read Robot makes; kAny takes either, by the root element.
// ---- locked joints (Pinocchio's buildReducedModel): the same robot as the file with the
// joint made fixed at that value, written by hand ----

std::string write_temp_file(const std::string& name, const std::string& text) {
  const std::filesystem::path d = testing::fresh_created_temp_dir("robot_lock_test");
  std::ofstream(d / name) << text;
  return (d / name).string();
}

TEST(RobotTest, ALockedUrdfJointIsTheJointMadeFixedAtItsValue) {
  // panda_joint4 at -1.9 rad: its origin (rpy pi/2 0 0, xyz 0.0825 0 0) turned by -1.9 about
  // its z axis, written as a fixed joint with the composed rpy
  const double v = -1.9;
  const Eigen::Matrix3d R = (Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(v, Eigen::Vector3d::UnitZ())).toRotationMatrix();
  const Eigen::Vector3d ypr = R.eulerAngles(2, 1, 0);  // URDF rpy: R = Rz(y) Ry(p) Rx(r)
  std::string urdf = read_file(default_panda_urdf_path());
  const auto at = urdf.find("<joint name=\"panda_joint4\" type=\"revolute\">");
  ASSERT_NE(at, std::string::npos);
  const auto end = urdf.find("</joint>", at) + 8;
  const auto child = urdf.find("<child", at);
  std::ostringstream fixed;
  fixed.precision(17);
  fixed << "<joint name=\"panda_joint4\" type=\"fixed\"><origin xyz=\"0.0825 0 0\" rpy=\"" << ypr[2] << " " << ypr[1]
        << " " << ypr[0] << "\"/><parent link=\"panda_link3\"/>" << urdf.substr(child, urdf.find("/>", child) + 2 - child)
        << "</joint>";
  urdf.replace(at, end - at, fixed.str());
  RobotOptions removed;
  removed.urdf_path = write_temp_file("panda_j4_fixed.urdf", urdf);
  removed.flange_link = "panda_link8";  // another file than the shipped Panda: its flange and TCP are named
  removed.tcp_offset_F = Eigen::Vector3d(0.0, 0.0, 0.1034);
  RobotOptions locked;
  locked.locked_joints = {{"panda_joint4", v}};
  const Robot a(locked), b(removed);
  ASSERT_EQ(a.dof(), 6);
  ASSERT_EQ(b.dof(), 6);
  EXPECT_EQ(a.joints()[3].name, "panda_joint5");
  RobotKinematics ka(a), kb(b);
  std::mt19937_64 rng(4);
  for (int k = 0; k < 5; ++k) {
    Eigen::VectorXd q(6);
    for (int j = 0; j < 6; ++j) q[j] = std::uniform_real_distribution<double>(a.joints()[j].lower, a.joints()[j].upper)(rng);
    for (const char* point : {"tcp", "panda_link6:0.05,0,0.02"}) {
      const PostureMetrics ma = posture_metrics(ka, q, a.point(point)), mb = posture_metrics(kb, q, b.point(point));
      EXPECT_NEAR(ma.mrm_kg, mb.mrm_kg, 1e-12 * mb.mrm_kg) << point;
      EXPECT_LE((ma.p_W - mb.p_W).norm(), 1e-14) << point;
    }
    EXPECT_LE((ka.mass_matrix() - kb.mass_matrix()).cwiseAbs().maxCoeff(), 1e-13);
  }
}

TEST(RobotTest, LocksAreCheckedAgainstTheJointsOfTheFile) {
  auto message = [](const std::vector<JointLock>& locks) {
    RobotOptions o;
    o.locked_joints = locks;
    try {
      Robot r(o);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("(accepted)");
  };
  EXPECT_NE(message({{"panda_joint9", 0}}).find("locked joint 'panda_joint9': no movable joint of that name; expected one of: "
                                                "panda_joint1"), std::string::npos);
  EXPECT_NE(message({{"panda_hand_joint", 0}}).find("no movable joint of that name"), std::string::npos);  // a fixed joint
  EXPECT_NE(message({{"panda_joint1", 0}, {"panda_joint1", 0.1}}).find("locked joint 'panda_joint1' is locked twice"),
            std::string::npos);
  EXPECT_NE(message({{"panda_joint4", 0.0}}).find("locked joint 'panda_joint4' = 0: outside its limits [-3.0718, -0.0698] rad"),
            std::string::npos);
  EXPECT_NE(message({{"panda_joint1", std::nan("")}}).find("expected a finite value"), std::string::npos);
  std::vector<JointLock> all;
  for (int j = 1; j <= 7; ++j) all.push_back({"panda_joint" + std::to_string(j), j == 4 ? -1.0 : (j == 6 ? 1.0 : 0.0)});
  EXPECT_NE(message(all).find("has no movable joint left after locking"), std::string::npos) << message(all);
  // the text form of the tools
  const auto locks = parse_joint_locks("a=0.02,b=-1e-3", "--lock");
  ASSERT_EQ(locks.size(), 2u);
  EXPECT_EQ(locks[1].joint, "b");
  EXPECT_EQ(locks[1].value, -1e-3);
  EXPECT_TRUE(parse_joint_locks("", "--lock").empty());
  for (const char* bad : {"a", "=1", "a=", "a=1,", "a=x", "a=1,,b=2"}) {
    try {
      parse_joint_locks(bad, "--lock");
      ADD_FAILURE() << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--lock"), std::string::npos) << e.what();
    }
  }
}

TEST(RobotTest, NoHandIsTheShippedPandasShorthandAndRefusedElsewhere) {
  RobotOptions o;
  o.hand = false;
  EXPECT_EQ(Robot(o).dropped_subtrees(), std::vector<std::string>{"panda_hand"});
  o.urdf_path = robot_test_data("planar_arm.urdf");
  o.flange_link = "link2";
  try {
    Robot r(o);
    ADD_FAILURE() << "hand = false accepted on another robot";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is another robot: name the body to drop (--drop-subtree BODY)"), std::string::npos)
        << e.what();
  }
  o.hand = true;
  o.drop_subtrees = {"link2"};
  const Robot r(o);
  EXPECT_EQ(r.dof(), 1);
  EXPECT_STREQ(r.file_kind(), "urdf");
  EXPECT_FALSE(r.shipped_panda());
  // the shipped Panda by its path is the shipped Panda
  RobotOptions by_path;
  by_path.urdf_path = default_panda_urdf_path();
  EXPECT_TRUE(Robot(by_path).shipped_panda());
}

TEST(RobotTest, ANamedFileKindRefusesTheOtherKind) {
  const Robot urdf_robot(RobotOptions{});
  const std::string xml = write_file("format_panda.xml", urdf_robot.mjcf_text());
  RobotOptions o;
  o.format = RobotFileFormat::kMjcf;  // the shipped URDF
  EXPECT_THROW(Robot{o}, RobotFormatError);
  EXPECT_NE(message_of(o).find("is not an MJCF file (its root element is not <mujoco>)"), std::string::npos) << message_of(o);
  o.urdf_path = xml;
  EXPECT_EQ(message_of(o), "(accepted)");
  o.format = RobotFileFormat::kUrdf;
  EXPECT_THROW(Robot{o}, RobotFormatError);
  EXPECT_NE(message_of(o).find("format_panda.xml' is an MJCF file (root element <mujoco>), expected a URDF"), std::string::npos)
      << message_of(o);
  o.format = RobotFileFormat::kAny;
  const Robot from_xml(o);
  EXPECT_EQ(from_xml.dof(), urdf_robot.dof());
  o.urdf_path.clear();
  o.format = RobotFileFormat::kUrdf;
  EXPECT_EQ(message_of(o), "(accepted)");
}

}  // namespace
}  // namespace mrms
