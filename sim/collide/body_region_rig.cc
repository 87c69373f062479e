#include "sim/collide/body_region_rig.h"

#include <algorithm>
#include <iomanip>
#include <limits>
#include <sstream>

#include "sim/collide/body_region.h"
#include "src/common/errors.h"

namespace mrms::collide {

Rig build_body_region_rig(const ExperimentConfig& cfg, const Robot& robot, const Eigen::VectorXd& q_contact) {
  MRMS_CHECK(is_body_region(cfg.target.kind), "build_body_region_rig needs a body-region target");
  const BodyRegion& region = iso15066_body_region(cfg.target.region);
  const bool clamped = cfg.target.kind == TargetKind::kBodyRegionClamped;
  const StrikeFrame sf = strike_frame(cfg, robot, q_contact);
  const Eigen::Vector3d u = sf.u_W;

  Rig rig;
  rig.poi = sf.poi;
  rig.u_W = u;
  rig.p_contact_W = sf.p_W;
  // several striking spheres: the surface sits where the front-most one touches (as the
  // pendulum's cover)
  if (!cfg.strike.primitives.empty()) {
    double front_m = -std::numeric_limits<double>::infinity();
    for (const auto& p : cfg.strike.primitives) {
      const Eigen::Vector3d c_W = sf.p_W + sf.R_WL * (p.centre_L - sf.poi.p_L);
      front_m = std::max(front_m, (c_W - sf.p_W).dot(u) + p.radius_m);
    }
    rig.p_contact_W = sf.p_W + front_m * u;
  }
  rig.pivot_W = rig.p_contact_W;
  rig.pendulum_total_mass_kg = region.m_kg;

  constexpr double kGravity_mps2 = 9.81;  // as the pendulum rig
  std::ostringstream s;
  s << std::setprecision(17);
  s << "<mujoco model=\"collide_body_region_rig\">\n"
    << robot_compiler_xml() << "  <option timestep=\"" << cfg.sim.timestep_s << "\" integrator=\"Euler\" gravity=\"0 0 "
    << -kGravity_mps2 << "\"/>\n"
    << "  <visual>\n    <global offwidth=\"1280\" offheight=\"960\"/>\n"
    << "    <headlight ambient=\"0.4 0.4 0.4\" diffuse=\"0.6 0.6 0.6\"/>\n  </visual>\n"
    << "  <worldbody>\n"
    << "    <light pos=\"0.5 -1 2.5\" dir=\"0 0.3 -1\" diffuse=\"0.6 0.6 0.6\"/>\n"
    << robot.mjcf().worldbody_xml << body_region_body_xml(region, clamped, rig.p_contact_W, u)
    << elastic_rotor_xml(cfg, robot.dof()) << "  </worldbody>\n"
    << body_region_weight_xml(region, clamped, u, kGravity_mps2)
    << "  <sensor>\n    <force name=\"ft_force\" site=\"ft_site\"/>\n    <torque name=\"ft_torque\" site=\"ft_site\"/>\n"
    << "  </sensor>\n</mujoco>\n";
  rig.mjcf = s.str();
  rig.model = load_model_from_xml(rig.mjcf);
  const mjModel* m = rig.model.get();
  rig.robot_dof = robot.dof();
  const int n_rotors = cfg.physics.elasticity.enabled ? rig.robot_dof : 0;
  MRMS_CHECK(m->nv == rig.robot_dof + (clamped ? 0 : 1) + n_rotors,
             "body-region rig must have the robot's dofs, the region's slide (free) and the rotors of elastic joints");
  for (int i = 0; i < n_rotors; ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, ("rotor_" + std::to_string(i + 1)).c_str());
    MRMS_CHECK(j >= 0, "rotor joint missing");
    rig.rotor_dof.push_back(m->jnt_dofadr[j]);
    rig.rotor_qpos.push_back(m->jnt_qposadr[j]);
  }
  if (!clamped) {
    const int slide = mj_name2id(m, mjOBJ_JOINT, "body_region_slide");
    MRMS_CHECK(slide >= 0, "region slide missing");
    rig.pendulum_dof = m->jnt_dofadr[slide];
    rig.pendulum_qpos = m->jnt_qposadr[slide];
  }
  rig.ft_force_adr = m->sensor_adr[mj_name2id(m, mjOBJ_SENSOR, "ft_force")];
  rig.ft_torque_adr = m->sensor_adr[mj_name2id(m, mjOBJ_SENSOR, "ft_torque")];
  rig.strike_body = mj_name2id(m, mjOBJ_BODY, sf.poi.link.c_str());
  MRMS_CHECK(rig.strike_body > 0, "the striking link must be a body of the scene");
  rig.strike_point_B = sf.poi.p_L;
  const int region_body = mj_name2id(m, mjOBJ_BODY, "body_region");
  MRMS_CHECK(region_body > 0, "region body missing");
  // the impactor sphere's front point is the striking point (as in the pendulum rig)
  const Eigen::Vector3d u_L = sf.R_WL.transpose() * u;
  if (cfg.strike.primitives.empty()) {
    rig.contacts.push_back(body_region_contact(rig.strike_body, sf.poi.p_L - cfg.strike.impactor_radius_m * u_L,
                                               cfg.strike.impactor_radius_m, region_body));
  } else {
    for (const auto& p : cfg.strike.primitives)
      rig.contacts.push_back(body_region_contact(rig.strike_body, p.centre_L, p.radius_m, region_body));
  }
  rig.contact = rig.contacts.front();
  // the slide carries m_H along u exactly; a wall does not move
  rig.pendulum_effective_mass_kg = clamped ? std::numeric_limits<double>::infinity() : region.m_kg;
  return rig;
}

}  // namespace mrms::collide
