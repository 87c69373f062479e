#pragma once
// Real robot arms as data (tests/data/robots/*.json: the published parameters of each arm,
// with their source), written out as MJCF (in two styles) and URDF for the suite to read,
// and the second route to their dynamics: M(q), point Jacobians and positions computed from
// the data by an implementation written for the tests (Eigen only: no MuJoCo, no code of the
// suite). The regression suite (tests/src/robot/reference_arms_test.cc) compares the two.
//
// Conventions are MuJoCo's, as its XML reference documents them: a body sits at pos/quat in
// its parent, then its joints act in order, a hinge about its axis through its anchor by
// q - ref, a slide along it; an inertia is about the centre of mass, in the inertial frame.

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace mrms::testing {

struct ArmJoint {
  std::string name;
  bool slide{false};
  Eigen::Vector3d axis{0, 0, 1};   // body frame, not necessarily unit
  Eigen::Vector3d pos{0, 0, 0};    // anchor in the body frame
  std::optional<std::pair<double, double>> range;
  double ref{0.0};
  double armature{0.0};
  double effort{0.0};  // 0: none given
};

struct ArmBody {
  std::string name, parent;  // parent "" : the world
  Eigen::Vector3d pos{0, 0, 0};
  Eigen::Quaterniond quat{Eigen::Quaterniond::Identity()};  // normalised
  std::vector<ArmJoint> joints;
  bool has_inertial{false};
  double mass{0.0};
  Eigen::Vector3d com{0, 0, 0};
  Eigen::Matrix3d inertia{Eigen::Matrix3d::Zero()};  // about com, body axes
  // as given: principal moments and the frame's quat, or the full tensor
  std::optional<Eigen::Vector3d> diaginertia;
  std::optional<Eigen::Quaterniond> iquat;
  std::optional<std::array<double, 6>> fullinertia;
};

struct ArmSite {
  std::string name, body;
  Eigen::Vector3d pos{0, 0, 0};
  Eigen::Quaterniond quat{Eigen::Quaterniond::Identity()};
};

struct ArmData {
  std::string name, source;
  std::vector<ArmBody> bodies;  // parents before children
  std::vector<ArmSite> sites;
  std::vector<std::string> points;                    // points the tests evaluate
  std::vector<std::vector<std::string>> couplings;    // joints the maker couples (grippers)
  std::vector<ArmJoint> joints() const {
    std::vector<ArmJoint> j;
    for (const ArmBody& b : bodies) j.insert(j.end(), b.joints.begin(), b.joints.end());
    return j;
  }
};

inline Eigen::Vector3d vec3(const nlohmann::json& j) { return {j[0].get<double>(), j[1].get<double>(), j[2].get<double>()}; }
inline Eigen::Quaterniond quat4(const nlohmann::json& j) {
  return Eigen::Quaterniond(j[0].get<double>(), j[1].get<double>(), j[2].get<double>(), j[3].get<double>()).normalized();
}

inline ArmData load_arm(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  const nlohmann::json j = nlohmann::json::parse(in);
  ArmData a;
  a.name = j.at("name");
  a.source = j.at("source");
  for (const auto& jb : j.at("bodies")) {
    ArmBody b;
    b.name = jb.at("name");
    b.parent = jb.at("parent");
    b.pos = vec3(jb.at("pos"));
    if (jb.contains("quat")) b.quat = quat4(jb["quat"]);
    if (jb.contains("joints"))
      for (const auto& jj : jb["joints"]) {
        ArmJoint k;
        k.name = jj.at("name");
        k.slide = jj.at("type") == "slide";
        k.axis = vec3(jj.at("axis"));
        if (jj.contains("pos")) k.pos = vec3(jj["pos"]);
        if (jj.contains("range")) k.range = std::make_pair(jj["range"][0].get<double>(), jj["range"][1].get<double>());
        if (jj.contains("ref")) k.ref = jj["ref"];
        if (jj.contains("armature")) k.armature = jj["armature"];
        if (jj.contains("effort")) k.effort = jj["effort"];
        b.joints.push_back(k);
      }
    if (jb.contains("inertial")) {
      const auto& ji = jb["inertial"];
      b.has_inertial = true;
      b.mass = ji.at("mass");
      b.com = vec3(ji.at("pos"));
      if (ji.contains("fullinertia")) {
        std::array<double, 6> f;
        for (int i = 0; i < 6; ++i) f[i] = ji["fullinertia"][i];
        b.fullinertia = f;
        b.inertia << f[0], f[3], f[4], f[3], f[1], f[5], f[4], f[5], f[2];
      } else {
        b.diaginertia = vec3(ji.at("diaginertia"));
        b.iquat = ji.contains("quat") ? quat4(ji["quat"]) : Eigen::Quaterniond::Identity();
        const Eigen::Matrix3d R = b.iquat->toRotationMatrix();
        b.inertia = R * b.diaginertia->asDiagonal() * R.transpose();
      }
    }
    a.bodies.push_back(b);
  }
  for (const auto& js : j.at("sites")) {
    ArmSite s;
    s.name = js.at("name");
    s.body = js.at("body");
    s.pos = vec3(js.at("pos"));
    if (js.contains("quat")) s.quat = quat4(js["quat"]);
    a.sites.push_back(s);
  }
  for (const auto& p : j.at("points")) a.points.push_back(p);
  if (j.contains("couplings"))
    for (const auto& c : j["couplings"]) a.couplings.push_back(c.get<std::vector<std::string>>());
  return a;
}

// ---- writing the arm as a robot file ----

inline std::string n17(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}
inline std::string v3(const Eigen::Vector3d& v) { return n17(v.x()) + " " + n17(v.y()) + " " + n17(v.z()); }
inline std::string q4(const Eigen::Quaterniond& q) { return n17(q.w()) + " " + n17(q.x()) + " " + n17(q.y()) + " " + n17(q.z()); }
inline double deg(double rad) { return rad * 180.0 / M_PI; }

enum class MjcfStyle {
  kToday,    // Menagerie's style of 2025: radians, quats, default classes, autolimits unstated,
             // attributes newer than MuJoCo 2.2.2, actuator defaults, meshes, a camera
  kDegrees,  // the older style: degrees, euler and axisangle orientations, autolimits stated,
             // every first joint of a chain with a ref (the body turned back by it)
};

// The arm as an MJCF file. Bodies without an inertial in the data get no geom that could
// carry mass; a body welded to the world gets a mesh (it needs no mass).
inline std::string arm_mjcf(const ArmData& a, MjcfStyle style) {
  const bool today = style == MjcfStyle::kToday;
  std::ostringstream s;
  s << "<mujoco model=\"" << a.name << "\">\n";
  if (today) {
    s << "  <compiler angle=\"radian\" meshdir=\"assets\"/>\n  <option integrator=\"implicitfast\"/>\n"
      << "  <default>\n    <default class=\"arm\">\n"
      << "      <joint damping=\"1\" frictionloss=\"0.1\" actuatorgravcomp=\"true\"/>\n"
      << "      <position kp=\"100\" kv=\"10\" inheritrange=\"1\"/>\n"
      << "      <default class=\"visual\"><geom type=\"mesh\" contype=\"0\" conaffinity=\"0\" group=\"2\"/></default>\n"
      << "      <site size=\"0.001\" rgba=\"1 0 0 1\" group=\"4\"/>\n    </default>\n  </default>\n"
      << "  <asset><mesh name=\"shell\" file=\"shell.stl\"/></asset>\n";
  } else {
    s << "  <compiler angle=\"degree\" eulerseq=\"XYZ\" autolimits=\"true\"/>\n";
  }
  s << "  <worldbody>\n    <light pos=\"0 0 2\"/>\n";
  std::map<std::string, bool> moved;
  std::function<void(const std::string&, int)> write = [&](const std::string& parent, int depth) {
    for (const ArmBody& b : a.bodies) {
      if (b.parent != parent) continue;
      const std::string ind(2 * static_cast<std::size_t>(depth), ' ');
      moved[b.name] = !b.joints.empty() || (!parent.empty() && moved[parent]);
      Eigen::Quaterniond q = b.quat;
      std::vector<double> refs(b.joints.size(), 0.0);
      if (!today && !b.joints.empty() && !b.joints[0].slide && b.joints[0].pos.isZero()) {
        // a ref on the first joint: the file draws the body turned by it, the same kinematics
        refs[0] = 0.25;
        q = q * Eigen::Quaterniond(Eigen::AngleAxisd(refs[0], b.joints[0].axis.normalized()));
      }
      s << ind << "<body name=\"" << b.name << "\" pos=\"" << v3(b.pos) << "\"";
      if (today) {
        s << " quat=\"" << q4(q) << "\"" << (parent.empty() ? " childclass=\"arm\" gravcomp=\"0\"" : "");
      } else {
        const Eigen::Vector3d e = q.toRotationMatrix().eulerAngles(2, 1, 0);  // R = Rz Ry Rx: extrinsic X, Y, Z
        s << " euler=\"" << n17(deg(e[2])) << " " << n17(deg(e[1])) << " " << n17(deg(e[0])) << "\"";
      }
      s << ">\n";
      if (b.has_inertial) {
        s << ind << "  <inertial pos=\"" << v3(b.com) << "\" mass=\"" << n17(b.mass) << "\"";
        if (b.fullinertia) {
          const auto& f = *b.fullinertia;
          s << " fullinertia=\"" << n17(f[0]) << " " << n17(f[1]) << " " << n17(f[2]) << " " << n17(f[3]) << " "
            << n17(f[4]) << " " << n17(f[5]) << "\"";
        } else if (today) {
          s << " quat=\"" << q4(*b.iquat) << "\" diaginertia=\"" << v3(*b.diaginertia) << "\"";
        } else {
          const Eigen::AngleAxisd aa(*b.iquat);
          s << " axisangle=\"" << v3(aa.axis()) << " " << n17(deg(aa.angle())) << "\" diaginertia=\"" << v3(*b.diaginertia) << "\"";
        }
        s << "/>\n";
      }
      for (std::size_t k = 0; k < b.joints.size(); ++k) {
        const ArmJoint& j = b.joints[k];
        const double unit = !today && !j.slide ? 180.0 / M_PI : 1.0;
        s << ind << "  <joint name=\"" << j.name << "\"" << (j.slide ? " type=\"slide\"" : "") << " axis=\"" << v3(j.axis)
          << "\"";
        if (!j.pos.isZero()) s << " pos=\"" << v3(j.pos) << "\"";
        if (j.range) {
          s << " range=\"" << n17(j.range->first * unit) << " " << n17(j.range->second * unit) << "\"";
          if (!today) s << " limited=\"true\"";
        }
        if (refs[k] != 0.0) s << " ref=\"" << n17(refs[k] * unit) << "\"";
        if (j.armature != 0.0) s << " armature=\"" << n17(j.armature) << "\"";
        if (today && j.effort > 0.0) s << " actuatorfrcrange=\"" << n17(-j.effort) << " " << n17(j.effort) << "\"";
        s << "/>\n";
      }
      if (today && (b.has_inertial || !moved[b.name])) s << ind << "  <geom class=\"visual\" mesh=\"shell\"/>\n";
      if (today && b.name == a.bodies.back().name) s << ind << "  <camera name=\"wrist\" resolution=\"640 480\"/>\n";
      for (const ArmSite& site : a.sites)
        if (site.body == b.name) {
          s << ind << "  <site name=\"" << site.name << "\" pos=\"" << v3(site.pos) << "\"";
          if (today) {
            s << " quat=\"" << q4(site.quat) << "\"";
          } else {
            const Eigen::AngleAxisd aa(site.quat);
            s << " axisangle=\"" << v3(aa.axis()) << " " << n17(deg(aa.angle())) << "\"";
          }
          s << "/>\n";
        }
      write(b.name, depth + 1);
      s << ind << "</body>\n";
    }
  };
  write("", 2);
  s << "  </worldbody>\n";
  if (!a.couplings.empty()) {
    s << "  <equality>\n";
    for (const auto& c : a.couplings)
      if (c.size() == 2) s << "    <joint joint1=\"" << c[0] << "\" joint2=\"" << c[1] << "\"/>\n";
    s << "  </equality>\n";
  }
  if (today) {
    s << "  <actuator>\n";
    for (const ArmJoint& j : a.joints()) s << "    <position class=\"arm\" joint=\"" << j.name << "\"/>\n";
    s << "  </actuator>\n";
  }
  s << "</mujoco>\n";
  return s.str();
}

// The arm as a URDF: a link per body (its inertial in the link frame), a joint per body (a
// URDF joint is the child link's frame, so an anchor off the body origin is not written: the
// arms of the suite have none), sites as links on fixed joints, couplings as <mimic>. A URDF
// has no rotor inertia: the file's armature is left out.
inline std::string arm_urdf(const ArmData& a) {
  auto rpy = [](const Eigen::Quaterniond& q) {
    const Eigen::Vector3d e = q.toRotationMatrix().eulerAngles(2, 1, 0);  // URDF: R = Rz(y) Ry(p) Rx(r)
    return n17(e[2]) + " " + n17(e[1]) + " " + n17(e[0]);
  };
  std::map<std::string, std::string> mimic_of;
  for (const auto& c : a.couplings)
    if (c.size() == 2) mimic_of[c[1]] = c[0];
  std::ostringstream s;
  s << "<?xml version=\"1.0\"?>\n<robot name=\"" << a.name << "\">\n  <link name=\"world\"/>\n";
  for (const ArmBody& b : a.bodies) {
    if (b.joints.size() > 1) throw std::runtime_error(b.name + ": a URDF link has one joint");
    s << "  <link name=\"" << b.name << "\">";
    if (b.has_inertial && b.mass > 0.0) {
      const Eigen::Matrix3d& I = b.inertia;
      s << "<inertial><origin xyz=\"" << v3(b.com) << "\"/><mass value=\"" << n17(b.mass) << "\"/><inertia ixx=\""
        << n17(I(0, 0)) << "\" iyy=\"" << n17(I(1, 1)) << "\" izz=\"" << n17(I(2, 2)) << "\" ixy=\"" << n17(I(0, 1))
        << "\" ixz=\"" << n17(I(0, 2)) << "\" iyz=\"" << n17(I(1, 2)) << "\"/></inertial>";
    }
    s << "</link>\n";
    const std::string parent = b.parent.empty() ? "world" : b.parent;
    s << "  <joint name=\"" << (b.joints.empty() ? b.name + "_weld" : b.joints[0].name) << "\" type=\"";
    if (b.joints.empty()) {
      s << "fixed\">";
    } else {
      const ArmJoint& j = b.joints[0];
      if (!j.pos.isZero() || j.ref != 0.0) throw std::runtime_error(j.name + ": an anchor or ref has no URDF form here");
      s << (j.slide ? "prismatic" : (j.range ? "revolute" : "continuous")) << "\"><axis xyz=\"" << v3(j.axis.normalized())
        << "\"/>";
      if (j.range || j.slide) {
        const auto r = j.range ? *j.range : std::make_pair(-1e3, 1e3);
        s << "<limit lower=\"" << n17(r.first) << "\" upper=\"" << n17(r.second) << "\" effort=\"" << n17(j.effort)
          << "\" velocity=\"0\"/>";
      }
      if (mimic_of.count(j.name)) s << "<mimic joint=\"" << mimic_of[j.name] << "\"/>";
    }
    s << "<origin xyz=\"" << v3(b.pos) << "\" rpy=\"" << rpy(b.quat) << "\"/><parent link=\"" << parent
      << "\"/><child link=\"" << b.name << "\"/></joint>\n";
  }
  for (const ArmSite& site : a.sites)
    s << "  <link name=\"" << site.name << "\"/>\n  <joint name=\"" << site.name << "_weld\" type=\"fixed\"><origin xyz=\""
      << v3(site.pos) << "\" rpy=\"" << rpy(site.quat) << "\"/><parent link=\"" << site.body << "\"/><child link=\""
      << site.name << "\"/></joint>\n";
  s << "</robot>\n";
  return s.str();
}

// ---- the second route to the dynamics ----

struct ReferenceState {
  std::vector<std::string> joints;  // the free joints, in tree order
  Eigen::MatrixXd M;                // joint-space inertia, armature included
  Eigen::Matrix3Xd J_v;             // the point's translational Jacobian, world frame
  Eigen::Vector3d p_W;              // the point, world frame
};

// M(q), the Jacobian and position of `point` ("BODY", "SITE" or either with ":x,y,z" in
// its frame) at q (the free joints in tree order), with `locked` joints held at their
// values; `with_armature` false leaves the file's armature out (a URDF has none).
inline ReferenceState reference_state(const ArmData& a, const Eigen::VectorXd& q, const std::string& point,
                                      const std::map<std::string, double>& locked = {}, bool with_armature = true) {
  ReferenceState r;
  std::map<std::string, double> value = locked;
  std::vector<const ArmJoint*> free;
  for (const ArmBody& b : a.bodies)
    for (const ArmJoint& j : b.joints)
      if (!locked.count(j.name)) free.push_back(&j);
  if (static_cast<std::size_t>(q.size()) != free.size()) throw std::runtime_error("wrong posture size");
  for (std::size_t i = 0; i < free.size(); ++i) {
    value[free[i]->name] = q[static_cast<Eigen::Index>(i)];
    r.joints.push_back(free[i]->name);
  }
  const int n = static_cast<int>(free.size());
  struct Dof {
    bool slide;
    Eigen::Vector3d axis_W, anchor_W;
  };
  std::vector<Dof> dofs(static_cast<std::size_t>(n));
  std::map<std::string, Eigen::Isometry3d> pose;
  std::map<std::string, std::vector<int>> moving;  // the free dofs that move a body
  for (const ArmBody& b : a.bodies) {
    Eigen::Isometry3d T = b.parent.empty() ? Eigen::Isometry3d::Identity() : pose.at(b.parent);
    std::vector<int> m = b.parent.empty() ? std::vector<int>{} : moving.at(b.parent);
    T = T * Eigen::Translation3d(b.pos) * b.quat;
    for (const ArmJoint& j : b.joints) {
      const Eigen::Vector3d u = j.axis.normalized();
      const double d = value.at(j.name) - j.ref;
      const auto it = std::find(r.joints.begin(), r.joints.end(), j.name);
      if (it != r.joints.end()) {
        const int k = static_cast<int>(it - r.joints.begin());
        dofs[static_cast<std::size_t>(k)] = {j.slide, T.linear() * u, T * j.pos};
        m.push_back(k);
      }
      if (j.slide) {
        T = T * Eigen::Translation3d(u * d);
      } else {
        T = T * Eigen::Translation3d(j.pos) * Eigen::AngleAxisd(d, u) * Eigen::Translation3d(-j.pos);
      }
    }
    pose[b.name] = T;
    moving[b.name] = m;
  }
  auto jacobian = [&](const std::vector<int>& m, const Eigen::Vector3d& p, Eigen::Matrix3Xd* Jv, Eigen::Matrix3Xd* Jw) {
    Jv->setZero(3, n);
    Jw->setZero(3, n);
    for (int k : m) {
      const Dof& d = dofs[static_cast<std::size_t>(k)];
      if (d.slide) {
        Jv->col(k) = d.axis_W;
      } else {
        Jv->col(k) = d.axis_W.cross(p - d.anchor_W);
        Jw->col(k) = d.axis_W;
      }
    }
  };
  r.M.setZero(n, n);
  for (const ArmBody& b : a.bodies) {
    if (!b.has_inertial) continue;
    const Eigen::Isometry3d& T = pose.at(b.name);
    Eigen::Matrix3Xd Jv, Jw;
    jacobian(moving.at(b.name), T * b.com, &Jv, &Jw);
    const Eigen::Matrix3d I_W = T.linear() * b.inertia * T.linear().transpose();
    r.M += b.mass * Jv.transpose() * Jv + Jw.transpose() * I_W * Jw;
  }
  if (with_armature)
    for (int k = 0; k < n; ++k) r.M(k, k) += free[static_cast<std::size_t>(k)]->armature;
  // the point
  const auto colon = point.find(':');
  const std::string frame = point.substr(0, colon);
  Eigen::Vector3d off = Eigen::Vector3d::Zero();
  if (colon != std::string::npos) {
    std::istringstream in(point.substr(colon + 1));
    char c;
    in >> off.x() >> c >> off.y() >> c >> off.z();
  }
  std::string body = frame;
  Eigen::Isometry3d T_BF = Eigen::Isometry3d::Identity();
  for (const ArmSite& s : a.sites)
    if (s.name == frame) {
      body = s.body;
      T_BF = Eigen::Translation3d(s.pos) * s.quat;
    }
  r.p_W = pose.at(body) * (T_BF * off);
  Eigen::Matrix3Xd Jw;
  jacobian(moving.at(body), r.p_W, &r.J_v, &Jw);
  return r;
}

}  // namespace mrms::testing
