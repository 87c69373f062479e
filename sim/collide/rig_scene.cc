#include "sim/collide/rig_scene.h"

#include <algorithm>
#include <limits>

#include "src/common/errors.h"
#include "src/common/number_format.h"

namespace mrms::collide {
MjcfElement scene_element(const std::string& tag, std::vector<std::pair<std::string, std::string>> attributes,
                          std::vector<MjcfElement> children) {
  return MjcfElement{tag, std::move(attributes), std::move(children)};
}

namespace {

// the checker floor's textures and material
MjcfElement floor_assets() {
  return scene_element("asset", {}, {scene_element("texture", {{"name", "sky"}, {"type", "skybox"}, {"builtin", "gradient"}, {"rgb1", "1 1 1"},
                                                   {"rgb2", "0.85 0.88 0.92"}, {"width", "64"}, {"height", "64"}}),
                               scene_element("texture", {{"name", "grid"}, {"type", "2d"}, {"builtin", "checker"}, {"rgb1", "0.92 0.92 0.92"},
                                                   {"rgb2", "0.85 0.85 0.85"}, {"width", "256"}, {"height", "256"}}),
                               scene_element("material", {{"name", "floor"}, {"texture", "grid"}, {"texrepeat", "8 8"}})});
}

}  // namespace

MjcfElement rig_scene(const RigSceneParts& p) {
  MjcfElement doc = scene_element("mujoco", {{"model", p.model_name}});
  doc.children.push_back(robot_compiler_element());
  doc.children.push_back(scene_element("option", {{"timestep", exact_number(p.timestep_s)},
                                            {"integrator", "Euler"},
                                            {"gravity", "0 0 " + exact_number(-kRigGravity_mps2)}}));
  // the off-screen buffer holds the largest clip size (--clip-size up to 1280x960)
  doc.children.push_back(scene_element("visual", {}, {scene_element("global", {{"offwidth", "1280"}, {"offheight", "960"}}),
                                                scene_element("headlight", {{"ambient", "0.4 0.4 0.4"}, {"diffuse", "0.6 0.6 0.6"}})}));
  if (p.floor) doc.children.push_back(floor_assets());
  MjcfElement world = scene_element("worldbody", {}, {scene_element("light", {{"pos", "0.5 -1 2.5"}, {"dir", "0 0.3 -1"}, {"diffuse", "0.6 0.6 0.6"}})});
  world.children.insert(world.children.end(), p.robot_bodies.begin(), p.robot_bodies.end());
  // the floor takes no contact: it is drawn only
  if (p.floor)
    world.children.push_back(scene_element("geom", {{"name", "floor"}, {"type", "plane"}, {"size", "2 2 0.01"}, {"material", "floor"},
                                              {"contype", "0"}, {"conaffinity", "0"}}));
  world.children.insert(world.children.end(), p.target.begin(), p.target.end());
  world.children.insert(world.children.end(), p.rotors.begin(), p.rotors.end());
  doc.children.push_back(std::move(world));
  doc.children.insert(doc.children.end(), p.after_worldbody.begin(), p.after_worldbody.end());
  if (p.ft_sensor)
    doc.children.push_back(scene_element("sensor", {}, {scene_element("force", {{"name", "ft_force"}, {"site", "ft_site"}}),
                                                  scene_element("torque", {{"name", "ft_torque"}, {"site", "ft_site"}})}));
  return doc;
}

std::string rig_scene_mjcf(const RigSceneParts& parts) { return write_mjcf(rig_scene(parts), 0); }

std::vector<MjcfElement> robot_body_elements(const RobotMjcf& robot) {
  if (!robot.bodies.empty()) return robot.bodies;
  return parse_mjcf_elements(robot.worldbody_xml, "robot MJCF bodies");
}

// Invisible hinges anchored in the world below the floor (where they sit does not matter:
// no geoms, centre of mass on the axis), inertia J_m as the joint's armature (the body's own
// inertia is negligible: 1e-9 kg m^2).
std::vector<MjcfElement> elastic_rotor_bodies(const ExperimentConfig& cfg, int n) {
  std::vector<MjcfElement> rotors;
  if (!cfg.physics.elasticity.enabled) return rotors;
  for (int i = 0; i < n; ++i) {
    const std::string name = "rotor_" + std::to_string(i + 1);
    rotors.push_back(scene_element(
        "body", {{"name", name}, {"pos", exact_number(0.1 * i) + " 0 -1"}},
        {scene_element("inertial", {{"pos", "0 0 0"}, {"mass", "0.001"}, {"diaginertia", "1e-9 1e-9 1e-9"}}),
         scene_element("joint", {{"name", name}, {"type", "hinge"}, {"axis", "0 0 1"}, {"limited", "false"},
                           {"armature", exact_number(cfg.physics.elasticity.rotor_inertia_kgm2[i])}, {"damping", "0"}})}));
  }
  return rotors;
}

Eigen::Vector3d struck_surface_point_W(const ExperimentConfig& cfg, const StrikeFrame& sf) {
  if (cfg.strike.primitives.empty()) return sf.p_W;
  double front_m = -std::numeric_limits<double>::infinity();
  for (const auto& p : cfg.strike.primitives) {
    // the sphere's centre in the world at the contact posture
    const Eigen::Vector3d c_W = sf.p_W + sf.R_WL * (p.centre_L - sf.poi.p_L);
    front_m = std::max(front_m, (c_W - sf.p_W).dot(sf.u_W) + p.radius_m);
  }
  return sf.p_W + front_m * sf.u_W;
}

void find_scene_addresses(const ExperimentConfig& cfg, const StrikeFrame& sf, int robot_dof, Rig* rig) {
  const mjModel* m = rig->model.get();
  rig->robot_dof = robot_dof;
  const int n_rotors = cfg.physics.elasticity.enabled ? robot_dof : 0;
  for (int i = 0; i < n_rotors; ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, ("rotor_" + std::to_string(i + 1)).c_str());
    MRMS_CHECK(j >= 0, "rotor joint missing");
    rig->rotor_dof.push_back(m->jnt_dofadr[j]);
    rig->rotor_qpos.push_back(m->jnt_qposadr[j]);
  }
  rig->ft_force_adr = m->sensor_adr[mj_name2id(m, mjOBJ_SENSOR, "ft_force")];
  rig->ft_torque_adr = m->sensor_adr[mj_name2id(m, mjOBJ_SENSOR, "ft_torque")];
  rig->strike_body = mj_name2id(m, mjOBJ_BODY, sf.poi.link.c_str());
  MRMS_CHECK(rig->strike_body > 0, "the striking link must be a body of the scene");
  rig->strike_point_B = sf.poi.p_L;
}

}  // namespace mrms::collide
