// Tests sim/collide/body_region_rig.h: the scene of the Panda and a body region at the
// contact posture: the region's surface at the striking point, its slide along the
// direction of motion carrying exactly m_H, no slide when clamped, and the replay's
// effective mass of the target.
#include "sim/collide/body_region_rig.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "src/metrics/iso15066.h"
#include "tests/support/shipped_experiment.h"

namespace mrms::collide {
namespace {

using mrms::testing::shipped_config;
using mrms::testing::shipped_robot;

TEST(BodyRegionRigTest, RegionSitsAtTheStrikingPointWithItsSlideAlongTheStrike) {
  ExperimentConfig c = shipped_config();
  c.target.kind = TargetKind::kBodyRegion;
  c.target.region = "upper_arm";
  const Eigen::VectorXd q = c.postures.at("q_max");
  const Rig rig = build_body_region_rig(c, shipped_robot(), q);
  const mjModel* m = rig.model.get();
  ASSERT_EQ(m->nv, shipped_robot().dof() + 1);
  const int body = rig.contact.plate_body;
  EXPECT_EQ(std::string(mj_id2name(m, mjOBJ_BODY, body)), "body_region");
  EXPECT_NEAR(m->body_mass[body], 3.0, 1e-12);
  EXPECT_EQ(rig.pendulum_effective_mass_kg, 3.0);
  MjDataPtr d = make_data(m);
  for (int i = 0; i < shipped_robot().dof(); ++i) d->qpos[i] = q[i];
  mj_forward(m, d.get());
  // surface centre = the striking point (TCP) at the contact posture, normal -u
  const Eigen::Map<const Eigen::Vector3d> p(d->xpos + 3 * body);
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->xmat + 9 * body);
  RobotKinematics kin(shipped_robot());
  kin.set_posture(q);
  EXPECT_LE((p - kin.point_position_W(shipped_robot().point("tcp"))).norm(), 1e-12);
  EXPECT_LE((Eigen::Vector3d(R.col(2)) + rig.u_W).norm(), 1e-12);
  // the slide moves the body along u: its joint axis in the world is u
  const int slide = m->jnt_dofadr[mj_name2id(m, mjOBJ_JOINT, "body_region_slide")];
  EXPECT_EQ(slide, rig.pendulum_dof);
  std::vector<mjtNum> jacp(3 * m->nv);
  mj_jacBody(m, d.get(), jacp.data(), nullptr, body);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(jacp[k * m->nv + slide], rig.u_W[k], 1e-12);
}

TEST(BodyRegionRigTest, ClampedRegionHasNoSlideAndAnInfiniteMass) {
  ExperimentConfig c = shipped_config();
  c.target.kind = TargetKind::kBodyRegionClamped;
  c.target.region = "chest";
  const Rig rig = build_rig(c, shipped_robot(), c.postures.at("q_min"));  // dispatched by the target
  EXPECT_EQ(rig.model->nv, shipped_robot().dof());
  EXPECT_EQ(rig.pendulum_dof, -1);
  EXPECT_EQ(rig.pendulum_effective_mass_kg, std::numeric_limits<double>::infinity());
  EXPECT_NE(rig.mjcf.find("collide_body_region_rig"), std::string::npos);
}

}  // namespace
}  // namespace mrms::collide
