// Tests sim/collide/joint_impedance.h on a two-link arm under gravity: the PD part against
// its formula, the feed-forward against MuJoCo's inverse dynamics (mj_inverse: a second
// route to M qdd + c + g), perfect tracking at the reference, and the torque clamp.
#include "sim/collide/joint_impedance.h"

#include <gtest/gtest.h>

#include <string>

#include "src/robot/mujoco_adapter.h"

namespace mrms::collide {
namespace {

// two hinges about y in series, 1 kg and 0.6 kg at 0.3 m / 0.25 m, gravity on
const char* kArm =
    "<mujoco><compiler angle=\"radian\" inertiafromgeom=\"false\"/><option gravity=\"0 0 -9.81\"/><worldbody>"
    "<body name=\"upper\"><joint name=\"j1\" type=\"hinge\" axis=\"0 1 0\"/>"
    "<inertial pos=\"0.15 0 0\" mass=\"1\" diaginertia=\"0.001 0.0075 0.0075\"/>"
    "<body name=\"lower\" pos=\"0.3 0 0\"><joint name=\"j2\" type=\"hinge\" axis=\"0 1 0\"/>"
    "<inertial pos=\"0.125 0 0\" mass=\"0.6\" diaginertia=\"0.0005 0.003 0.003\"/></body></body>"
    "</worldbody></mujoco>";

struct Arm {
  MjModelPtr m{load_model_from_xml(kArm)};
  MjDataPtr d{make_data(m.get())};
};

JointImpedanceParams params(bool feedforward) {
  JointImpedanceParams p;
  p.K_Nm_per_rad = Eigen::Vector2d(600.0, 250.0);
  p.D_Nms_per_rad = Eigen::Vector2d(20.0, 8.0);
  p.feedforward = feedforward;
  return p;
}

JointReference reference() {
  JointReference r;
  r.q = Eigen::Vector2d(0.4, -0.9);
  r.qd = Eigen::Vector2d(0.7, -0.2);
  r.qdd = Eigen::Vector2d(-1.5, 2.5);
  return r;
}

void set_state(Arm* a, const Eigen::Vector2d& q, const Eigen::Vector2d& qd) {
  for (int i = 0; i < 2; ++i) a->d->qpos[i] = q[i], a->d->qvel[i] = qd[i];
  mj_forward(a->m.get(), a->d.get());  // qM and qfrc_bias at this state
}

TEST(JointImpedanceTest, WithoutFeedForwardItIsThePdLaw) {
  Arm arm;
  const Eigen::Vector2d q(0.35, -0.8), qd(0.5, 0.1);
  set_state(&arm, q, qd);
  const JointImpedanceParams p = params(false);
  JointImpedance law(p);
  const JointReference r = reference();
  Eigen::VectorXd tau;
  EXPECT_FALSE(law.compute(arm.m.get(), arm.d.get(), r, &tau));
  const Eigen::Vector2d expected = p.K_Nm_per_rad.cwiseProduct(r.q - q) + p.D_Nms_per_rad.cwiseProduct(r.qd - qd);
  EXPECT_NEAR((tau - expected).cwiseAbs().maxCoeff(), 0.0, 1e-12);
}

TEST(JointImpedanceTest, FeedForwardIsTheInverseDynamicsOfTheReferenceAcceleration) {
  Arm arm;
  const Eigen::Vector2d q(0.35, -0.8), qd(0.5, 0.1);
  set_state(&arm, q, qd);
  const JointReference r = reference();
  Eigen::VectorXd with_ff, without_ff;
  JointImpedance(params(true)).compute(arm.m.get(), arm.d.get(), r, &with_ff);
  JointImpedance(params(false)).compute(arm.m.get(), arm.d.get(), r, &without_ff);
  // mj_inverse: recursive Newton-Euler, no joint springs, damping or constraints here
  for (int i = 0; i < 2; ++i) arm.d->qacc[i] = r.qdd[i];
  mj_inverse(arm.m.get(), arm.d.get());
  for (int i = 0; i < 2; ++i) {
    // torques of a few N m from two summation orders: 1e-12 N m
    EXPECT_NEAR(with_ff[i] - without_ff[i], arm.d->qfrc_inverse[i], 1e-12) << i;
  }
}

TEST(JointImpedanceTest, OnTheReferenceTheArmAcceleratesAsCommanded) {
  // a perfect model: with q = q_d and qd = qd_d the PD part vanishes and the forward
  // dynamics of the commanded torque give back qdd_d
  Arm arm;
  const JointReference r = reference();
  set_state(&arm, r.q, r.qd);
  JointImpedance law(params(true));
  EXPECT_FALSE(law.apply(arm.m.get(), arm.d.get(), r));
  mj_forward(arm.m.get(), arm.d.get());
  for (int i = 0; i < 2; ++i) EXPECT_NEAR(arm.d->qacc[i], r.qdd[i], 1e-9) << i;
}

TEST(JointImpedanceTest, TorquesBeyondTheLimitAreClampedAndReported) {
  Arm arm;
  set_state(&arm, Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.0, 0.0));
  JointImpedanceParams p = params(false);
  p.tau_max_Nm = Eigen::Vector2d(50.0, 1000.0);
  JointImpedance law(p);
  const JointReference r = reference();  // joint 1: 600 * 0.4 + 20 * 0.7 = 254 N m > 50
  Eigen::VectorXd tau;
  EXPECT_TRUE(law.compute(arm.m.get(), arm.d.get(), r, &tau));
  EXPECT_EQ(tau[0], 50.0);
  EXPECT_NEAR(tau[1], 250.0 * -0.9 + 8.0 * -0.2, 1e-12);  // within its limit: untouched
}

}  // namespace
}  // namespace mrms::collide
