#include "sim/collide/body_region_rig.h"

#include <algorithm>
#include <limits>

#include "sim/collide/body_region.h"
#include "sim/collide/rig_scene.h"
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
  // several striking spheres: the surface sits where the front-most one touches (as the
  // pendulum's cover)
  rig.p_contact_W = struck_surface_point_W(cfg, sf);
  rig.pivot_W = rig.p_contact_W;
  rig.pendulum_total_mass_kg = region.m_kg;

  RigSceneParts scene;
  scene.model_name = "collide_body_region_rig";
  scene.timestep_s = cfg.sim.timestep_s;
  scene.robot_bodies = robot_body_elements(robot.mjcf());
  scene.target.push_back(body_region_body(region, clamped, rig.p_contact_W, u));
  scene.rotors = elastic_rotor_bodies(cfg, robot.dof());
  scene.after_worldbody = body_region_weight(region, clamped, u, kRigGravity_mps2);
  rig.mjcf = rig_scene_mjcf(scene);
  rig.model = load_model_from_xml(rig.mjcf);
  const mjModel* m = rig.model.get();
  find_scene_addresses(cfg, sf, robot.dof(), &rig);
  const int n_rotors = cfg.physics.elasticity.enabled ? rig.robot_dof : 0;
  MRMS_CHECK(m->nv == rig.robot_dof + (clamped ? 0 : 1) + n_rotors,
             "body-region rig must have the robot's dofs, the region's slide (free) and the rotors of elastic joints");
  if (!clamped) {
    const int slide = mj_name2id(m, mjOBJ_JOINT, "body_region_slide");
    MRMS_CHECK(slide >= 0, "region slide missing");
    rig.pendulum_dof = m->jnt_dofadr[slide];
    rig.pendulum_qpos = m->jnt_qposadr[slide];
  }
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
