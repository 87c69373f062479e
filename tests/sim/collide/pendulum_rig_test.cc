// Tests sim/collide/pendulum_rig.h: the mass properties of the compiled pendulum against
// the experiment's parts, its rest placement, and its effective mass at the contact point
// against the rigid-body formula m_eff = I_axis / ((a x r) . u)^2 (a second route to the
// rig's own J M^-1 J^T).
#include "sim/collide/pendulum_rig.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <string>


namespace mrms::collide {
namespace {

const ExperimentConfig& shipped() {
  static const ExperimentConfig c = load_experiment(std::string(MRMS_SOURCE_DIR) + "/experiments/table1.yaml");
  return c;
}

// Bodies of the pendulum: the subtree of "pendulum_arm".
std::vector<int> pendulum_bodies(const mjModel* m) {
  const int root = mj_name2id(m, mjOBJ_BODY, "pendulum_arm");
  std::vector<int> out;
  for (int b = 1; b < m->nbody; ++b) {
    for (int a = b; a > 0; a = m->body_parentid[a]) {
      if (a == root) {
        out.push_back(b);
        break;
      }
    }
  }
  return out;
}

TEST(PendulumRigTest, MassIsTheSumOfTheConfiguredParts) {
  const ExperimentConfig& cfg = shipped();
  const Robot robot(cfg.robot);
  for (const char* posture : {"q_min", "q_max"}) {
    const Rig rig = build_rig(cfg, robot, cfg.postures.at(posture));
    const mjModel* m = rig.model.get();
    const PendulumConfig& p = cfg.pendulum;
    const double m_cover = p.plate_side_m * p.plate_side_m * cfg.cover.thickness_m * p.cover_density_kg_m3;
    const double expected = p.arm_mass_kg + p.load_mass_kg + p.sensor_mass_kg + p.plate_mass_kg + m_cover;
    double in_model = 0.0;
    for (int b : pendulum_bodies(m)) in_model += m->body_mass[b];
    // masses are written into the MJCF with 17 significant digits: equal to round-off
    EXPECT_NEAR(in_model, expected, 1e-12 * expected) << posture;
    EXPECT_NEAR(rig.pendulum_total_mass_kg, expected, 1e-12 * expected) << posture;
  }
}

TEST(PendulumRigTest, HangsAtRestBelowItsPivotFacingTheRobot) {
  const ExperimentConfig& cfg = shipped();
  const Robot robot(cfg.robot);
  const Rig rig = build_rig(cfg, robot, cfg.postures.at("q_min"));
  const mjModel* m = rig.model.get();
  MjDataPtr d = make_data(m);
  for (int i = 0; i < rig.robot_dof; ++i) d->qpos[i] = cfg.postures.at("q_min")[i];
  mj_forward(m, d.get());
  // the centre of mass of the whole pendulum lies on the vertical through the pivot, so
  // gravity exerts no torque about the hinge at this placement
  const int arm = mj_name2id(m, mjOBJ_BODY, "pendulum_arm");
  const Eigen::Map<const Eigen::Vector3d> com_W(d->subtree_com + 3 * arm);
  EXPECT_NEAR((com_W - rig.pivot_W).head<2>().norm(), 0.0, 1e-12);
  EXPECT_LT(com_W.z(), rig.pivot_W.z());
  // a torque of 1e-12 N m: the force of 1 kg g at a lever of 1e-13 m, i.e. round-off
  EXPECT_NEAR(d->qfrc_bias[rig.pendulum_dof], 0.0, 1e-12);
  // z_L = -u: the plate faces the robot, its normal along the direction of motion
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R_WL(d->xmat + 9 * rig.contact.plate_body);
  EXPECT_NEAR((R_WL.col(2) + rig.u_W).norm(), 0.0, 1e-12);
}

TEST(PendulumRigTest, EffectiveMassIsTheHingeInertiaOverTheLeverSquared) {
  const ExperimentConfig& cfg = shipped();
  const Robot robot(cfg.robot);
  for (const char* posture : {"q_min", "q_max"}) {
    const Rig rig = build_rig(cfg, robot, cfg.postures.at(posture));
    const mjModel* m = rig.model.get();
    MjDataPtr d = make_data(m);
    for (int i = 0; i < rig.robot_dof; ++i) d->qpos[i] = cfg.postures.at(posture)[i];
    mj_forward(m, d.get());
    const int jnt = mj_name2id(m, mjOBJ_JOINT, "pendulum_hinge");
    const Eigen::Vector3d a_W = Eigen::Map<const Eigen::Vector3d>(d->xaxis + 3 * jnt).normalized();
    const Eigen::Vector3d p_W = Eigen::Map<const Eigen::Vector3d>(d->xanchor + 3 * jnt);
    // inertia about the hinge axis: each body's own inertia plus the parallel-axis term
    double I_axis = 0.0;
    for (int b : pendulum_bodies(m)) {
      const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R(d->ximat + 9 * b);
      const Eigen::Map<const Eigen::Vector3d> I(m->body_inertia + 3 * b);
      const Eigen::Vector3d r = Eigen::Map<const Eigen::Vector3d>(d->xipos + 3 * b) - p_W;
      I_axis += a_W.dot(R * I.asDiagonal() * R.transpose() * a_W) + m->body_mass[b] * a_W.cross(r).squaredNorm();
    }
    const double lever = a_W.cross(rig.p_contact_W - p_W).dot(rig.u_W);  // contact speed per hinge rate
    const double m_eff = I_axis / (lever * lever);
    // both routes sum the same few products in another order: 1e-12 relative
    EXPECT_NEAR(rig.pendulum_effective_mass_kg, m_eff, 1e-12 * m_eff) << posture;
  }
}

}  // namespace
}  // namespace mrms::collide
