#include "sim/collide/pendulum_rig.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "sim/collide/body_region_rig.h"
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
std::string inertial(const Mass& a) {
  const Eigen::Matrix3d& I = a.inertia_B;
  return "<inertial pos=\"" + vec(a.com_B) + "\" mass=\"" + num(a.mass_kg) + "\" fullinertia=\"" + num(I(0, 0)) + " " +
         num(I(1, 1)) + " " + num(I(2, 2)) + " " + num(I(0, 1)) + " " + num(I(0, 2)) + " " + num(I(1, 2)) + "\"/>";
}
Mass box(double m, const Eigen::Vector3d& half, const Eigen::Vector3d& c) {
  Mass b{m, c, Eigen::Matrix3d::Zero()};
  const Eigen::Vector3d s = 2.0 * half;
  b.inertia_B.diagonal() << m / 12 * (s.y() * s.y() + s.z() * s.z()), m / 12 * (s.x() * s.x() + s.z() * s.z()),
      m / 12 * (s.x() * s.x() + s.y() * s.y());
  return b;
}

// Rotor bodies of the elastic joints: invisible hinges anchored in the world below the floor
// (where they sit does not matter: no geoms, centre of mass on the axis), inertia J_m as
// the joint's armature (the body's own inertia is negligible: 1e-9 kg m^2).
std::string rotor_xml(const ExperimentConfig& cfg, int n) {
  if (!cfg.physics.elasticity.enabled) return "";
  std::string x;
  for (int i = 0; i < n; ++i) {
    x += "    <body name=\"rotor_" + std::to_string(i + 1) + "\" pos=\"" + num(0.1 * i) + " 0 -1\">\n" +
         "      <inertial pos=\"0 0 0\" mass=\"0.001\" diaginertia=\"1e-9 1e-9 1e-9\"/>\n" +
         "      <joint name=\"rotor_" + std::to_string(i + 1) + "\" type=\"hinge\" axis=\"0 0 1\" limited=\"false\" armature=\"" +
         num(cfg.physics.elasticity.rotor_inertia_kgm2[i]) + "\" damping=\"0\"/>\n    </body>\n";
  }
  return x;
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

}  // namespace

std::string elastic_rotor_xml(const ExperimentConfig& cfg, int n) { return rotor_xml(cfg, n); }

namespace {
// a point given in the striking link's frame, in the world at the contact posture
Eigen::Vector3d kin_point_W(const StrikeFrame& sf, const Eigen::Vector3d& p_L) {
  return sf.p_W + sf.R_WL * (p_L - sf.poi.p_L);
}
}  // namespace

StrikeFrame strike_frame(const ExperimentConfig& cfg, const Robot& robot, const Eigen::VectorXd& q_contact) {
  StrikeFrame f;
  f.poi = robot.point(cfg.strike.point);
  RobotKinematics kin(robot);
  kin.set_posture(q_contact);
  f.p_W = kin.point_position_W(f.poi);
  f.R_WL = kin.link_pose_W(f.poi).linear();
  f.u_W = cfg.strike.direction_mode == DirectionMode::kToolZ ? Eigen::Vector3d(f.R_WL.col(2)) : cfg.strike.direction_W;
  f.u_W.normalize();
  return f;
}

Rig build_rig(const ExperimentConfig& cfg, const Robot& robot, const Eigen::VectorXd& q_contact) {
  if (is_body_region(cfg.target.kind)) return build_body_region_rig(cfg, robot, q_contact);
  const StrikeFrame sf = strike_frame(cfg, robot, q_contact);
  const PendulumConfig& pc = cfg.pendulum;
  const Eigen::Vector3d u = sf.u_W, z_W = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d u_h = u - u.dot(z_W) * z_W;
  // a pendulum hanging from a horizontal hinge can only be struck sideways
  if (u_h.norm() < 0.5) {
    throw InputError("strike.direction: the direction of motion (" + vec(u) +
                     ") is within 60 deg of vertical; the pendulum rig needs a mostly horizontal direction");
  }
  Eigen::Matrix3d R_WP;
  R_WP.col(0) = u_h.normalized();
  R_WP.col(2) = z_W;
  R_WP.col(1) = z_W.cross(R_WP.col(0));
  // plate frame L: z_L = -u out of the cover, x_L along the hinge axis
  Eigen::Matrix3d R_WL;
  R_WL.col(2) = -u;
  R_WL.col(0) = R_WP.col(1);
  R_WL.col(1) = R_WL.col(2).cross(R_WL.col(0));
  const Eigen::Matrix3d R_PL = R_WP.transpose() * R_WL;

  const double tc = cfg.cover.thickness_m, tp = pc.plate_thickness_m, half = 0.5 * pc.plate_side_m;
  const double m_cover = pc.plate_side_m * pc.plate_side_m * tc * pc.cover_density_kg_m3;
  // plate body (frame L): cover then plate behind it; the F/T site on the plate's back face
  const Mass plate_L = combine_mass_parts({box(m_cover, {half, half, 0.5 * tc}, {0, 0, -0.5 * tc}),
                                box(pc.plate_mass_kg, {half, half, 0.5 * tp}, {0, 0, -tc - 0.5 * tp})});
  const Eigen::Vector3d back_L(0, 0, -tc - tp);

  // positions in a frame parallel to P with origin at the contact point c
  const Eigen::Vector3d back_c = R_PL * back_L;  // plate back centre = sensor face
  const Eigen::Vector3d x_P = Eigen::Vector3d::UnitX();
  const Eigen::Vector3d sensor_c = back_c + 0.5 * pc.sensor_thickness_m * x_P;
  const Eigen::Vector3d load_c = back_c + (pc.sensor_thickness_m + pc.load_radius_m) * x_P;
  const Eigen::Vector3d plate_com_c = R_PL * plate_L.com_B;
  // balance: the pivot sits straight above the centre of mass of everything below the rod,
  // so the pendulum hangs at rest at exactly this placement (the rod itself hangs below the pivot)
  const double m_below = m_cover + pc.plate_mass_kg + pc.sensor_mass_kg + pc.load_mass_kg;
  const Eigen::Vector3d com_below_c =
      ((m_cover + pc.plate_mass_kg) * plate_com_c + pc.sensor_mass_kg * sensor_c + pc.load_mass_kg * load_c) / m_below;
  // pivot in the c-frame: above the balance point by the length (to the plate centre height)
  const Eigen::Vector3d pivot_c(com_below_c.x(), com_below_c.y(), pc.length_m);
  auto in_P = [&](const Eigen::Vector3d& p_c) -> Eigen::Vector3d { return p_c - pivot_c; };

  Rig rig;
  rig.p_contact_W = sf.p_W;
  // with several striking spheres, the cover's surface centre sits where the front-most
  // one touches at the contact posture (its front point along u, laterally at the point)
  if (!cfg.strike.primitives.empty()) {
    double front_m = -1e9;
    for (const auto& p : cfg.strike.primitives) {
      const Eigen::Vector3d c_W = kin_point_W(sf, p.centre_L);
      front_m = std::max(front_m, (c_W - sf.p_W).dot(u) + p.radius_m);
    }
    rig.p_contact_W = sf.p_W + front_m * u;
  }
  rig.u_W = u;
  rig.pivot_W = rig.p_contact_W + R_WP * pivot_c;
  rig.poi = sf.poi;

  // impactor: a massless sphere in the striking link (a body of the scene form) whose
  // front point is the striking point
  const Eigen::Vector3d u_L = sf.R_WL.transpose() * u;
  const Eigen::Vector3d centre_B = sf.poi.p_L - cfg.strike.impactor_radius_m * u_L;
  const std::string body_name = sf.poi.link;
  std::vector<MjcfElement> robot_bodies = robot.mjcf().bodies;
  MjcfElement* strike = find_body(&robot_bodies, body_name);
  MRMS_CHECK(strike != nullptr, "striking body not found in the robot MJCF");
  // the spheres come first among the body's children, so that they are its first geoms
  std::vector<MjcfElement> spheres;
  if (cfg.strike.primitives.empty()) {
    spheres.push_back(impactor_geom("impactor", cfg.strike.impactor_radius_m, centre_B));
  } else {
    for (const auto& p : cfg.strike.primitives) spheres.push_back(impactor_geom("impactor_" + p.name, p.radius_m, p.centre_L));
  }
  strike->children.insert(strike->children.begin(), spheres.begin(), spheres.end());
  const std::string robot_xml = write_mjcf(robot_bodies, 2);

  const double L = pc.length_m;
  const Mass rod = box(pc.arm_mass_kg, {0.006, 0.006, 0.5 * L}, {0, 0, -0.5 * L});
  const Eigen::Vector3d load_P = in_P(load_c), sensor_P = in_P(sensor_c), plate_P = in_P(Eigen::Vector3d::Zero());
  const double rl = pc.load_radius_m, rs = pc.sensor_radius_m, ts = pc.sensor_thickness_m;
  const Mass load{pc.load_mass_kg, Eigen::Vector3d::Zero(),
                  Eigen::Matrix3d::Identity() * (0.4 * pc.load_mass_kg * rl * rl)};
  // sensor: cylinder along x_P
  Mass sensor{pc.sensor_mass_kg, Eigen::Vector3d::Zero(), Eigen::Matrix3d::Zero()};
  sensor.inertia_B.diagonal() << 0.5 * pc.sensor_mass_kg * rs * rs, pc.sensor_mass_kg * (3 * rs * rs + ts * ts) / 12,
      pc.sensor_mass_kg * (3 * rs * rs + ts * ts) / 12;
  const Eigen::Matrix3d R_x_to_z = (Eigen::Matrix3d() << 0, 0, 1, 0, 1, 0, -1, 0, 0).finished();  // cylinder axis

  std::ostringstream s;
  s << "<mujoco model=\"collide_pendulum_rig\">\n"
    << robot_compiler_xml()
    << "  <option timestep=\"" << num(cfg.sim.timestep_s) << "\" integrator=\"Euler\" gravity=\"0 0 -9.81\"/>\n"
    << "  <visual>\n    <global offwidth=\"1280\" offheight=\"960\"/>\n"
    << "    <headlight ambient=\"0.4 0.4 0.4\" diffuse=\"0.6 0.6 0.6\"/>\n  </visual>\n"
    << "  <asset>\n    <texture name=\"sky\" type=\"skybox\" builtin=\"gradient\" rgb1=\"1 1 1\" rgb2=\"0.85 0.88 0.92\" "
       "width=\"64\" height=\"64\"/>\n"
    << "    <texture name=\"grid\" type=\"2d\" builtin=\"checker\" rgb1=\"0.92 0.92 0.92\" rgb2=\"0.85 0.85 0.85\" "
       "width=\"256\" height=\"256\"/>\n"
    << "    <material name=\"floor\" texture=\"grid\" texrepeat=\"8 8\"/>\n  </asset>\n"
    << "  <worldbody>\n"
    << "    <light pos=\"0.5 -1 2.5\" dir=\"0 0.3 -1\" diffuse=\"0.6 0.6 0.6\"/>\n"
    << robot_xml
    << "    <geom name=\"floor\" type=\"plane\" size=\"2 2 0.01\" material=\"floor\" contype=\"0\" conaffinity=\"0\"/>\n"
    << "    <site name=\"pivot_mark\" pos=\"" << vec(rig.pivot_W) << "\" size=\"0.008\" rgba=\"0.2 0.2 0.2 1\"/>\n"
    // pendulum: arm with the hinge at the pivot
    << "    <body name=\"pendulum_arm\" pos=\"" << vec(rig.pivot_W) << "\" xyaxes=\"" << xyaxes(R_WP) << "\">\n"
    << "      <joint name=\"pendulum_hinge\" type=\"hinge\" axis=\"0 1 0\" limited=\"false\" damping=\"0\"/>\n"
    << "      " << inertial(rod) << "\n"
    << "      <geom name=\"pendulum_rod\" type=\"capsule\" fromto=\"0 0 0 " << vec(Eigen::Vector3d(0, 0, -L + rl))
    << "\" size=\"0.006\" contype=\"1\" conaffinity=\"2\" rgba=\"" << kPendulumColour << "\"/>\n"
    << "      <body name=\"pendulum_load\" pos=\"" << vec(load_P) << "\">\n"
    << "        " << inertial(load) << "\n"
    << "        <geom name=\"pendulum_load\" type=\"sphere\" size=\"" << num(rl) << "\" contype=\"1\" conaffinity=\"2\" rgba=\""
    << kPendulumColour << "\"/>\n"
    << "        <body name=\"ft_sensor\" pos=\"" << vec(sensor_P - load_P) << "\">\n"
    << "          " << inertial(sensor) << "\n"
    << "          <geom name=\"ft_sensor\" type=\"cylinder\" size=\"" << num(rs) << " " << num(0.5 * ts) << "\" xyaxes=\""
    << xyaxes(R_x_to_z) << "\" contype=\"1\" conaffinity=\"2\" rgba=\"" << kSensorColour << "\"/>\n"
    << "          <body name=\"pendulum_plate\" pos=\"" << vec(plate_P - sensor_P) << "\" xyaxes=\"" << xyaxes(R_PL) << "\">\n"
    << "            " << inertial(plate_L) << "\n"
    << "            <geom name=\"cover\" type=\"box\" size=\"" << num(half) << " " << num(half) << " " << num(0.5 * tc)
    << "\" pos=\"0 0 " << num(-0.5 * tc) << "\" contype=\"0\" conaffinity=\"0\" rgba=\"" << kCoverColour << "\"/>\n"
    << "            <geom name=\"plate\" type=\"box\" size=\"" << num(half) << " " << num(half) << " " << num(0.5 * tp)
    << "\" pos=\"0 0 " << num(-tc - 0.5 * tp) << "\" contype=\"0\" conaffinity=\"0\" rgba=\"0.75 0.75 0.78 1\"/>\n"
    << "            <site name=\"ft_site\" pos=\"" << vec(back_L) << "\" size=\"0.005\"/>\n"
    << "          </body>\n        </body>\n      </body>\n    </body>\n"
    << rotor_xml(cfg, robot.dof())
    << "  </worldbody>\n"
    << "  <sensor>\n    <force name=\"ft_force\" site=\"ft_site\"/>\n    <torque name=\"ft_torque\" site=\"ft_site\"/>\n"
    << "  </sensor>\n</mujoco>\n";
  rig.mjcf = s.str();
  rig.model = load_model_from_xml(rig.mjcf);
  const mjModel* m = rig.model.get();
  rig.robot_dof = robot.dof();
  const int hinge = mj_name2id(m, mjOBJ_JOINT, "pendulum_hinge");
  const int n_rotors = cfg.physics.elasticity.enabled ? rig.robot_dof : 0;
  MRMS_CHECK(hinge >= 0 && m->nv == rig.robot_dof + 1 + n_rotors,
             "rig must have the robot's dofs, one pendulum hinge and the rotors of elastic joints");
  for (int i = 0; i < n_rotors; ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, ("rotor_" + std::to_string(i + 1)).c_str());
    MRMS_CHECK(j >= 0, "rotor joint missing");
    rig.rotor_dof.push_back(m->jnt_dofadr[j]);
    rig.rotor_qpos.push_back(m->jnt_qposadr[j]);
  }
  rig.ft_force_adr = m->sensor_adr[mj_name2id(m, mjOBJ_SENSOR, "ft_force")];
  rig.ft_torque_adr = m->sensor_adr[mj_name2id(m, mjOBJ_SENSOR, "ft_torque")];
  rig.pendulum_dof = m->jnt_dofadr[hinge];
  rig.pendulum_qpos = m->jnt_qposadr[hinge];
  rig.pendulum_total_mass_kg = m_below + pc.arm_mass_kg;
  rig.strike_body = mj_name2id(m, mjOBJ_BODY, body_name.c_str());
  MRMS_CHECK(rig.strike_body > 0, "the striking link must be a body of the scene");
  rig.strike_point_B = sf.poi.p_L;
  rig.contact.impactor_body = rig.strike_body;
  rig.contact.sphere_centre_B = centre_B;
  rig.contact.sphere_radius_m = cfg.strike.impactor_radius_m;
  rig.contact.plate_body = mj_name2id(m, mjOBJ_BODY, "pendulum_plate");
  rig.contact.surface_point_P = Eigen::Vector3d::Zero();
  rig.contact.normal_out_P = Eigen::Vector3d::UnitZ();
  rig.contact.half_side_m = half;
  if (cfg.strike.primitives.empty()) {
    rig.contacts.push_back(rig.contact);
  } else {
    for (const auto& p : cfg.strike.primitives) {
      CoverContactGeometry g = rig.contact;
      g.sphere_centre_B = p.centre_L;
      g.sphere_radius_m = p.radius_m;
      rig.contacts.push_back(g);
    }
    rig.contact = rig.contacts.front();
  }

  // the pendulum's effective mass at the contact point along u, from its own model
  MjDataPtr d = make_data(m);
  for (int i = 0; i < rig.robot_dof; ++i) d->qpos[i] = q_contact[i];
  mj_forward(m, d.get());
  std::vector<mjtNum> jacp(3 * m->nv), M(m->nv * m->nv);
  mj_jac(m, d.get(), jacp.data(), nullptr, rig.p_contact_W.data(), rig.contact.plate_body);
  mj_fullM(m, M.data(), d->qM);
  const Eigen::MatrixXd Mfull = Eigen::Map<Eigen::Matrix<mjtNum, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(M.data(), m->nv, m->nv);
  const Matrix3Xd J = Eigen::Map<Eigen::Matrix<mjtNum, 3, Eigen::Dynamic, Eigen::RowMajor>>(jacp.data(), 3, m->nv);
  rig.pendulum_effective_mass_kg = reflected_mass(lambda_v_inv(Mfull, J), u);
  return rig;
}

}  // namespace mrms::collide
