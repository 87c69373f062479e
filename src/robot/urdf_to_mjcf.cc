#include "src/robot/urdf_to_mjcf.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <set>
#include <sstream>
#include <urdf_parser/urdf_parser.h>

#include "src/common/errors.h"
#include "src/common/xml_escape.h"
#include "src/metrics/symmetric_eigen3.h"

namespace mrms {
namespace {

std::string num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string vec3(double x, double y, double z) { return num(x) + " " + num(y) + " " + num(z); }

// MJCF quat is (w x y z); urdfdom stores (x y z w)
std::string quat(const urdf::Rotation& r) { return num(r.w) + " " + num(r.x) + " " + num(r.y) + " " + num(r.z); }

std::string pose_attrs(const urdf::Pose& p) {
  return "pos=\"" + vec3(p.position.x, p.position.y, p.position.z) + "\" quat=\"" + quat(p.rotation) + "\"";
}


// Mass properties of one link, in the frame H of the body that carries it.
struct MassPart {
  double mass{0.0};
  Eigen::Vector3d com_H{Eigen::Vector3d::Zero()};
  Eigen::Matrix3d inertia_H{Eigen::Matrix3d::Zero()};  // about the link's own com, axes of H
};

// One MJCF body: a link (scene form) or a moving link with the links welded to it
// (dynamics form).
struct BodyNode {
  std::string name;
  const urdf::Joint* joint{nullptr};  // the joint that moves it; null for the root (scene form)
  Eigen::Vector3d pos{Eigen::Vector3d::Zero()};                  // pose in the parent body
  Eigen::Quaterniond quat{Eigen::Quaterniond::Identity()};
  std::vector<MassPart> parts;
  const urdf::Link* geom_link{nullptr};  // scene form: the link whose geoms it carries
  std::vector<int> children;
};

class Writer {
 public:
  Writer(const MjcfOptions& options, RobotMjcf* out) : opt_(options), out_(out) {}

  // Walks the link tree; `host` is the node carrying `link` (-1: the world) and (p, q) the
  // pose of the link frame in the host's frame.
  void walk(const urdf::Link& link, int host, const Eigen::Vector3d& p, const Eigen::Quaterniond& q) {
    const bool scene = opt_.form == MjcfForm::kScene;
    const urdf::Joint* pj = link.parent_joint.get();
    const bool moving = pj && pj->type != urdf::Joint::FIXED;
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
        if (scene) {  // the URDF joint origin as written
          const urdf::Pose& o = pj->parent_to_joint_origin_transform;
          n.pos = Eigen::Vector3d(o.position.x, o.position.y, o.position.z);
          n.quat = Eigen::Quaterniond(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z);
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
    if (link.inertial && link.inertial->mass > 0.0) {
      const urdf::Inertial& in = *link.inertial;
      out_->total_mass_kg += in.mass;
      if (node >= 0) nodes_[static_cast<size_t>(node)].parts.push_back(mass_part(in, p_HL, q_HL, node != host));
    }
    for (const auto& child : link.child_links) {
      if (dropped_.count(child->name)) continue;
      // pose of the child's joint frame in this node's frame
      const urdf::Pose& o = child->parent_joint->parent_to_joint_origin_transform;
      const Eigen::Quaterniond q_o(o.rotation.w, o.rotation.x, o.rotation.y, o.rotation.z);
      const Eigen::Vector3d p_o(o.position.x, o.position.y, o.position.z);
      walk(*child, node, p_HL + q_HL * p_o, q_HL * q_o);
    }
  }

  void write(int node, int depth) {
    const BodyNode& n = nodes_[static_cast<size_t>(node)];
    const std::string ind(2 * depth, ' ');
    s_ << ind << "<body name=\"" << xml_escape(n.name) << "\"";
    if (n.joint) {
      s_ << " pos=\"" << vec3(n.pos.x(), n.pos.y(), n.pos.z()) << "\" quat=\"" << num(n.quat.w()) << " "
         << num(n.quat.x()) << " " << num(n.quat.y()) << " " << num(n.quat.z()) << "\"";
    }
    s_ << ">\n";
    if (n.joint) joint(*n.joint, ind + "  ");
    if (!n.parts.empty()) inertial(n.parts, ind + "  ");
    if (n.geom_link) geoms(*n.geom_link, ind + "  ");
    for (int c : n.children) write(c, depth + 1);
    s_ << ind << "</body>\n";
  }

  std::set<std::string> dropped_;
  std::vector<int> roots_;
  std::ostringstream s_;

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
    part.mass = in.mass;
    if (own_frame) {
      part.com_H = Eigen::Vector3d(c.x, c.y, c.z);
      part.inertia_H = R_LI * I * R_LI.transpose();
    } else {
      const Eigen::Matrix3d R_HI = q_HL.toRotationMatrix() * R_LI;
      part.com_H = p_HL + q_HL * Eigen::Vector3d(c.x, c.y, c.z);
      part.inertia_H = R_HI * I * R_HI.transpose();
    }
    return part;
  }

  void joint(const urdf::Joint& j, const std::string& ind) {
    if (j.type == urdf::Joint::FIXED) return;
    if (j.type == urdf::Joint::FLOATING || j.type == urdf::Joint::PLANAR || j.type == urdf::Joint::UNKNOWN) {
      throw InputError("URDF joint '" + j.name +
                       "': floating, planar and unknown joints are not supported; expected revolute, "
                       "continuous, prismatic or fixed");
    }
    JointInfo info;
    info.name = opt_.name_prefix + j.name;
    info.prismatic = j.type == urdf::Joint::PRISMATIC;
    info.limited = j.type != urdf::Joint::CONTINUOUS && j.limits && j.limits->upper > j.limits->lower;
    if (j.limits) {
      info.lower = j.limits->lower;
      info.upper = j.limits->upper;
      info.velocity_limit = j.limits->velocity;
      info.effort_limit = j.limits->effort;
    }
    const double n = std::sqrt(j.axis.x * j.axis.x + j.axis.y * j.axis.y + j.axis.z * j.axis.z);
    if (!(n > 0.0)) throw InputError("URDF joint '" + j.name + "': axis must be non-zero");
    s_ << ind << "<joint name=\"" << xml_escape(info.name) << "\" type=\"" << (info.prismatic ? "slide" : "hinge")
       << "\" axis=\"" << vec3(j.axis.x / n, j.axis.y / n, j.axis.z / n) << "\"";
    if (info.limited) {
      s_ << " limited=\"true\" range=\"" << num(info.lower) << " " << num(info.upper) << "\"";
    } else {
      s_ << " limited=\"false\"";
    }
    s_ << " armature=\"" << num(opt_.armature) << "\" damping=\"0\" frictionloss=\"0\"/>\n";
    out_->joints.push_back(info);
  }

  void inertial(const std::vector<MassPart>& parts, const std::string& ind) {
    // combined mass, centre of mass and inertia about it (parallel-axis theorem); one part
    // is taken as it is
    double mass = 0.0;
    Eigen::Vector3d com = Eigen::Vector3d::Zero();
    for (const MassPart& p : parts) {
      mass += p.mass;
      com += p.mass * p.com_H;
    }
    com = parts.size() == 1 ? parts[0].com_H : Eigen::Vector3d(com / mass);
    Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
    for (const MassPart& p : parts) {
      I += p.inertia_H;
      if (parts.size() > 1) {
        const Eigen::Vector3d d = p.com_H - com;
        I += p.mass * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
      }
    }
    // Principal moments and axes are computed here (symmetric_eigen3.h) and handed to
    // MuJoCo as diaginertia + quat: MuJoCo's own decomposition of fullinertia stops at
    // 1e-12 and leaves the axes of nearly equal moments (Panda link 1: 0.7034 vs 0.7071
    // kg m^2) ~1e-6 rad off, which moves M(q) by ~3e-8.
    Eigen::Vector3d moments;
    Eigen::Matrix3d V;
    symmetric_eigen_3x3(0.5 * (I + I.transpose()), &moments, &V);
    if (V.determinant() < 0.0) V.col(2) = -V.col(2);  // a rotation, not a reflection
    const Eigen::Quaterniond q_axes(V);
    s_ << ind << "<inertial pos=\"" << vec3(com.x(), com.y(), com.z()) << "\" quat=\"" << num(q_axes.w()) << " "
       << num(q_axes.x()) << " " << num(q_axes.y()) << " " << num(q_axes.z()) << "\" mass=\"" << num(mass)
       << "\" diaginertia=\"" << vec3(moments[0], moments[1], moments[2]) << "\"/>\n";
  }

  void geoms(const urdf::Link& link, const std::string& ind) {
    int k = 0;
    auto emit = [&](const urdf::GeometrySharedPtr& g, const urdf::Pose& origin) {
      if (!g) return;
      std::string type, size;
      switch (g->type) {
        case urdf::Geometry::SPHERE: {
          type = "sphere";
          size = num(static_cast<const urdf::Sphere&>(*g).radius);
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
          size = num(c.radius) + " " + num(0.5 * c.length);
          break;
        }
        default:
          out_->warnings.push_back("link '" + link.name + "': mesh geometry skipped (primitives only)");
          return;
      }
      s_ << ind << "<geom name=\"" << xml_escape(opt_.name_prefix + link.name + "_geom" + std::to_string(k++))
         << "\" type=\"" << type << "\" size=\"" << size << "\" " << pose_attrs(origin) << " contype=\""
         << opt_.contype << "\" conaffinity=\"" << opt_.conaffinity << "\" group=\"1\" rgba=\"" << colour(link)
         << "\"/>\n";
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
};

void collect_subtree(const urdf::Link& link, std::set<std::string>* names) {
  names->insert(link.name);
  for (const auto& c : link.child_links) collect_subtree(*c, names);
}

}  // namespace

RobotMjcf urdf_to_mjcf(const std::string& urdf_text, const MjcfOptions& options) {
  if (!(options.armature >= 0.0) || !std::isfinite(options.armature)) {
    throw InputError("armature must be finite and >= 0, got " + num(options.armature));
  }
  // urdfdom prints its parse errors through console_bridge; we report our own message
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(urdf_text);
  if (!model || !model->getRoot()) {
    throw InputError("not a valid URDF robot description (urdfdom could not parse it)");
  }
  RobotMjcf out;
  out.robot_name = model->getName();
  Writer w(options, &out);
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
    if (pj && pj->type != urdf::Joint::FIXED && (!link->inertial || !(link->inertial->mass > 0.0))) {
      bool child_mass = false;  // a massless link moved by a joint is fine if welded children carry mass
      std::vector<urdf::LinkSharedPtr> stack = link->child_links;
      while (!stack.empty()) {
        auto l = stack.back();
        stack.pop_back();
        if (gone.count(l->name) || l->parent_joint->type != urdf::Joint::FIXED) continue;
        if (l->inertial && l->inertial->mass > 0.0) child_mass = true;
        stack.insert(stack.end(), l->child_links.begin(), l->child_links.end());
      }
      if (!child_mass) throw InputError("URDF link '" + name + "' is moved by a joint but has no mass");
    }
  }
  out.form = options.form;
  w.walk(*model->getRoot(), -1, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity());
  for (int r : w.roots_) w.write(r, 2);
  out.worldbody_xml = w.s_.str();
  return out;
}

std::string robot_compiler_xml() {
  // inertiafromgeom false: geoms are envelopes for contact and rendering, inertia comes from
  // the URDF alone; fusestatic false keeps every link a body (POIs may name any link)
  return "  <compiler angle=\"radian\" inertiafromgeom=\"false\" fusestatic=\"false\" boundmass=\"0\" "
         "boundinertia=\"0\"/>\n";
}

std::string standalone_mjcf(const RobotMjcf& robot, double timestep_s) {
  std::ostringstream s;
  s << "<mujoco model=\"" << xml_escape(robot.robot_name) << "\">\n"
    << robot_compiler_xml() << "  <option timestep=\"" << num(timestep_s) << "\"/>\n"
    << "  <worldbody>\n"
    << robot.worldbody_xml << "  </worldbody>\n</mujoco>\n";
  return s.str();
}

}  // namespace mrms
