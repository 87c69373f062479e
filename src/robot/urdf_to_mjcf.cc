#include "src/robot/urdf_to_mjcf.h"

#include <console_bridge/console.h>
#include <tinyxml2.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <urdf_parser/urdf_parser.h>

#include "src/common/errors.h"
#include "src/common/number_format.h"
#include "src/metrics/mass_properties.h"
#include "src/common/utf8.h"
#include "src/common/xml_escape.h"
#include "src/metrics/symmetric_eigen3.h"
#include "src/robot/xml_document.h"

namespace mrms {
namespace {


std::string vec3(double x, double y, double z) { return exact_number(x) + " " + exact_number(y) + " " + exact_number(z); }

// MJCF quat is (w x y z); urdfdom stores (x y z w)
std::string quat(const urdf::Rotation& r) { return exact_number(r.w) + " " + exact_number(r.x) + " " + exact_number(r.y) + " " + exact_number(r.z); }

void set_pose(MjcfElement* e, const urdf::Pose& p) {
  e->set("pos", vec3(p.position.x, p.position.y, p.position.z)).set("quat", quat(p.rotation));
}

// ---- reading: well-formed XML, urdfdom's log captured ----

// urdfdom parses with tinyxml (1), which recurses once per nested element and so runs out
// of stack on hostile nesting: the text is checked first (xml_document.h), which also gives
// XML errors with their line.
void check_xml(const std::string& text) {
  tinyxml2::XMLDocument doc;
  parse_xml_document(text, "not a valid URDF robot description", &doc);
}

// What urdfdom logged during one parse.
struct UrdfdomLog {
  std::vector<std::string> errors, warnings;
};

// The console_bridge handler in use while urdfdom parses. One object for the process
// (never freed): console_bridge remembers the handler it replaces as "previous", and a
// later restorePreviousOutputHandler() by anyone must not find a dangling pointer there.
// Outside a parse it has no sink and drops what it is given.
class UrdfdomCapture : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (!sink) return;
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      sink->errors.push_back(text);
    } else if (level == console_bridge::CONSOLE_BRIDGE_LOG_WARN) {
      sink->warnings.push_back("urdfdom: " + text);
    }
  }
  UrdfdomLog* sink{nullptr};
};

// urdfdom reports a broken <inertial>, <visual> or <collision> only in its log and returns
// a model with the element zeroed (a link silently massless), so every error it logs is an
// error of ours. console_bridge has one process-wide handler and level: parses are
// serialised, both are set for the parse and given back after it (also when it throws).
urdf::ModelInterfaceSharedPtr parse_urdf(const std::string& text, UrdfdomLog* log) {
  static std::mutex mutex;
  static UrdfdomCapture* const capture = new UrdfdomCapture;
  const std::lock_guard<std::mutex> lock(mutex);
  struct Scope {
    explicit Scope(UrdfdomLog* log) : handler(console_bridge::getOutputHandler()), level(console_bridge::getLogLevel()) {
      capture->sink = log;
      console_bridge::useOutputHandler(capture);
      console_bridge::setLogLevel(console_bridge::CONSOLE_BRIDGE_LOG_WARN);
    }
    ~Scope() {
      console_bridge::useOutputHandler(handler);
      console_bridge::setLogLevel(level);
      capture->sink = nullptr;
    }
    console_bridge::OutputHandler* handler;
    console_bridge::LogLevel level;
  } scope(log);
  try {
    return urdf::parseURDF(text);
  } catch (const std::exception& e) {  // e.g. a malformed version attribute
    log->errors.push_back(e.what());
    return nullptr;
  }
}

// Breaks the links' shared ownership of their children before the model goes: otherwise a
// long chain is freed by one destructor calling the next, as deep as the chain.
struct ModelReleaser {
  urdf::ModelInterfaceSharedPtr model;
  ~ModelReleaser() {
    if (!model) return;
    for (auto& entry : model->links_) {
      entry.second->child_links.clear();
      entry.second->child_joints.clear();
    }
  }
};

// ---- checks of the model urdfdom returns ----

std::string msg_vec3(double x, double y, double z) { return significant(x, 10) + " " + significant(y, 10) + " " + significant(z, 10); }

std::string link_what(const urdf::Link& link) { return "URDF link '" + link.name + "'"; }
std::string joint_what(const urdf::Joint& joint) { return "URDF joint '" + joint.name + "'"; }

bool finite(const urdf::Vector3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

void check_vector(const urdf::Vector3& v, double max_abs, const std::string& what, const char* unit) {
  if (!finite(v) || std::abs(v.x) > max_abs || std::abs(v.y) > max_abs || std::abs(v.z) > max_abs) {
    throw InputError(what + ": expected finite values within +-" + significant(max_abs, 10) + " " + unit + ", got " +
                     msg_vec3(v.x, v.y, v.z));
  }
}

void check_pose(const urdf::Pose& p, const std::string& what) {
  check_vector(p.position, kMaxLength_m, what + " xyz", "m");
  const urdf::Rotation& r = p.rotation;
  // urdfdom turns rpy into a unit quaternion: finite rpy give a finite one
  if (!std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.z) || !std::isfinite(r.w)) {
    throw InputError(what + " rpy: expected finite angles [rad]");
  }
}

// Names go into MJCF attributes and JSON strings.
void check_name(const std::string& name, const std::string& what) {
  if (name.empty()) throw InputError(what + ": expected a non-empty name");
  check_utf8(name, what + " '" + name + "'");
  for (const char c : name) {
    const auto u = static_cast<unsigned char>(c);
    if (u < 0x20 || u == 0x7F) throw InputError(what + " '" + name + "': control characters are not allowed in names");
  }
}

// An <inertial> present must be physically possible (see urdf_to_mjcf.h).
void check_inertial(const urdf::Link& link) {
  if (!link.inertial) return;
  const urdf::Inertial& in = *link.inertial;
  const std::string what = link_what(link) + " <inertial>";
  if (!std::isfinite(in.mass) || !(in.mass > 0.0) || in.mass > kMaxLinkMass_kg) {
    throw InputError(what + " mass: expected a finite value in (0, " + significant(kMaxLinkMass_kg, 10) + "] kg, got " +
                     significant(in.mass, 10) + " (a massless link has no <inertial> element)");
  }
  check_pose(in.origin, what + " <origin>");
  const double v[6] = {in.ixx, in.iyy, in.izz, in.ixy, in.ixz, in.iyz};
  // a tensor of at most kMaxLinkMass_kg spread over kMaxLength_m
  const double max_inertia = kMaxLinkMass_kg * kMaxLength_m * kMaxLength_m;
  for (const double x : v) {
    if (!std::isfinite(x) || std::abs(x) > max_inertia) {
      throw InputError(what + " <inertia>: expected finite values within +-" + significant(max_inertia, 10) +
                       " kg m^2, got ixx=" + significant(in.ixx, 10) + " iyy=" + significant(in.iyy, 10) + " izz=" + significant(in.izz, 10) +
                       " ixy=" + significant(in.ixy, 10) + " ixz=" + significant(in.ixz, 10) + " iyz=" + significant(in.iyz, 10));
    }
  }
  // six values: symmetric by construction; what is left is its principal moments
  Eigen::Matrix3d I;
  I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  const Eigen::Vector3d m = principal_moments(I);
  if (!is_body_inertia(m, kInertiaTolerance)) {
    throw InputError(what + " <inertia>: not the inertia of a body: principal moments " + msg_vec3(m[0], m[1], m[2]) +
                     " kg m^2 must be >= 0 and satisfy the triangle inequality I1 + I2 >= I3 (to " +
                     significant(kInertiaTolerance, 10) + " of their sum)");
  }
}

void check_geometry(const urdf::Link& link) {
  auto check = [&](const urdf::GeometrySharedPtr& g, const urdf::Pose& origin, const std::string& what) {
    check_pose(origin, what + " <origin>");
    if (!g) return;
    auto size = [&](double x, const char* attr) {
      if (!std::isfinite(x) || !(x > 0.0) || x > kMaxLength_m) {
        throw InputError(what + " " + attr + ": expected a finite value in (0, " + significant(kMaxLength_m, 10) + "] m, got " + significant(x, 10));
      }
    };
    switch (g->type) {
      case urdf::Geometry::SPHERE:
        size(static_cast<const urdf::Sphere&>(*g).radius, "sphere radius");
        break;
      case urdf::Geometry::BOX: {
        const auto& d = static_cast<const urdf::Box&>(*g).dim;
        size(d.x, "box size x");
        size(d.y, "box size y");
        size(d.z, "box size z");
        break;
      }
      case urdf::Geometry::CYLINDER:
        size(static_cast<const urdf::Cylinder&>(*g).radius, "cylinder radius");
        size(static_cast<const urdf::Cylinder&>(*g).length, "cylinder length");
        break;
      default:  // meshes are skipped
        break;
    }
  };
  for (const auto& c : link.collision_array) check(c->geometry, c->origin, link_what(link) + " <collision>");
  for (const auto& v : link.visual_array) check(v->geometry, v->origin, link_what(link) + " <visual>");
}

void check_joint(const urdf::Joint& j) {
  const std::string what = joint_what(j);
  check_pose(j.parent_to_joint_origin_transform, what + " <origin>");
  if (j.type == urdf::Joint::FIXED) return;
  if (j.type != urdf::Joint::REVOLUTE && j.type != urdf::Joint::CONTINUOUS && j.type != urdf::Joint::PRISMATIC) {
    throw InputError(what + ": floating, planar and unknown joints are not supported; expected revolute, "
                     "continuous, prismatic or fixed");
  }
  const urdf::Vector3& a = j.axis;
  if (!finite(a) || (a.x == 0.0 && a.y == 0.0 && a.z == 0.0)) {
    throw InputError(what + " <axis>: expected a finite non-zero vector, got " + msg_vec3(a.x, a.y, a.z));
  }
  if (!j.limits) {
    if (j.type == urdf::Joint::CONTINUOUS) return;
    throw InputError(what + ": a revolute or prismatic joint needs a <limit> element");  // urdfdom checks it too
  }
  const urdf::JointLimits& l = *j.limits;
  if (!std::isfinite(l.effort) || l.effort < 0.0) {
    throw InputError(what + " <limit> effort: expected a finite value >= 0, got " + significant(l.effort, 10));
  }
  if (!std::isfinite(l.velocity) || l.velocity < 0.0) {
    throw InputError(what + " <limit> velocity: expected a finite value >= 0, got " + significant(l.velocity, 10));
  }
  if (j.type == urdf::Joint::CONTINUOUS) return;  // lower and upper do not apply
  if (!std::isfinite(l.lower) || !std::isfinite(l.upper)) {
    throw InputError(what + " <limit>: expected finite lower and upper, got " + significant(l.lower, 10) + ", " + significant(l.upper, 10));
  }
  if (!(l.lower < l.upper)) {
    throw InputError(what + " <limit>: expected lower < upper, got lower = " + significant(l.lower, 10) + ", upper = " +
                     significant(l.upper, 10) + " (an unlimited revolute joint is type=\"continuous\"; one that cannot move is "
                     "type=\"fixed\")");
  }
}

// A tree of bounded depth, so that every walk below ends (and within the stack): urdfdom
// lets through a link that is the child of two joints (it keeps the last, and a cycle
// through it) and links cut off from the root in a loop of their own.
void check_tree(const urdf::ModelInterface& model) {
  std::map<std::string, std::string> parent_joint_of;  // child link -> the joint naming it
  for (const auto& [name, joint] : model.joints_) {
    const auto [it, fresh] = parent_joint_of.emplace(joint->child_link_name, name);
    if (!fresh) {
      throw InputError("URDF link '" + joint->child_link_name + "' is the child of two joints, '" + it->second +
                       "' and '" + name + "'; a URDF is a tree (no loops): each link has at most one parent joint");
    }
    if (joint->child_link_name == joint->parent_link_name) {
      throw InputError(joint_what(*joint) + " connects link '" + joint->child_link_name + "' to itself");
    }
  }
  const urdf::LinkConstSharedPtr root = model.getRoot();
  std::set<const urdf::Link*> seen{root.get()};
  std::vector<std::pair<const urdf::Link*, int>> stack{{root.get(), 1}};
  while (!stack.empty()) {
    const auto [link, depth] = stack.back();
    stack.pop_back();
    if (depth > kMaxChainDepth) {
      throw InputError("URDF link '" + link->name + "' is " + std::to_string(depth) +
                       " links from the root; expected chains of at most " + std::to_string(kMaxChainDepth) + " links");
    }
    for (const auto& child : link->child_links) {
      if (!seen.insert(child.get()).second) {
        throw InputError("URDF link '" + child->name + "' is reached twice from the root; a URDF is a tree (no loops)");
      }
      stack.push_back({child.get(), depth + 1});
    }
  }
  if (seen.size() != model.links_.size()) {
    std::string cut;
    for (const auto& [name, link] : model.links_) {
      if (!seen.count(link.get())) cut += (cut.empty() ? "'" : ", '") + name + "'";
    }
    throw InputError("URDF links " + cut + " are not connected to the root link '" + root->name +
                     "' (their joints form a loop)");
  }
}

void check_model(const urdf::ModelInterface& model) {
  check_utf8(model.getName(), "URDF robot name");
  check_tree(model);
  for (const auto& [name, link] : model.links_) {
    check_name(name, "URDF link name");
    check_inertial(*link);
    check_geometry(*link);
  }
  for (const auto& [name, joint] : model.joints_) {
    check_name(name, "URDF joint name");
    check_joint(*joint);
  }
}

// Unit joint axis of a finite non-zero axis. Axes whose squared norm would under- or
// overflow (components beyond ~1e-150 or 1e150) are scaled by their largest component
// first; every other axis is divided by its norm as it always was (the same bits).
Eigen::Vector3d unit_axis(const urdf::Joint& j) {
  const Eigen::Vector3d a(j.axis.x, j.axis.y, j.axis.z);
  const double n = std::sqrt(a.x() * a.x() + a.y() * a.y() + a.z() * a.z());
  if (std::isfinite(n) && n > 1e-100) return a / n;
  const Eigen::Vector3d s = a / a.cwiseAbs().maxCoeff();
  return s / s.norm();
}



// The pose of a joint's child link in its parent link at the joint's locked value, or at the
// joint origin as written when it is not locked (a URDF joint turns about, or slides along,
// its axis in the joint frame, which is the child link's frame).
struct JointFrame {
  Eigen::Vector3d p;
  Eigen::Quaterniond q;
};
JointFrame joint_frame(const urdf::Joint& j, const std::map<std::string, double>& locked) {
  const urdf::Pose& o = j.parent_to_joint_origin_transform;
  JointFrame f{Eigen::Vector3d(o.position.x, o.position.y, o.position.z),
               Eigen::Quaterniond(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z)};
  const auto it = locked.find(j.name);
  if (it == locked.end()) return f;
  const Eigen::Vector3d axis = unit_axis(j);
  if (j.type == urdf::Joint::PRISMATIC) {
    f.p += f.q * (axis * it->second);
  } else {
    f.q = f.q * Eigen::Quaterniond(Eigen::AngleAxisd(it->second, axis));
  }
  return f;
}

// One MJCF body: a link (scene form) or a moving link with the links welded to it
// (dynamics form).
struct BodyNode {
  std::string name;
  const urdf::Joint* joint{nullptr};  // the joint that moves it; null for the root (scene form)
  Eigen::Vector3d pos{Eigen::Vector3d::Zero()};                  // pose in the parent body
  Eigen::Quaterniond quat{Eigen::Quaterniond::Identity()};
  std::vector<MassPart> parts;  // its links' mass properties, in the body frame
  const urdf::Link* geom_link{nullptr};  // scene form: the link whose geoms it carries
  std::vector<int> children;
};

class Writer {
 public:
  Writer(const MjcfOptions& options, RobotMjcf* out) : opt_(options), out_(out) {
    for (const JointLock& l : options.locked_joints) locked_[l.joint] = l.value;
  }

  // A joint that moves its child: not fixed, not locked
  bool moves(const urdf::Joint* j) const { return j && j->type != urdf::Joint::FIXED && !locked_.count(j->name); }

  // Walks the link tree; `host` is the node carrying `link` (-1: the world) and (p, q) the
  // pose of the link frame in the host's frame.
  void walk(const urdf::Link& link, int host, const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
    const bool scene = opt_.form == MjcfForm::kScene;
    const urdf::Joint* pj = link.parent_joint.get();
    const bool moving = moves(pj);
    int node = host;
    Eigen::Vector3d p_HL = p;
    Eigen::Quaterniond q_HL = q;
    if (scene || moving) {
      node = static_cast<int>(nodes_.size());
      nodes_.push_back({});
      BodyNode& n = nodes_.back();
      n.name = opt_.name_prefix + link.name;
      if (pj) {
        n.joint = pj;
        if (scene) {  // the URDF joint origin as written (at its value, if locked)
          const JointFrame f = joint_frame(*pj, locked_);
          n.pos = f.p;
          n.quat = f.q;
        } else {
          n.pos = p;
          n.quat = q;
        }
      }
      if (scene) n.geom_link = &link;
      (host < 0 ? roots_ : nodes_[static_cast<size_t>(host)].children).push_back(node);
      p_HL = Eigen::Vector3d::Zero();
      q_HL = Eigen::Quaterniond::Identity();
      out_->body_names.push_back(n.name);
    }
    out_->links.push_back({opt_.name_prefix + link.name, node < 0 ? "" : nodes_[static_cast<size_t>(node)].name, p_HL, q_HL});
    if (link.inertial) {  // check_inertial: mass > 0
      const urdf::Inertial& in = *link.inertial;
      out_->total_mass_kg += in.mass;
      if (node >= 0) nodes_[static_cast<size_t>(node)].parts.push_back(mass_part(in, p_HL, q_HL, node != host));
    }
    for (const auto& child : link.child_links) {
      if (dropped_.count(child->name)) continue;
      // pose of the child's joint frame in this node's frame
      const JointFrame f = joint_frame(*child->parent_joint, locked_);
      const Eigen::Quaterniond& q_o = f.q;
      const Eigen::Vector3d& p_o = f.p;
      walk(*child, node, p_HL + q_HL * p_o, q_HL * q_o);
    }
  }

  MjcfElement body(int node) {
    const BodyNode& n = nodes_[static_cast<size_t>(node)];
    MjcfElement b{"body", {{"name", n.name}}, {}};
    if (n.joint) {
      b.set("pos", vec3(n.pos.x(), n.pos.y(), n.pos.z()))
          .set("quat", exact_number(n.quat.w()) + " " + exact_number(n.quat.x()) + " " + exact_number(n.quat.y()) + " " + exact_number(n.quat.z()));
    }
    if (n.joint) joint(*n.joint, &b);
    if (!n.parts.empty()) inertial(n.parts, &b);
    if (n.geom_link) geoms(*n.geom_link, &b);
    for (int c : n.children) b.children.push_back(body(c));
    return b;
  }

  std::set<std::string> dropped_;
  std::vector<int> roots_;

 private:
  // `own_frame`: the link is the body itself; its inertial is taken as written (the general
  // branch with the identity gives the same tensor only to 1 ulp: kept apart so that the
  // scene form's text does not depend on how the dynamics form is made)
  static MassPart mass_part(const urdf::Inertial& in, const Eigen::Vector3d& p_HL, const Eigen::Quaterniond& q_HL,
                            bool own_frame) {
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const auto& r = in.origin.rotation;
    const auto& c = in.origin.position;
    // URDF gives the tensor in the inertial frame (origin rpy); rotate it into H
    const Eigen::Matrix3d R_LI = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
    MassPart part;
    part.mass_kg = in.mass;
    if (own_frame) {
      part.com_B = Eigen::Vector3d(c.x, c.y, c.z);
      part.inertia_B = R_LI * I * R_LI.transpose();
    } else {
      const Eigen::Matrix3d R_HI = q_HL.toRotationMatrix() * R_LI;
      part.com_B = p_HL + q_HL * Eigen::Vector3d(c.x, c.y, c.z);
      part.inertia_B = R_HI * I * R_HI.transpose();
    }
    return part;
  }

  void joint(const urdf::Joint& j, MjcfElement* b) {
    if (!moves(&j)) return;  // check_joint: otherwise revolute, continuous or prismatic
    JointInfo info;
    info.name = opt_.name_prefix + j.name;
    info.prismatic = j.type == urdf::Joint::PRISMATIC;
    info.limited = j.type != urdf::Joint::CONTINUOUS;  // check_joint: lower < upper, both finite
    if (j.limits) {
      info.lower = j.limits->lower;
      info.upper = j.limits->upper;
      info.velocity_limit = j.limits->velocity;
      info.effort_limit = j.limits->effort;
    }
    const Eigen::Vector3d axis = unit_axis(j);  // checked finite and non-zero by check_joint
    MjcfElement e{"joint", {{"name", info.name}, {"type", info.prismatic ? "slide" : "hinge"}}, {}};
    e.set("axis", vec3(axis.x(), axis.y(), axis.z()));
    if (info.limited) {
      e.set("limited", "true").set("range", exact_number(info.lower) + " " + exact_number(info.upper));
    } else {
      e.set("limited", "false");
    }
    info.armature_added = opt_.armature;  // a URDF joint has no rotor inertia of its own
    e.set("armature", exact_number(opt_.armature)).set("damping", "0").set("frictionloss", "0");
    b->children.push_back(e);
    out_->joints.push_back(info);
  }

  void inertial(const std::vector<MassPart>& parts, MjcfElement* b) {
    // combined mass, centre of mass and inertia about it; one part is taken as it is
    const MassPart total = combine_mass_parts(parts);
    const double mass = total.mass_kg;
    const Eigen::Vector3d& com = total.com_B;
    const Eigen::Matrix3d& I = total.inertia_B;
    // Principal moments and axes are computed here (symmetric_eigen3.h) and handed to
    // MuJoCo as diaginertia + quat: MuJoCo's own decomposition of fullinertia stops at
    // 1e-12 and leaves the axes of nearly equal moments (Panda link 1: 0.7034 vs 0.7071
    // kg m^2) ~1e-6 rad off, which moves M(q) by ~3e-8.
    Eigen::Vector3d moments;
    Eigen::Matrix3d V;
    symmetric_eigen_3x3(0.5 * (I + I.transpose()), &moments, &V);
    if (V.determinant() < 0.0) V.col(2) = -V.col(2);  // a rotation, not a reflection
    const Eigen::Quaterniond q_axes(V);
    b->children.push_back(MjcfElement{"inertial", {}, {}}
                              .set("pos", vec3(com.x(), com.y(), com.z()))
                              .set("quat", exact_number(q_axes.w()) + " " + exact_number(q_axes.x()) + " " + exact_number(q_axes.y()) + " " +
                                               exact_number(q_axes.z()))
                              .set("mass", exact_number(mass))
                              .set("diaginertia", vec3(moments[0], moments[1], moments[2])));
  }

  void geoms(const urdf::Link& link, MjcfElement* b) {
    int k = 0;
    auto emit = [&](const urdf::GeometrySharedPtr& g, const urdf::Pose& origin) {
      if (!g) return;
      std::string type, size;
      switch (g->type) {
        case urdf::Geometry::SPHERE: {
          type = "sphere";
          size = exact_number(static_cast<const urdf::Sphere&>(*g).radius);
          break;
        }
        case urdf::Geometry::BOX: {
          const auto& b = static_cast<const urdf::Box&>(*g).dim;
          type = "box";
          size = vec3(0.5 * b.x, 0.5 * b.y, 0.5 * b.z);
          break;
        }
        case urdf::Geometry::CYLINDER: {
          const auto& c = static_cast<const urdf::Cylinder&>(*g);
          type = "cylinder";
          size = exact_number(c.radius) + " " + exact_number(0.5 * c.length);
          break;
        }
        default:
          out_->warnings.push_back("link '" + link.name + "': mesh geometry skipped (primitives only)");
          return;
      }
      MjcfElement geom{"geom", {{"name", opt_.name_prefix + link.name + "_geom" + std::to_string(k++)}}, {}};
      geom.set("type", type).set("size", size);
      set_pose(&geom, origin);
      geom.set("contype", std::to_string(opt_.contype))
          .set("conaffinity", std::to_string(opt_.conaffinity))
          .set("group", "1")
          .set("rgba", colour(link));
      b->children.push_back(geom);
    };
    if (!link.collision_array.empty()) {
      for (const auto& c : link.collision_array) emit(c->geometry, c->origin);
    } else {
      for (const auto& v : link.visual_array) emit(v->geometry, v->origin);
    }
  }

  // report-friendly colours: light links, darker hand (Panda-like)
  static std::string colour(const urdf::Link& link) {
    const bool hand = link.name.find("hand") != std::string::npos || link.name.find("finger") != std::string::npos;
    return hand ? "0.30 0.30 0.32 1" : "0.90 0.90 0.88 1";
  }

  const MjcfOptions& opt_;
  RobotMjcf* out_;
  std::vector<BodyNode> nodes_;
  std::map<std::string, double> locked_;
};

void collect_subtree(const urdf::Link& link, std::set<std::string>* names) {
  names->insert(link.name);
  for (const auto& c : link.child_links) collect_subtree(*c, names);
}

}  // namespace

void check_armature(double armature, const std::string& what) {
  if (!std::isfinite(armature) || !(armature >= 0.0) || armature > kMaxArmature)
    throw InputError(what + ": expected a rotor inertia in [0, " + significant(kMaxArmature, 10) + "] kg m^2, got " +
                     significant(armature, 10));
}

void check_joint_locks(const std::vector<JointLock>& locks, const std::vector<JointInfo>& joints) {
  std::set<std::string> seen;
  for (const JointLock& l : locks) {
    const std::string what = "locked joint '" + l.joint + "'";
    const auto j = std::find_if(joints.begin(), joints.end(), [&](const JointInfo& i) { return i.name == l.joint; });
    if (j == joints.end()) {
      std::string names;
      for (const JointInfo& i : joints) names += (names.empty() ? "" : ", ") + i.name;
      throw InputError(what + ": no movable joint of that name; expected one of: " + names);
    }
    if (!seen.insert(l.joint).second) throw InputError(what + " is locked twice");
    const char* unit = j->prismatic ? " m" : " rad";
    if (!std::isfinite(l.value) || std::abs(l.value) > kMaxJointValue)
      throw InputError(what + " = " + significant(l.value, 10) + ": expected a finite value within +-" + significant(kMaxJointValue, 10) + unit);
    if (j->limited && (l.value < j->lower || l.value > j->upper))
      throw InputError(what + " = " + significant(l.value, 10) + ": outside its limits [" + significant(j->lower, 10) + ", " +
                       significant(j->upper, 10) + "]" + unit);
  }
}

RobotMjcf urdf_to_mjcf(const std::string& urdf_text, const MjcfOptions& options) {
  check_armature(options.armature, "armature");
  check_xml(urdf_text);
  UrdfdomLog log;
  ModelReleaser held{parse_urdf(urdf_text, &log)};
  const urdf::ModelInterfaceSharedPtr& model = held.model;
  if (!log.errors.empty()) {
    std::string all;
    for (const auto& e : log.errors) all += (all.empty() ? "" : "; ") + e;
    throw InputError("not a valid URDF robot description: urdfdom: " + all);
  }
  if (!model || !model->getRoot()) {
    throw InputError("not a valid URDF robot description (urdfdom could not parse it)");
  }
  check_model(*model);
  RobotMjcf out;
  out.robot_name = model->getName();
  out.warnings = log.warnings;
  // the locks, against every movable joint of the file
  std::vector<JointInfo> movable;
  for (const auto& [name, joint] : model->joints_) {
    if (joint->type == urdf::Joint::FIXED) continue;  // check_joint: revolute, continuous or prismatic
    JointInfo info;
    info.name = name;
    info.prismatic = joint->type == urdf::Joint::PRISMATIC;
    info.limited = joint->type != urdf::Joint::CONTINUOUS;
    if (joint->limits) {
      info.lower = joint->limits->lower;
      info.upper = joint->limits->upper;
    }
    movable.push_back(info);
  }
  check_joint_locks(options.locked_joints, movable);
  Writer w(options, &out);
  auto moves = [&](const urdf::Joint& j) { return w.moves(&j); };
  for (const auto& name : options.drop_links) {
    const auto link = model->getLink(name);
    if (!link) throw InputError("URDF has no link named '" + name + "' to drop");
    if (link == model->getRoot()) throw InputError("cannot drop the root link '" + name + "'");
    w.dropped_.insert(name);
  }
  // movable links need mass: MuJoCo rejects massless moving bodies, and the metrics would be wrong
  std::set<std::string> gone;
  for (const auto& name : options.drop_links) collect_subtree(*model->getLink(name), &gone);
  for (const auto& [name, link] : model->links_) {
    if (gone.count(name)) continue;
    const auto& pj = link->parent_joint;
    if (pj && moves(*pj) && !link->inertial) {
      bool child_mass = false;  // a massless link moved by a joint is fine if welded children carry mass
      std::vector<urdf::LinkSharedPtr> stack = link->child_links;
      while (!stack.empty()) {
        auto l = stack.back();
        stack.pop_back();
        if (gone.count(l->name) || moves(*l->parent_joint)) continue;
        if (l->inertial) child_mass = true;
        stack.insert(stack.end(), l->child_links.begin(), l->child_links.end());
      }
      if (!child_mass) {
        throw InputError("URDF link '" + name + "' is moved by a joint but has no mass (no <inertial>, on it or on "
                         "the links welded to it)");
      }
    }
  }
  for (const JointLock& l : options.locked_joints)
    if (gone.count(model->getJoint(l.joint)->child_link_name))
      throw InputError("URDF: locked joint '" + l.joint + "' is in a dropped subtree");
  // joints the file couples (<mimic>) move independently in the metrics: name them
  std::string mimics;
  for (const auto& [name, joint] : model->joints_) {
    if (!joint->mimic || !moves(*joint) || gone.count(joint->child_link_name)) continue;
    mimics += (mimics.empty() ? "" : "; ") + name + " mimics " + joint->mimic->joint_name + " (" +
              significant(joint->mimic->multiplier, 10) + " x + " + significant(joint->mimic->offset, 10) + ")";
  }
  if (!mimics.empty())
    out.warnings.push_back("URDF: joints coupled by <mimic> move independently in the metrics: " + mimics +
                           "; lock them to hold them rigid (--lock JOINT=VALUE,...; Python lock={...})");
  out.form = options.form;
  // recursive walks: check_tree bounds their depth by kMaxChainDepth
  w.walk(*model->getRoot(), -1, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity());
  for (int r : w.roots_) out.bodies.push_back(w.body(r));
  out.worldbody_xml = write_mjcf(out.bodies, 2);
  return out;
}

MjcfElement robot_compiler_element() {
  // inertiafromgeom false: geoms are envelopes for contact and rendering, inertia comes from
  // the URDF alone; fusestatic false keeps every link a body (POIs may name any link)
  return MjcfElement{"compiler",
                     {{"angle", "radian"}, {"inertiafromgeom", "false"}, {"fusestatic", "false"}, {"boundmass", "0"}, {"boundinertia", "0"}},
                     {}};
}

std::string robot_compiler_xml() { return write_mjcf(robot_compiler_element(), 1); }

std::string standalone_mjcf(const RobotMjcf& robot, double timestep_s) {
  std::ostringstream s;
  s << "<mujoco model=\"" << xml_escape(robot.robot_name) << "\">\n"
    << robot_compiler_xml() << "  <option timestep=\"" << exact_number(timestep_s) << "\"/>\n"
    << "  <worldbody>\n"
    << robot.worldbody_xml << "  </worldbody>\n</mujoco>\n";
  return s.str();
}

}  // namespace mrms
