#include "sim/collide/pendulum_rig.h"

#include <cmath>

#include "sim/collide/rig_scene.h"
#include "src/common/errors.h"
#include "src/common/number_format.h"
#include "src/metrics/mass_properties.h"
#include "src/metrics/reflected_mass.h"

namespace mrms::collide {
namespace {

std::string num(double x) { return exact_number(x); }
std::string vec(const Eigen::Vector3d& v) { return num(v[0]) + " " + num(v[1]) + " " + num(v[2]); }
// xyaxes attribute of a rotation (columns: the body axes in the parent frame)
std::string xyaxes(const Eigen::Matrix3d& R) { return vec(R.col(0)) + " " + vec(R.col(1)); }

// the rig's parts: mass properties in the frame of the body they belong to
using Mass = MassPart;
MjcfElement inertial(const Mass& a) {
  const Eigen::Matrix3d& I = a.inertia_B;
  return MjcfElement{"inertial",
                     {{"pos", vec(a.com_B)},
                      {"mass", num(a.mass_kg)},
                      {"fullinertia", num(I(0, 0)) + " " + num(I(1, 1)) + " " + num(I(2, 2)) + " " + num(I(0, 1)) + " " +
                                          num(I(0, 2)) + " " + num(I(1, 2))}},
                     {}};
}
Mass box(double m, const Eigen::Vector3d& half, const Eigen::Vector3d& c) {
  Mass b{m, c, Eigen::Matrix3d::Zero()};
  const Eigen::Vector3d s = 2.0 * half;
  b.inertia_B.diagonal() << m / 12 * (s.y() * s.y() + s.z() * s.z()), m / 12 * (s.x() * s.x() + s.z() * s.z()),
      m / 12 * (s.x() * s.x() + s.y() * s.y());
  return b;
}

constexpr const char* kPendulumColour = "0.85 0.45 0.10 1";  // orange: clearly not the robot
constexpr const char* kCoverColour = "0.10 0.35 0.80 1";     // blue rubber cover
constexpr const char* kSensorColour = "0.25 0.25 0.25 1";
constexpr const char* kImpactorColour = "0.85 0.10 0.10 1";

// a striking sphere: drawn, but without MuJoCo contact (the cover law acts instead)
MjcfElement impactor_geom(const std::string& name, double radius_m, const Eigen::Vector3d& centre_B) {
  return MjcfElement{"geom", {{"name", name}, {"type", "sphere"}, {"size", num(radius_m)}, {"pos", vec(centre_B)}}, {}}
      .set("contype", "0")
      .set("conaffinity", "0")
      .set("group", "0")
      .set("rgba", kImpactorColour);
}



// The pendulum's frames for the direction of motion u: P (x_P the horizontal part of u,
// y_P = z_W x x_P the hinge axis, z_P = z_W) and the plate frame L (z_L = -u out of the
// cover, x_L along the hinge axis).
struct PendulumFrames {
  Eigen::Matrix3d R_WP, R_WL, R_PL;
};

PendulumFrames pendulum_frames(const Eigen::Vector3d& u) {
  const Eigen::Vector3d z_W = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d u_h = u - u.dot(z_W) * z_W;
  // a pendulum hanging from a horizontal hinge can only be struck sideways
  if (u_h.norm() < 0.5) {
    throw InputError("strike.direction: the direction of motion (" + vec(u) +
                     ") is within 60 deg of vertical; the pendulum rig needs a mostly horizontal direction");
  }
  PendulumFrames f;
  f.R_WP.col(0) = u_h.normalized();
  f.R_WP.col(2) = z_W;
  f.R_WP.col(1) = z_W.cross(f.R_WP.col(0));
  f.R_WL.col(2) = -u;
  f.R_WL.col(0) = f.R_WP.col(1);
  f.R_WL.col(1) = f.R_WL.col(2).cross(f.R_WL.col(0));
  f.R_PL = f.R_WP.transpose() * f.R_WL;
  return f;
}

// Where the pendulum's parts sit: positions in a frame parallel to P with origin at the
// contact point c (the cover's surface centre), the pivot above their balance point.
struct PendulumLayout {
  double m_cover_kg{0.0};
  Mass plate_L;                                       // cover and plate, in the plate frame L
  Eigen::Vector3d back_L{Eigen::Vector3d::Zero()};    // the plate's back face: the F/T site
  Eigen::Vector3d sensor_c{Eigen::Vector3d::Zero()};  // sensor centre
  Eigen::Vector3d load_c{Eigen::Vector3d::Zero()};    // load centre
  Eigen::Vector3d pivot_c{Eigen::Vector3d::Zero()};
  double m_below_kg{0.0};                             // everything below the rod
};

PendulumLayout pendulum_layout(const ExperimentConfig& cfg, const Eigen::Matrix3d& R_PL) {
  const PendulumConfig& pc = cfg.pendulum;
  PendulumLayout l;
  const double tc = cfg.cover.thickness_m, tp = pc.plate_thickness_m, half = 0.5 * pc.plate_side_m;
  l.m_cover_kg = pc.plate_side_m * pc.plate_side_m * tc * pc.cover_density_kg_m3;
  // plate body (frame L): cover then plate behind it; the F/T site on the plate's back face
  l.plate_L = combine_mass_parts({box(l.m_cover_kg, {half, half, 0.5 * tc}, {0, 0, -0.5 * tc}),
                                  box(pc.plate_mass_kg, {half, half, 0.5 * tp}, {0, 0, -tc - 0.5 * tp})});
  l.back_L = Eigen::Vector3d(0, 0, -tc - tp);
  const Eigen::Vector3d back_c = R_PL * l.back_L;  // plate back centre = sensor face
  const Eigen::Vector3d x_P = Eigen::Vector3d::UnitX();
  l.sensor_c = back_c + 0.5 * pc.sensor_thickness_m * x_P;
  l.load_c = back_c + (pc.sensor_thickness_m + pc.load_radius_m) * x_P;
  const Eigen::Vector3d plate_com_c = R_PL * l.plate_L.com_B;
  // balance: the pivot sits straight above the centre of mass of everything below the rod,
  // so the pendulum hangs at rest at exactly this placement (the rod itself hangs below the pivot)
  l.m_below_kg = l.m_cover_kg + pc.plate_mass_kg + pc.sensor_mass_kg + pc.load_mass_kg;
  const Eigen::Vector3d com_below_c =
      ((l.m_cover_kg + pc.plate_mass_kg) * plate_com_c + pc.sensor_mass_kg * l.sensor_c + pc.load_mass_kg * l.load_c) / l.m_below_kg;
  // pivot in the c-frame: above the balance point by the length (to the plate centre height)
  l.pivot_c = Eigen::Vector3d(com_below_c.x(), com_below_c.y(), pc.length_m);
  return l;
}

// The robot's body tree with the striking spheres first among the striking body's children
// (so that they are its first geoms): the impactor centred at centre_B, or strike.primitives.
std::vector<MjcfElement> robot_with_impactor(const ExperimentConfig& cfg, const Robot& robot, const std::string& body_name,
                                             const Eigen::Vector3d& centre_B) {
  std::vector<MjcfElement> bodies = robot_body_elements(robot.mjcf());
  MjcfElement* strike = find_body(&bodies, body_name);
  MRMS_CHECK(strike != nullptr, "striking body not found in the robot MJCF");
  std::vector<MjcfElement> spheres;
  if (cfg.strike.primitives.empty()) {
    spheres.push_back(impactor_geom("impactor", cfg.strike.impactor_radius_m, centre_B));
  } else {
    for (const auto& p : cfg.strike.primitives) spheres.push_back(impactor_geom("impactor_" + p.name, p.radius_m, p.centre_L));
  }
  strike->children.insert(strike->children.begin(), spheres.begin(), spheres.end());
  return bodies;
}

// The pendulum's elements of the worldbody: a mark at the pivot and the arm hinged there,
// carrying the load, the F/T sensor and the plate with the cover (each body inside the last).
std::vector<MjcfElement> pendulum_elements(const ExperimentConfig& cfg, const PendulumLayout& l, const PendulumFrames& f,
                                           const Eigen::Vector3d& pivot_W) {
  const PendulumConfig& pc = cfg.pendulum;
  auto in_P = [&](const Eigen::Vector3d& p_c) -> Eigen::Vector3d { return p_c - l.pivot_c; };
  const double L = pc.length_m;
  const Mass rod = box(pc.arm_mass_kg, {0.006, 0.006, 0.5 * L}, {0, 0, -0.5 * L});
  const Eigen::Vector3d load_P = in_P(l.load_c), sensor_P = in_P(l.sensor_c), plate_P = in_P(Eigen::Vector3d::Zero());
  const double rl = pc.load_radius_m, rs = pc.sensor_radius_m, ts = pc.sensor_thickness_m;
  const Mass load{pc.load_mass_kg, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Identity() * (0.4 * pc.load_mass_kg * rl * rl)};
  // sensor: cylinder along x_P
  Mass sensor{pc.sensor_mass_kg, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero()};
  sensor.inertia_B.diagonal() << 0.5 * pc.sensor_mass_kg * rs * rs, pc.sensor_mass_kg * (3 * rs * rs + ts * ts) / 12,
      pc.sensor_mass_kg * (3 * rs * rs + ts * ts) / 12;
  const Eigen::Matrix3d R_x_to_z = (Eigen::Matrix3d() << 0, 0, 1, 0, 1, 0, -1, 0, 0).finished();  // cylinder axis
  const double tc = cfg.cover.thickness_m, tp = pc.plate_thickness_m, half = 0.5 * pc.plate_side_m;

  // the plate and cover take no MuJoCo contact (the cover law acts); arm, load and sensor
  // collide with the robot's geoms (contype 1, conaffinity 2)
  MjcfElement plate = scene_element(
      "body", {{"name", "pendulum_plate"}, {"pos", vec(plate_P - sensor_P)}, {"xyaxes", xyaxes(f.R_PL)}},
      {inertial(l.plate_L),
       scene_element("geom", {{"name", "cover"}, {"type", "box"}, {"size", num(half) + " " + num(half) + " " + num(0.5 * tc)},
                        {"pos", "0 0 " + num(-0.5 * tc)}, {"contype", "0"}, {"conaffinity", "0"}, {"rgba", kCoverColour}}),
       scene_element("geom", {{"name", "plate"}, {"type", "box"}, {"size", num(half) + " " + num(half) + " " + num(0.5 * tp)},
                        {"pos", "0 0 " + num(-tc - 0.5 * tp)}, {"contype", "0"}, {"conaffinity", "0"}, {"rgba", "0.75 0.75 0.78 1"}}),
       scene_element("site", {{"name", "ft_site"}, {"pos", vec(l.back_L)}, {"size", "0.005"}})});
  MjcfElement ft_sensor = scene_element(
      "body", {{"name", "ft_sensor"}, {"pos", vec(sensor_P - load_P)}},
      {inertial(sensor),
       scene_element("geom", {{"name", "ft_sensor"}, {"type", "cylinder"}, {"size", num(rs) + " " + num(0.5 * ts)}, {"xyaxes", xyaxes(R_x_to_z)},
                        {"contype", "1"}, {"conaffinity", "2"}, {"rgba", kSensorColour}}),
       plate});
  MjcfElement load_body = scene_element(
      "body", {{"name", "pendulum_load"}, {"pos", vec(load_P)}},
      {inertial(load),
       scene_element("geom", {{"name", "pendulum_load"}, {"type", "sphere"}, {"size", num(rl)}, {"contype", "1"}, {"conaffinity", "2"},
                        {"rgba", kPendulumColour}}),
       ft_sensor});
  MjcfElement arm = scene_element(
      "body", {{"name", "pendulum_arm"}, {"pos", vec(pivot_W)}, {"xyaxes", xyaxes(f.R_WP)}},
      {scene_element("joint", {{"name", "pendulum_hinge"}, {"type", "hinge"}, {"axis", "0 1 0"}, {"limited", "false"}, {"damping", "0"}}),
       inertial(rod),
       scene_element("geom", {{"name", "pendulum_rod"}, {"type", "capsule"}, {"fromto", "0 0 0 " + vec(Eigen::Vector3d(0, 0, -L + rl))},
                        {"size", "0.006"}, {"contype", "1"}, {"conaffinity", "2"}, {"rgba", kPendulumColour}}),
       load_body});
  return {scene_element("site", {{"name", "pivot_mark"}, {"pos", vec(pivot_W)}, {"size", "0.008"}, {"rgba", "0.2 0.2 0.2 1"}}), arm};
}

// The cover contact of every striking sphere: the impactor centred at centre_B, or each of
// strike.primitives; rig->contact is the first.
void set_cover_contacts(const ExperimentConfig& cfg, const Eigen::Vector3d& centre_B, int plate_body, Rig* rig) {
  rig->contact.impactor_body = rig->strike_body;
  rig->contact.sphere_centre_B = centre_B;
  rig->contact.sphere_radius_m = cfg.strike.impactor_radius_m;
  rig->contact.plate_body = plate_body;
  rig->contact.surface_point_P = Eigen::Vector3d::Zero();
  rig->contact.normal_out_P = Eigen::Vector3d::UnitZ();
  rig->contact.half_side_m = 0.5 * cfg.pendulum.plate_side_m;
  if (cfg.strike.primitives.empty()) {
    rig->contacts.push_back(rig->contact);
  } else {
    for (const auto& p : cfg.strike.primitives) {
      CoverContactGeometry g = rig->contact;
      g.sphere_centre_B = p.centre_L;
      g.sphere_radius_m = p.radius_m;
      rig->contacts.push_back(g);
    }
    rig->contact = rig->contacts.front();
  }
}

// The pendulum's effective mass at the contact point along u_W, from the compiled scene at
// the contact posture: 1 / (u^T J M^-1 J^T u).
double pendulum_effective_mass_kg(const Rig& rig, const Eigen::VectorXd& q_contact) {
  const mjModel* m = rig.model.get();
  MjDataPtr d = make_data(m);
  for (int i = 0; i < rig.robot_dof; ++i) d->qpos[i] = q_contact[i];
  mj_forward(m, d.get());
  std::vector<mjtNum> jacp(3 * m->nv), M(m->nv * m->nv);
  Eigen::Vector3d p_W = rig.p_contact_W;
  mj_jac(m, d.get(), jacp.data(), nullptr, p_W.data(), rig.contact.plate_body);
  mj_fullM(m, M.data(), d->qM);
  const Eigen::MatrixXd Mfull = Eigen::Map<Eigen::Matrix<mjtNum, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(M.data(), m->nv, m->nv);
  const Matrix3Xd J = Eigen::Map<Eigen::Matrix<mjtNum, 3, Eigen::Dynamic, Eigen::RowMajor>>(jacp.data(), 3, m->nv);
  return reflected_mass(lambda_v_inv(Mfull, J), rig.u_W);
}

}  // namespace

Rig build_pendulum_rig(const ExperimentConfig& cfg, const Robot& robot, const Eigen::VectorXd& q_contact) {
  MRMS_CHECK(cfg.target.kind == TargetKind::kPendulum, "build_pendulum_rig needs a pendulum target");
  const StrikeFrame sf = strike_frame(cfg, robot, q_contact);
  const Eigen::Vector3d u = sf.u_W;
  const PendulumFrames frames = pendulum_frames(u);
  const PendulumLayout layout = pendulum_layout(cfg, frames.R_PL);

  Rig rig;
  // with several striking spheres, the cover's surface centre sits where the front-most
  // one touches at the contact posture
  rig.p_contact_W = struck_surface_point_W(cfg, sf);
  rig.u_W = u;
  rig.pivot_W = rig.p_contact_W + frames.R_WP * layout.pivot_c;
  rig.poi = sf.poi;

  // impactor: a massless sphere in the striking link (a body of the scene form) whose
  // front point is the striking point
  const Eigen::Vector3d u_L = sf.R_WL.transpose() * u;
  const Eigen::Vector3d centre_B = sf.poi.p_L - cfg.strike.impactor_radius_m * u_L;

  RigSceneParts scene;
  scene.model_name = "collide_pendulum_rig";
  scene.timestep_s = cfg.sim.timestep_s;
  scene.floor = true;
  scene.robot_bodies = robot_with_impactor(cfg, robot, sf.poi.link, centre_B);
  scene.target = pendulum_elements(cfg, layout, frames, rig.pivot_W);
  scene.rotors = elastic_rotor_bodies(cfg, robot.dof());
  rig.mjcf = rig_scene_mjcf(scene);
  rig.model = load_model_from_xml(rig.mjcf);
  const mjModel* m = rig.model.get();
  find_scene_addresses(cfg, sf, robot.dof(), &rig);
  const int hinge = mj_name2id(m, mjOBJ_JOINT, "pendulum_hinge");
  const int n_rotors = cfg.physics.elasticity.enabled ? rig.robot_dof : 0;
  MRMS_CHECK(hinge >= 0 && m->nv == rig.robot_dof + 1 + n_rotors,
             "rig must have the robot's dofs, one pendulum hinge and the rotors of elastic joints");
  rig.pendulum_dof = m->jnt_dofadr[hinge];
  rig.pendulum_qpos = m->jnt_qposadr[hinge];
  rig.pendulum_total_mass_kg = layout.m_below_kg + cfg.pendulum.arm_mass_kg;
  set_cover_contacts(cfg, centre_B, mj_name2id(m, mjOBJ_BODY, "pendulum_plate"), &rig);
  rig.pendulum_effective_mass_kg = pendulum_effective_mass_kg(rig, q_contact);
  return rig;
}

}  // namespace mrms::collide
