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

class Writer {
 public:
  Writer(const MjcfOptions& options, RobotMjcf* out) : opt_(options), out_(out) {}

  void link(const urdf::Link& l, const urdf::Joint* parent_joint, int depth) {
    const urdf::Link& link = l;
    const std::string ind(2 * depth, ' ');
    const std::string name = opt_.name_prefix + link.name;
    out_->body_names.push_back(name);
    s_ << ind << "<body name=\"" << xml_escape(name) << "\"";
    if (parent_joint) s_ << " " << pose_attrs(parent_joint->parent_to_joint_origin_transform);
    s_ << ">\n";
    if (parent_joint) joint(*parent_joint, ind + "  ");
    if (link.inertial) inertial(*link.inertial, ind + "  ");
    geoms(link, ind + "  ");
    for (const auto& child : link.child_links) {
      if (dropped_.count(child->name)) continue;
      this->link(*child, child->parent_joint.get(), depth + 1);
    }
    s_ << ind << "</body>\n";
  }

  std::set<std::string> dropped_;
  std::ostringstream s_;

 private:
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

  void inertial(const urdf::Inertial& in, const std::string& ind) {
    // URDF gives the tensor in the inertial frame (origin rpy). Principal moments and axes
    // are computed here (symmetric_eigen3.h) and handed to MuJoCo as diaginertia + quat:
    // MuJoCo's own decomposition of fullinertia stops at 1e-12 and leaves the axes of
    // nearly equal moments (Panda link 1: 0.7034 vs 0.7071 kg m^2) ~1e-6 rad off, which
    // moves M(q) by ~3e-8.
    Eigen::Matrix3d I;
    I << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
    const auto& r = in.origin.rotation;
    const Eigen::Matrix3d R = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
    Eigen::Vector3d moments;
    Eigen::Matrix3d V;
    symmetric_eigen_3x3(R * I * R.transpose(), &moments, &V);
    if (V.determinant() < 0.0) V.col(2) = -V.col(2);  // a rotation, not a reflection
    const Eigen::Quaterniond q_axes(V);
    const auto& p = in.origin.position;
    s_ << ind << "<inertial pos=\"" << vec3(p.x, p.y, p.z) << "\" quat=\"" << num(q_axes.w()) << " " << num(q_axes.x())
       << " " << num(q_axes.y()) << " " << num(q_axes.z()) << "\" mass=\"" << num(in.mass) << "\" diaginertia=\""
       << vec3(moments[0], moments[1], moments[2]) << "\"/>\n";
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
  w.link(*model->getRoot(), nullptr, 2);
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
