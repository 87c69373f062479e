// Tests src/robot/mujoco_adapter.h on a planar two-link arm, against the textbook closed
// forms of its kinematics and inertia (independent of MuJoCo), and the half solve against
// MuJoCo's own mj_solveM2, bit for bit.
#include "src/robot/mujoco_adapter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "src/common/errors.h"

namespace mrms {
namespace {

// link i: hinge about y at its origin, mass m_i with its centre c_i along x, inertia I_i
// about y through the centre; link 2 starts at l1 along link 1
constexpr double l1 = 0.3, m1 = 1.0, c1 = 0.15, I1 = 0.0075, m2 = 0.6, c2 = 0.125, I2 = 0.003;

const std::string kArm =
    "<mujoco><compiler angle=\"radian\" inertiafromgeom=\"false\"/><worldbody>"
    "<body name=\"upper\"><joint name=\"j1\" type=\"hinge\" axis=\"0 1 0\"/>"
    "<inertial pos=\"0.15 0 0\" mass=\"1\" diaginertia=\"0.001 0.0075 0.0075\"/>"
    "<body name=\"lower\" pos=\"0.3 0 0\"><joint name=\"j2\" type=\"hinge\" axis=\"0 1 0\"/>"
    "<inertial pos=\"0.125 0 0\" mass=\"0.6\" diaginertia=\"0.0005 0.003 0.003\"/>"
    "<body name=\"tool\" pos=\"0.25 0 0\"/></body></body>"
    "</worldbody></mujoco>";

TEST(MujocoAdapterTest, SizesIdsAndTheDofThatMovesABody) {
  const MjModelPtr m = load_model_from_xml(kArm);
  const ModelSizes s = model_sizes(m.get());
  EXPECT_EQ(s.nq, 2);
  EXPECT_EQ(s.nv, 2);
  EXPECT_EQ(s.nbody, 4);  // world, upper, lower, tool
  EXPECT_EQ(body_id(m.get(), "lower"), 2);
  EXPECT_EQ(body_id(m.get(), "no_such_body"), -1);
  EXPECT_EQ(last_dof(m.get(), body_id(m.get(), "upper")), 0);
  EXPECT_EQ(last_dof(m.get(), body_id(m.get(), "tool")), 1);  // welded to lower: moved by j2
  EXPECT_EQ(last_dof(m.get(), 0), -1);
  EXPECT_THROW(load_model_from_xml("<mujoco><worldbody><body><joint type=\"hinge\"/></body>"), InputError);
}

TEST(MujocoAdapterTest, InertiaAndKinematicsAreTheTwoLinkClosedForms) {
  const MjModelPtr m = load_model_from_xml(kArm);
  const MjDataPtr d = make_data(m.get());
  for (const auto& [q1, q2] : {std::pair{0.0, 0.0}, std::pair{0.7, -1.2}, std::pair{-2.0, 2.5}}) {
    set_posture_and_factor_inertia(m.get(), d.get(), Eigen::Vector2d(q1, q2));
    // the planar elbow manipulator of the textbooks (e.g. Spong et al., Robot Modeling and
    // Control): entries below 0.2 kg m^2, MuJoCo's composite inertia to a few ulp
    const double M11 = I1 + I2 + m1 * c1 * c1 + m2 * (l1 * l1 + c2 * c2 + 2 * l1 * c2 * std::cos(q2));
    const double M12 = I2 + m2 * (c2 * c2 + l1 * c2 * std::cos(q2));
    const double M22 = I2 + m2 * c2 * c2;
    const Eigen::MatrixXd M = dense_mass_matrix(m.get(), d.get());
    EXPECT_NEAR(M(0, 0), M11, 1e-14);
    EXPECT_NEAR(M(0, 1), M12, 1e-14);
    EXPECT_NEAR(M(1, 0), M12, 1e-14);
    EXPECT_NEAR(M(1, 1), M22, 1e-14);
    // a rotation about +y by q takes x to (cos q, 0, -sin q)
    const double l2 = 0.25;
    const Eigen::Vector3d tip(l1 * std::cos(q1) + l2 * std::cos(q1 + q2), 0.0,
                              -(l1 * std::sin(q1) + l2 * std::sin(q1 + q2)));
    const int tool = body_id(m.get(), "tool");
    EXPECT_LT((point_W(d.get(), tool, Eigen::Vector3d::Zero()) - tip).norm(), 1e-15);
    EXPECT_LT((body_pose_W(d.get(), tool).translation() - tip).norm(), 1e-15);
    // its Jacobian: d tip / d q
    std::vector<double> jacp(6), jacr(6);
    point_jacobian(m.get(), d.get(), jacp.data(), jacr.data(), tip, tool);
    EXPECT_NEAR(jacp[0], -(l1 * std::sin(q1) + l2 * std::sin(q1 + q2)), 1e-15);  // x row: d/dq1, d/dq2
    EXPECT_NEAR(jacp[1], -l2 * std::sin(q1 + q2), 1e-15);
    EXPECT_NEAR(jacp[4], -(l1 * std::cos(q1) + l2 * std::cos(q1 + q2)), 1e-15);  // z row
    EXPECT_NEAR(jacp[5], -l2 * std::cos(q1 + q2), 1e-15);
    EXPECT_EQ(jacr[2], 1.0);  // y row of the rotation: both joints turn about +y
    EXPECT_EQ(jacr[3], 1.0);
  }
}

TEST(MujocoAdapterTest, SolvesAreMujocosOwn) {
  const MjModelPtr m = load_model_from_xml(kArm);
  const MjDataPtr d = make_data(m.get());
  set_posture_and_factor_inertia(m.get(), d.get(), Eigen::Vector2d(0.4, 1.1));
  const std::vector<double> y{1.0, -2.0, 0.5, 3.0, -0.25, 0.75};  // three right-hand sides
  // the half solve reads the factor's layout itself: equal to mj_solveM2 to the last bit
  std::vector<double> half = y, ref(6);
  half_solve_mass_matrix(m.get(), d.get(), half.data());
  mj_solveM2(m.get(), d.get(), ref.data(), y.data(), 3);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(half[k], ref[k]) << k;
  // and the full solve is the inverse of the dense matrix: M x = y to round-off
  std::vector<double> x(6);
  solve_mass_matrix(m.get(), d.get(), x.data(), y.data(), 3);
  const Eigen::MatrixXd M = dense_mass_matrix(m.get(), d.get());
  for (int r = 0; r < 3; ++r) {
    const Eigen::Vector2d xr(x[2 * r], x[2 * r + 1]), yr(y[2 * r], y[2 * r + 1]);
    EXPECT_LT((M * xr - yr).norm(), 1e-14) << r;
  }
}

TEST(MujocoAdapterTest, ChainSnapshotHoldsAxesAnchorsAndInertias) {
  const MjModelPtr m = load_model_from_xml(kArm);
  const MjDataPtr d = make_data(m.get());
  const double q1 = 0.5;
  set_posture_and_factor_inertia(m.get(), d.get(), Eigen::Vector2d(q1, 0.0));
  const ChainSnapshot c = chain_snapshot(m.get(), d.get());
  ASSERT_EQ(c.dofs.size(), 2u);
  EXPECT_EQ(c.dofs[0].parent, -1);
  EXPECT_EQ(c.dofs[1].parent, 0);
  EXPECT_LT((c.dofs[1].axis_W - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_LT((c.dofs[1].anchor_W - Eigen::Vector3d(l1 * std::cos(q1), 0, -l1 * std::sin(q1))).norm(), 1e-15);
  ASSERT_EQ(c.bodies.size(), 2u);  // the massless tool is left out
  EXPECT_EQ(c.bodies[1].mass_kg, m2);
  EXPECT_EQ(c.bodies[1].last_dof, 1);
  EXPECT_NEAR(c.bodies[1].inertia_W(1, 1), I2, 1e-15);  // about the hinge direction: unchanged by the rotation
}

TEST(MujocoAdapterTest, CompiledTreeHoldsTheModelAsWritten) {
  // degrees in the file, radians in the tree; a slide joint, an unnamed body, two geoms
  const std::string text =
      "<mujoco><compiler angle=\"degree\" inertiafromgeom=\"false\"/><worldbody>"
      "<geom type=\"plane\" size=\"1 1 1\"/>"
      "<body name=\"a\" pos=\"0 0 0.5\"><joint name=\"ja\" type=\"hinge\" axis=\"0 0 1\" range=\"-90 45\" "
      "limited=\"true\" armature=\"0.25\"/>"
      "<inertial pos=\"0.1 0 0\" mass=\"2\" diaginertia=\"0.01 0.02 0.03\"/>"
      "<geom type=\"box\" size=\"0.1 0.2 0.3\" rgba=\"1 0 0 0.5\"/><geom type=\"cylinder\" size=\"0.05 0.1\"/>"
      "<body pos=\"0.4 0 0\"><joint name=\"js\" type=\"slide\" axis=\"1 0 0\"/>"
      "<inertial pos=\"0 0 0\" mass=\"0.5\" diaginertia=\"0.001 0.001 0.001\"/></body></body>"
      "</worldbody></mujoco>";
  const CompiledTree t = compile_tree(text);
  ASSERT_EQ(t.bodies.size(), 3u);  // world, a, the unnamed child
  ASSERT_EQ(t.joints.size(), 2u);
  const CompiledBody& a = t.bodies[1];
  EXPECT_EQ(a.name, "a");
  EXPECT_EQ(a.parent, 0);
  EXPECT_EQ(a.pos[2], 0.5);
  EXPECT_EQ(a.mass, 2.0);
  EXPECT_EQ(a.ipos[0], 0.1);
  EXPECT_EQ(a.inertia[2], 0.03);
  ASSERT_EQ(a.joints, std::vector<int>{0});
  ASSERT_EQ(a.geoms.size(), 2u);
  EXPECT_EQ(a.geoms[0].type, CompiledGeom::Type::kBox);
  EXPECT_EQ(a.geoms[0].size[1], 0.2);
  EXPECT_EQ(a.geoms[0].rgba[3], 0.5f);
  EXPECT_EQ(a.geoms[1].type, CompiledGeom::Type::kCylinder);
  EXPECT_EQ(a.geoms[1].size[1], 0.1);
  ASSERT_EQ(t.bodies[0].geoms.size(), 1u);
  EXPECT_EQ(t.bodies[0].geoms[0].type, CompiledGeom::Type::kOther);  // a plane is not an arm's geom
  EXPECT_EQ(t.bodies[2].name, "");
  EXPECT_EQ(t.bodies[2].parent, 1);
  const CompiledJoint& ja = t.joints[0];
  EXPECT_EQ(ja.name, "ja");
  EXPECT_EQ(ja.type, CompiledJoint::Type::kHinge);
  EXPECT_EQ(ja.body, 1);
  EXPECT_TRUE(ja.limited);
  EXPECT_NEAR(ja.range[0], -M_PI / 2, 1e-15);
  EXPECT_NEAR(ja.range[1], M_PI / 4, 1e-15);
  EXPECT_EQ(ja.axis[2], 1.0);
  EXPECT_EQ(ja.armature, 0.25);
  EXPECT_EQ(t.joints[1].type, CompiledJoint::Type::kSlide);
  EXPECT_EQ(t.joints[1].body, 2);
  EXPECT_FALSE(t.joints[1].limited);
  // a free joint is reported as such (the MJCF route refuses it), a bad file as InputError
  const CompiledTree f = compile_tree(
      "<mujoco><worldbody><body name=\"b\"><freejoint name=\"f\"/><geom size=\"0.1\"/></body></worldbody></mujoco>");
  ASSERT_EQ(f.joints.size(), 1u);
  EXPECT_EQ(f.joints[0].type, CompiledJoint::Type::kOther);
  EXPECT_EQ(f.bodies[1].geoms[0].type, CompiledGeom::Type::kSphere);
  EXPECT_THROW(compile_tree("<mujoco><worldbody><body>"), InputError);
}

}  // namespace
}  // namespace mrms
