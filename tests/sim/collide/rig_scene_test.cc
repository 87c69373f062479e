// Tests sim/collide/rig_scene.h: the pendulum rig and the body-region rig are one scene
// around different targets (the same options, visual settings, light, robot bodies and
// F/T sensor), the worldbody holds its parts in the documented order, elastic joints add
// one rotor each, the struck surface point is the front-most sphere's, and an MJCF robot
// (bodies as text) gives the same rig as the URDF it was exported from (bodies as elements).
#include "sim/collide/rig_scene.h"

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

#include "sim/collide/body_region_rig.h"
#include "src/common/number_format.h"
#include "src/robot/mjcf_robot.h"
#include "tests/support/shipped_experiment.h"
#include "tests/support/tool_run.h"

namespace mrms::collide {
namespace {

using mrms::testing::shipped_config;
using mrms::testing::shipped_robot;

int count_bodies(const std::vector<MjcfElement>& elements) {
  int n = 0;
  for (const MjcfElement& e : elements) n += (e.tag == "body") + count_bodies(e.children);
  return n;
}

TEST(RigSceneTest, PendulumAndBodyRegionRigsShareTheSceneParts) {
  ExperimentConfig region_cfg = shipped_config();
  region_cfg.target.kind = TargetKind::kBodyRegion;
  region_cfg.target.region = "chest";
  const Eigen::VectorXd q = shipped_config().postures.at("q_min");
  const Rig pendulum = build_rig(shipped_config(), shipped_robot(), q);
  const Rig region = build_rig(region_cfg, shipped_robot(), q);
  const mjModel* a = pendulum.model.get();
  const mjModel* b = region.model.get();
  for (const mjModel* m : {a, b}) {
    EXPECT_EQ(m->opt.timestep, shipped_config().sim.timestep_s);
    EXPECT_EQ(m->opt.gravity[0], 0.0);
    EXPECT_EQ(m->opt.gravity[1], 0.0);
    EXPECT_EQ(m->opt.gravity[2], -kRigGravity_mps2);  // the same double however it is written
    EXPECT_EQ(m->opt.integrator, mjINT_EULER);
    EXPECT_EQ(m->vis.global.offwidth, 1280);
    EXPECT_EQ(m->vis.global.offheight, 960);
    EXPECT_EQ(m->nlight, 1);
    ASSERT_EQ(m->nsensor, 2);
    EXPECT_EQ(m->sensor_type[0], mjSENS_FORCE);
    EXPECT_EQ(m->sensor_type[1], mjSENS_TORQUE);
    for (int s = 0; s < 2; ++s) EXPECT_EQ(std::string(mj_id2name(m, mjOBJ_SITE, m->sensor_objid[s])), "ft_site");
  }
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(a->vis.headlight.ambient[i], b->vis.headlight.ambient[i]);
    EXPECT_EQ(a->vis.headlight.diffuse[i], b->vis.headlight.diffuse[i]);
    EXPECT_EQ(a->light_pos[i], b->light_pos[i]);
    EXPECT_EQ(a->light_dir[i], b->light_dir[i]);
  }
  // the robot's bodies come first in both, with the same tree and mass properties (the
  // pendulum's impactor geoms are massless: the inertia comes from the URDF alone)
  const int n_robot = count_bodies(robot_body_elements(shipped_robot().mjcf()));
  ASSERT_GT(n_robot, 7);
  for (int body = 1; body <= n_robot; ++body) {
    EXPECT_EQ(std::string(mj_id2name(a, mjOBJ_BODY, body)), std::string(mj_id2name(b, mjOBJ_BODY, body)));
    EXPECT_EQ(a->body_parentid[body], b->body_parentid[body]);
    EXPECT_EQ(a->body_mass[body], b->body_mass[body]);
    for (int k = 0; k < 3; ++k) {
      EXPECT_EQ(a->body_pos[3 * body + k], b->body_pos[3 * body + k]);
      EXPECT_EQ(a->body_inertia[3 * body + k], b->body_inertia[3 * body + k]);
    }
    for (int k = 0; k < 4; ++k) EXPECT_EQ(a->body_quat[4 * body + k], b->body_quat[4 * body + k]);
  }
  // what differs: the pendulum's scene has the floor, the region's has none
  EXPECT_GE(mj_name2id(a, mjOBJ_GEOM, "floor"), 0);
  EXPECT_EQ(mj_name2id(b, mjOBJ_GEOM, "floor"), -1);
}

TEST(RigSceneTest, WorldbodyHoldsLightRobotFloorTargetRotorsInThisOrder) {
  RigSceneParts p;
  p.model_name = "t";
  p.timestep_s = 2.5e-5;
  p.floor = true;
  p.robot_bodies = {MjcfElement{"body", {{"name", "robot"}}, {}}};
  p.target = {MjcfElement{"body", {{"name", "target"}}, {}}};
  p.rotors = {MjcfElement{"body", {{"name", "rotor_1"}}, {}}};
  p.after_worldbody = {MjcfElement{"actuator", {}, {}}};
  const MjcfElement doc = rig_scene(p);
  std::vector<std::string> tags;
  for (const MjcfElement& e : doc.children) tags.push_back(e.tag);
  EXPECT_EQ(tags, (std::vector<std::string>{"compiler", "option", "visual", "asset", "worldbody", "actuator", "sensor"}));
  EXPECT_EQ(*doc.children[1].get("timestep"), exact_number(2.5e-5));
  const MjcfElement& world = doc.children[4];
  std::vector<std::string> names;
  for (const MjcfElement& e : world.children) names.push_back(e.tag + (e.get("name") ? ":" + *e.get("name") : ""));
  EXPECT_EQ(names, (std::vector<std::string>{"light", "body:robot", "geom:floor", "body:target", "body:rotor_1"}));
  p.floor = false;
  const MjcfElement bare = rig_scene(p);
  EXPECT_EQ(bare.children[3].tag, "worldbody");  // no asset
  EXPECT_EQ(bare.children[3].children.size(), 4u);  // no floor geom
}

TEST(RigSceneTest, ElasticJointsAddOneRotorEachWithItsInertia) {
  ExperimentConfig c = shipped_config();
  EXPECT_TRUE(elastic_rotor_bodies(c, 7).empty());  // the shipped joints are rigid
  c.physics.elasticity.enabled = true;
  c.physics.elasticity.rotor_inertia_kgm2 = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7};
  const std::vector<MjcfElement> rotors = elastic_rotor_bodies(c, 7);
  ASSERT_EQ(rotors.size(), 7u);
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(*rotors[i].get("name"), "rotor_" + std::to_string(i + 1));
    ASSERT_EQ(rotors[i].children.size(), 2u);
    EXPECT_EQ(rotors[i].children[1].tag, "joint");
    EXPECT_EQ(*rotors[i].children[1].get("armature"), exact_number(c.physics.elasticity.rotor_inertia_kgm2[i]));
  }
}

TEST(RigSceneTest, StruckSurfaceIsTheFrontMostSpheresFrontPoint) {
  // link frame = world, striking point at the origin, moving along +x
  StrikeFrame sf;
  sf.u_W = Eigen::Vector3d::UnitX();
  ExperimentConfig c = shipped_config();
  c.strike.primitives.clear();
  EXPECT_EQ(struck_surface_point_W(c, sf), sf.p_W);
  c.strike.primitives = {{"a", Eigen::Vector3d(0.01, 0.0, 0.0), 0.005}, {"b", Eigen::Vector3d(0.02, 0.01, 0.0), 0.002}};
  // fronts along u: 0.01 + 0.005 and 0.02 + 0.002; lateral offsets do not move the point
  EXPECT_NEAR((struck_surface_point_W(c, sf) - Eigen::Vector3d(0.022, 0, 0)).norm(), 0.0, 1e-15);
}

TEST(RigSceneTest, MjcfRobotGivesTheRigOfItsUrdf) {
  // the shipped Panda exported as MJCF: its scene form carries the bodies as text only
  const std::filesystem::path dir = mrms::testing::fresh_temp_dir("rig_scene_mjcf_robot");
  std::filesystem::create_directories(dir);
  const std::filesystem::path file = dir / "panda.xml";
  std::ofstream(file) << export_robot_mjcf(shipped_robot().mjcf());
  RobotOptions o = shipped_config().robot;
  o.urdf_path = file.string();
  const Robot mjcf_robot(o);
  const Eigen::VectorXd q = shipped_config().postures.at("q_min");
  const Rig u = build_rig(shipped_config(), shipped_robot(), q);
  const Rig m = build_rig(shipped_config(), mjcf_robot, q);
  EXPECT_EQ(m.model->nbody, u.model->nbody);
  EXPECT_EQ(m.model->nv, u.model->nv);
  EXPECT_EQ(m.model->ngeom, u.model->ngeom);  // the impactor went into the striking body
  // the two routes agree to the rounding of the exported numbers (17 digits: ~1e-15 relative)
  EXPECT_LE((m.p_contact_W - u.p_contact_W).norm(), 1e-12);
  EXPECT_NEAR(m.pendulum_effective_mass_kg, u.pendulum_effective_mass_kg, 1e-12 * u.pendulum_effective_mass_kg);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mrms::collide
