// Tests sim/collide/elastic_joints.h on one elastic joint (a link hinge and a rotor hinge
// coupled by the spring): its natural frequency and its static deflection, analytically.
#include "sim/collide/elastic_joints.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "src/robot/mujoco_adapter.h"

namespace mrms::collide {
namespace {

// link: a hinge with inertia J_l about its axis (and an optional MuJoCo joint spring K_l to
// the world, damping b_l); rotor: a hinge with armature J_m; no gravity
struct OneJoint {
  MjModelPtr m;
  MjDataPtr d;
  ElasticJoints springs;
};
OneJoint one_joint(double J_l, double J_m, double K, double D, double dt, double K_l = 0.0, double b_l = 0.0) {
  const std::string xml =
      "<mujoco><compiler angle=\"radian\" inertiafromgeom=\"false\"/><option timestep=\"" + std::to_string(dt) +
      "\" integrator=\"Euler\" gravity=\"0 0 0\"/><worldbody>"
      "<body name=\"link\"><joint name=\"q\" type=\"hinge\" axis=\"0 0 1\" stiffness=\"" + std::to_string(K_l) +
      "\" damping=\"" + std::to_string(b_l) + "\"/><inertial pos=\"0 0 0\" mass=\"1\" diaginertia=\"1 1 " +
      std::to_string(J_l) + "\"/></body>"
      "<body name=\"rotor\" pos=\"1 0 0\"><joint name=\"theta\" type=\"hinge\" axis=\"0 0 1\" armature=\"" +
      std::to_string(J_m) + "\"/><inertial pos=\"0 0 0\" mass=\"0.001\" diaginertia=\"1e-9 1e-9 1e-9\"/></body>"
      "</worldbody></mujoco>";
  OneJoint j;
  j.m = load_model_from_xml(xml);
  j.d = make_data(j.m.get());
  j.springs.link_dof = {0};
  j.springs.link_qpos = {0};
  j.springs.rotor_dof = {1};
  j.springs.rotor_qpos = {1};
  j.springs.stiffness_Nm_per_rad = Eigen::VectorXd::Constant(1, K);
  j.springs.damping_Nms_per_rad = Eigen::VectorXd::Constant(1, D);
  return j;
}

TEST(ElasticJointsTest, NaturalFrequencyIsSqrtKTimesSumOfInverseInertias) {
  const double J_l = 0.8, J_m = 0.2, K = 1.0e4;
  const double omega = std::sqrt(K * (1.0 / J_m + 1.0 / J_l));  // 250 rad/s
  const double dt = 1e-5;                                        // omega dt = 2.5e-3
  OneJoint j = one_joint(J_l, J_m, K, 0.0, dt);
  j.d->qpos[1] = 0.01;  // deflected rotor, both at rest: free vibration of the joint mode
  mj_forward(j.m.get(), j.d.get());
  // time the deflection's downward zero crossings (linear interpolation) over 10 periods
  std::vector<double> crossings;
  double prev = j.d->qpos[1] - j.d->qpos[0], t_prev = 0.0;
  while (crossings.size() < 11 && j.d->time < 1.0) {
    mj_step1(j.m.get(), j.d.get());
    j.d->qfrc_applied[1] = 0.0;  // no motor torque
    j.springs.apply(j.d.get());
    mj_step2(j.m.get(), j.d.get());
    const double x = j.d->qpos[1] - j.d->qpos[0];
    if (prev > 0.0 && x <= 0.0) crossings.push_back(t_prev + dt * prev / (prev - x));
    prev = x;
    t_prev = j.d->time;
  }
  ASSERT_EQ(crossings.size(), 11u);
  const double period = (crossings.back() - crossings.front()) / 10.0;
  // symplectic Euler shifts the frequency by (omega dt)^2 / 24 = 3e-7, the interpolated
  // crossings err by ~(omega dt)^2 dt: 1e-4 is far above both, far below a wrong formula
  // (1/J_m alone: -11 %; the reduced inertia's sqrt(K / (J_m + J_l)): -60 %)
  EXPECT_NEAR(2.0 * M_PI / period, omega, 1e-4 * omega);
  // internal torques only: the angular momentum J_l qd + (J_m + 1e-9 of the rotor body)
  // thetad stays 0 to round-off (the terms are ~0.5 kg m^2/s)
  EXPECT_NEAR(J_l * j.d->qvel[0] + (J_m + 1e-9) * j.d->qvel[1], 0.0, 1e-12);
}

TEST(ElasticJointsTest, StaticDeflectionIsTorqueOverStiffness) {
  // a constant motor torque against a link held by its own spring K_l: at rest the joint
  // spring carries tau (deflection tau / K) and the link turns by tau / K_l
  const double J_l = 0.5, J_m = 0.1, K = 5.0e3, K_l = 2.0e3, tau = 3.0;
  OneJoint j = one_joint(J_l, J_m, K, 5.0, 1e-4, K_l, 20.0);
  for (int k = 0; k < 50000; ++k) {  // 5 s: the slowest mode decays as exp(-t b_l / 2 J_l) = e^-100
    mj_step1(j.m.get(), j.d.get());
    j.d->qfrc_applied[1] = tau;
    j.springs.apply(j.d.get());
    mj_step2(j.m.get(), j.d.get());
  }
  const double q = j.d->qpos[0], theta = j.d->qpos[1];
  // settled to round-off: 1e-9 relative
  EXPECT_NEAR(theta - q, tau / K, 1e-9 * tau / K);
  EXPECT_NEAR(q, tau / K_l, 1e-9 * tau / K_l);
}

}  // namespace
}  // namespace mrms::collide
