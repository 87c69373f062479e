#include "src/robot/mjcf_robot.h"

#include <Eigen/Geometry>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "src/common/errors.h"
#include "src/common/number_format.h"
#include "src/common/utf8.h"
#include "src/robot/mjcf_dialect.h"
#include "src/robot/mujoco_adapter.h"

namespace mrms {
namespace {


// Compiled values, space-separated, each exactly (number_format.h)
template <class T, std::size_t N>
std::string nums(const std::array<T, N>& x) {
  std::string s;
  for (std::size_t i = 0; i < N; ++i) {
    if (i) s += ' ';
    s += exact_number(static_cast<double>(x[i]));
  }
  return s;
}

// The compiled tree (mujoco_adapter.h: MuJoCo's values as plain data) checked as an arm
// (appended piece by piece: GCC 12 warns falsely (-Wrestrict) on "literal" + std::string&&)
std::string element_label(const char* kind, const std::string& name, std::size_t index) {
  std::string s = kind;
  if (name.empty()) {
    s += " #";
    s += std::to_string(index);
  } else {
    s += " '";
    s += name;
    s += "'";
  }
  return s;
}
std::string body_label(const CompiledBody& body, int b) { return element_label("MJCF body", body.name, static_cast<std::size_t>(b)); }

void check_model(const CompiledTree& t) {
  const int nbody = static_cast<int>(t.bodies.size());
  MRMS_CHECK(nbody - 1 <= kMaxMjcfBodies, "the body count is checked before compiling (mjcf_dialect.h)");
  if (t.joints.empty()) throw InputError("MJCF: no joint; expected an arm with hinge or slide joints");
  std::set<std::string> body_names;
  for (int b = 1; b < nbody; ++b) {
    const CompiledBody& body = t.bodies[b];
    const std::string what = body_label(body, b);
    if (body.name.empty()) throw InputError(what + " has no name; expected every body named (points and flanges name bodies)");
    check_utf8(body.name, what + " name");
    body_names.insert(body.name);
    const Eigen::Map<const Eigen::Vector3d> p(body.pos.data());
    if (!p.allFinite() || p.norm() > kMaxLength_m)
      throw InputError(what + ": pos is not within " + significant(kMaxLength_m, 6) + " m of its parent");
    const double mass = body.mass;
    if (!std::isfinite(mass) || mass < 0.0 || mass > kMaxLinkMass_kg)
      throw InputError(what + ": mass " + significant(mass, 6) + " kg; expected a finite value in [0, " + significant(kMaxLinkMass_kg, 6) + "]");
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(body.inertia[k]) || body.inertia[k] < 0.0)
        throw InputError(what + ": inertia is not finite and non-negative");
    const Eigen::Map<const Eigen::Vector3d> ipos(body.ipos.data());
    if (!ipos.allFinite() || ipos.norm() > kMaxLength_m)
      throw InputError(what + ": centre of mass is not within " + significant(kMaxLength_m, 6) + " m of the body");
  }
  for (std::size_t j = 0; j < t.joints.size(); ++j) {
    const CompiledJoint& joint = t.joints[j];
    const std::string what = element_label("MJCF joint", joint.name, j) + " (body '" + t.bodies[joint.body].name + "')";
    if (joint.type == CompiledJoint::Type::kOther)
      throw InputError(what + ": a free or ball joint; expected hinge or slide joints only (a fixed-base arm)");
    if (joint.name.empty()) throw InputError(what + " has no name; expected every joint named (trajectories name joints)");
    check_utf8(joint.name, what + " name");
    if (joint.limited && !(joint.range[0] < joint.range[1]))
      throw InputError(what + ": range " + significant(joint.range[0], 6) + " " + significant(joint.range[1], 6) + "; expected lower < upper");
    for (int k = 0; k < 2; ++k)
      if (!std::isfinite(joint.range[k])) throw InputError(what + ": range is not finite");
    if (!(joint.armature >= 0.0 && joint.armature <= kMaxArmature))
      throw InputError(what + ": armature is not finite in [0, " + significant(kMaxArmature, 6) + "]");
    if (!std::isfinite(joint.qpos0) || std::abs(joint.qpos0) > kMaxJointValue)
      throw InputError(what + ": ref is not within +-" + significant(kMaxJointValue, 6));
  }
  for (const CompiledSite& s : t.sites) {
    if (s.name.empty()) continue;  // unnamed sites name no point
    check_utf8(s.name, "MJCF site name");
    if (body_names.count(s.name))
      throw InputError("MJCF site '" + s.name + "' has the name of a body; points name bodies and sites, so expected "
                       "different names");
  }
}

const char* geom_type_name(CompiledGeom::Type t) {
  switch (t) {
    case CompiledGeom::Type::kSphere: return "sphere";
    case CompiledGeom::Type::kCapsule: return "capsule";
    case CompiledGeom::Type::kEllipsoid: return "ellipsoid";
    case CompiledGeom::Type::kCylinder: return "cylinder";
    case CompiledGeom::Type::kBox: return "box";
    case CompiledGeom::Type::kOther: break;
  }
  return nullptr;  // planes belong to the world, meshes were dropped
}

// A compiled joint as the robot's joint description (the armature and effort are the caller's)
JointInfo joint_info(const CompiledJoint& joint) {
  JointInfo info;
  info.name = joint.name;
  info.prismatic = joint.type == CompiledJoint::Type::kSlide;
  info.limited = joint.limited;
  info.lower = joint.range[0];
  info.upper = joint.range[1];
  return info;
}

Eigen::Quaterniond quat_of(const std::array<double, 4>& q) { return Eigen::Quaterniond(q[0], q[1], q[2], q[3]); }
Eigen::Vector3d vec_of(const std::array<double, 3>& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

// The body tree written back from the compiled model, as elements (mjcf_element.h): the one
// MJCF writer of the suite. Locked joints become part of their body's pose: MuJoCo places a
// body at its pos/quat, then applies its joints in order, each about (hinge) or along
// (slide) its axis through its anchor, by qpos - qpos0; so a locked prefix of a body's joints
// composes into the pose, and the body frame - where its inertia, geoms, sites and children
// are - is what it was at the locked values.
class Writer {
 public:
  Writer(const CompiledTree& t, const std::vector<bool>& dropped, const MjcfOptions& o,
         const std::map<std::string, double>& effort, RobotMjcf* out)
      : t_(t), dropped_(dropped), o_(o), effort_(effort), out_(out) {
    for (const JointLock& l : o.locked_joints) locked_[l.joint] = l.value;
  }

  MjcfElement body(int b) {
    const CompiledBody& body = t_.bodies[b];
    Eigen::Vector3d p = vec_of(body.pos);
    Eigen::Quaterniond q = quat_of(body.quat);
    bool free_seen = false;
    std::vector<MjcfElement> joints;
    for (const int j : body.joints) {
      const CompiledJoint& joint = t_.joints[j];
      if (const auto it = locked_.find(joint.name); it != locked_.end()) {
        if (free_seen)
          throw InputError("MJCF body '" + body.name + "': joint '" + joint.name + "' is locked but follows a joint "
                           "that is not; MuJoCo applies a body's joints in order, so lock the joints before it too");
        const double d = it->second - joint.qpos0;
        const Eigen::Vector3d axis = vec_of(joint.axis);
        if (joint.type == CompiledJoint::Type::kSlide) {
          p += q * (axis * d);
        } else {  // a rotation about the axis through the anchor
          const Eigen::Vector3d anchor = vec_of(joint.pos);
          const Eigen::Quaterniond r(Eigen::AngleAxisd(d, axis.normalized()));
          p += q * (anchor - r * anchor);
          q = q * r;
        }
        continue;
      }
      free_seen = true;
      joints.push_back(joint_element(joint));
    }
    q.normalize();
    MjcfElement e{"body", {{"name", body.name}}, {}};
    e.set("pos", exact_number(p.x()) + " " + exact_number(p.y()) + " " + exact_number(p.z()))
        .set("quat", exact_number(q.w()) + " " + exact_number(q.x()) + " " + exact_number(q.y()) + " " + exact_number(q.z()));
    // every body that carries anything keeps it: a mass, or an inertia (of a welded body,
    // which MuJoCo compiles with zero mass)
    const bool inertia = body.inertia[0] != 0.0 || body.inertia[1] != 0.0 || body.inertia[2] != 0.0;
    if (body.mass > 0.0 || inertia) {
      e.children.push_back(MjcfElement{"inertial", {}, {}}
                               .set("pos", nums(body.ipos))
                               .set("quat", nums(body.iquat))
                               .set("mass", exact_number(body.mass))
                               .set("diaginertia", nums(body.inertia)));
    }
    for (MjcfElement& j : joints) e.children.push_back(std::move(j));
    if (o_.form == MjcfForm::kScene) {
      for (const CompiledGeom& g : body.geoms) {
        const char* type = geom_type_name(g.type);
        if (!type) continue;
        e.children.push_back(MjcfElement{"geom", {}, {}}
                                 .set("type", type)
                                 .set("size", nums(g.size))
                                 .set("pos", nums(g.pos))
                                 .set("quat", nums(g.quat))
                                 .set("contype", std::to_string(o_.contype))
                                 .set("conaffinity", std::to_string(o_.conaffinity))
                                 .set("rgba", nums(g.rgba)));
      }
    }
    out_->body_names.push_back(body.name);
    LinkFrame f;
    f.link = f.body = body.name;
    out_->links.push_back(f);
    for (const CompiledSite& s : t_.sites) {  // sites are points in their body
      if (s.body != b || s.name.empty()) continue;
      LinkFrame sf;
      sf.link = s.name;
      sf.body = body.name;
      sf.p_BL = vec_of(s.pos);
      sf.q_BL = quat_of(s.quat).normalized();
      out_->links.push_back(sf);
    }
    out_->total_mass_kg += body.mass;
    for (std::size_t c = static_cast<std::size_t>(b) + 1; c < t_.bodies.size(); ++c)
      if (t_.bodies[c].parent == b && !dropped_[c]) e.children.push_back(this->body(static_cast<int>(c)));
    return e;
  }

 private:
  MjcfElement joint_element(const CompiledJoint& joint) {
    JointInfo info = joint_info(joint);
    info.armature_file = joint.armature;
    info.armature_added = o_.armature;
    if (const auto it = effort_.find(info.name); it != effort_.end()) info.effort_limit = it->second;
    out_->joints.push_back(info);
    MjcfElement e{"joint", {{"name", info.name}, {"type", info.prismatic ? "slide" : "hinge"}}, {}};
    e.set("pos", nums(joint.pos)).set("axis", nums(joint.axis)).set("limited", info.limited ? "true" : "false");
    if (info.limited) e.set("range", exact_number(info.lower) + " " + exact_number(info.upper));
    // the file's zero: qpos = ref puts the body where the file draws it
    if (joint.qpos0 != 0.0) e.set("ref", exact_number(joint.qpos0));
    e.set("armature", exact_number(joint.armature + o_.armature)).set("damping", "0");
    return e;
  }

  const CompiledTree& t_;
  const std::vector<bool>& dropped_;
  const MjcfOptions& o_;
  const std::map<std::string, double>& effort_;
  RobotMjcf* out_;
  std::map<std::string, double> locked_;
};

// The warning that names joints the file couples (its equality constraints are dropped), so
// that a user knows which to lock
std::string coupling_warning(const ReducedMjcf& reduced, const RobotMjcf& robot) {
  std::set<std::string> free;
  for (const JointInfo& j : robot.joints) free.insert(j.name);
  std::string list;
  for (const MjcfCoupling& c : reduced.couplings) {
    std::string joints;
    for (const std::string& j : c.joints)
      if (free.count(j)) joints += (joints.empty() ? "" : ", ") + j;
    if (!joints.empty()) list += (list.empty() ? "" : "; ") + c.what + ": " + joints;
  }
  if (list.empty()) return "";
  return "MJCF: joints coupled by the file's equality constraints move independently in the metrics (the constraints are "
         "dropped): " + list + "; lock them to hold them rigid (--lock JOINT=VALUE,...; Python lock={...})";
}

}  // namespace

bool looks_like_mjcf(const std::string& text) {
  size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (text.compare(i, 5, "<?xml") == 0 || text.compare(i, 4, "<!--") == 0) {
      const size_t end = text.find(text.compare(i, 4, "<!--") == 0 ? "-->" : "?>", i);
      if (end == std::string::npos) return false;
      i = end + 2;
      if (text[i] == '>') ++i;
      continue;
    }
    break;
  }
  if (text.compare(i, 7, "<mujoco") != 0) return false;
  const char c = i + 7 < text.size() ? text[i + 7] : '\0';
  return c == '>' || c == '/' || std::isspace(static_cast<unsigned char>(c));
}

RobotMjcf mjcf_to_robot_mjcf(const std::string& text, const MjcfOptions& options) {
  if (!options.name_prefix.empty()) throw InputError("MJCF robots take no name prefix");
  check_armature(options.armature, "armature");
  const ReducedMjcf reduced = reduce_mjcf(text);
  RobotMjcf out;
  out.form = options.form;
  out.robot_name = reduced.model_name;
  check_utf8(out.robot_name, "MJCF model name");
  out.warnings = reduced.warnings;
  CompiledTree t;
  try {
    t = compile_tree(reduced.text);
  } catch (const InputError& err) {
    // the reduced text keeps the file's lines: MuJoCo's "line N" is the user's line N
    throw InputError(std::string("MJCF (as reduced for MuJoCo 2.2.2, lines as in the file): ") + err.what());
  }
  check_model(t);
  const int nbody = static_cast<int>(t.bodies.size());
  // all movable joints before locking, for the locks' check
  std::vector<JointInfo> all;
  for (const CompiledJoint& j : t.joints) all.push_back(joint_info(j));
  check_joint_locks(options.locked_joints, all);
  std::vector<bool> dropped(static_cast<std::size_t>(nbody), false);
  for (const std::string& d : options.drop_links) {
    int b = 1;
    while (b < nbody && t.bodies[b].name != d) ++b;
    if (b == nbody) throw InputError("MJCF: no body named '" + d + "' to drop");
    dropped[b] = true;
  }
  for (int b = 1; b < nbody; ++b)
    if (dropped[t.bodies[b].parent]) dropped[b] = true;  // parents come first in MuJoCo's order
  for (const JointLock& l : options.locked_joints)
    for (const CompiledJoint& j : t.joints)
      if (j.name == l.joint && dropped[j.body])
        throw InputError("MJCF: locked joint '" + l.joint + "' is in a dropped subtree");
  Writer w(t, dropped, options, reduced.effort_limits, &out);
  for (int b = 1; b < nbody; ++b)
    if (t.bodies[b].parent == 0 && !dropped[b]) out.bodies.push_back(w.body(b));
  out.worldbody_xml = write_mjcf(out.bodies, 2);
  if (out.joints.empty()) throw InputError("MJCF: no movable joint left after locking");
  if (const std::string c = coupling_warning(reduced, out); !c.empty()) out.warnings.push_back(c);
  return out;
}

std::string export_robot_mjcf(const RobotMjcf& robot) {
  std::string doc = standalone_mjcf(robot);
  std::vector<MjcfElement> motors;
  for (const JointInfo& j : robot.joints)
    if (j.effort_limit > 0.0)
      motors.push_back(MjcfElement{"motor", {}, {}}
                           .set("joint", j.name)
                           .set("forcelimited", "true")
                           .set("forcerange", exact_number(-j.effort_limit) + " " + exact_number(j.effort_limit)));
  if (motors.empty()) return doc;
  const auto end = doc.rfind("</mujoco>");
  MRMS_CHECK(end != std::string::npos, "standalone_mjcf ends with </mujoco>");
  return doc.substr(0, end) + write_mjcf(MjcfElement{"actuator", {}, std::move(motors)}, 1) + "</mujoco>\n";
}

}  // namespace mrms
