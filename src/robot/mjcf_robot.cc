#include "src/robot/mjcf_robot.h"

#include <tinyxml2.h>

#include <charconv>
#include <cmath>
#include <locale>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include "src/common/errors.h"
#include "src/common/number_format.h"
#include "src/common/utf8.h"
#include "src/common/xml_escape.h"
#include "src/robot/mujoco_adapter.h"

namespace mrms {
namespace {

// Bodies an MJCF robot may have: serial arms have ~10, a two-arm scene a few dozen; the
// bound keeps a hostile file from compiling a huge model (MuJoCo's compile is ~linear).
constexpr int kMaxMjcfBodies = 1000;
// Largest effort limit read from an actuator [Nm] or [N]: above the largest industrial
// drives' ~1e5 Nm; beyond it a value is a unit error.
constexpr double kMaxEffortLimit = 1e7;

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
std::string msg_num(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// The top-level sections that describe the arm; everything else is dropped
const std::set<std::string> kKept = {"compiler", "default", "worldbody"};
// dropped sections worth a warning (they change what the file means beyond the arm's
// kinematics and inertia, or name files)
const std::set<std::string> kWarned = {"asset", "actuator", "sensor", "tendon", "equality", "contact", "keyframe"};

// Whether MuJoCo derives body b's mass and inertia from its geoms: always with
// inertiafromgeom="true", and with the default "auto" when the body has no <inertial>.
bool inertia_from_geoms(const tinyxml2::XMLElement& body, const std::string& inertiafromgeom) {
  if (inertiafromgeom == "true") return true;
  if (inertiafromgeom == "false") return false;
  return body.FirstChildElement("inertial") == nullptr;
}

// Removes file and asset references below e; geoms that need an asset (mesh, height field)
// are deleted in the world body and keep no asset attribute in defaults. A dropped geom that
// carries mass (its body's inertia comes from its geoms) is refused: dropping it would make
// the link lighter than the file says, and the reflected mass smaller than it is.
void strip_assets(tinyxml2::XMLElement* e, bool in_default, const std::string& inertiafromgeom,
                  std::vector<std::string>* warnings, int* dropped_geoms) {
  for (tinyxml2::XMLElement* c = e->FirstChildElement(); c;) {
    tinyxml2::XMLElement* next = c->NextSiblingElement();
    const std::string name = c->Name();
    if (name == "include") throw InputError("MJCF: <include> at line " + std::to_string(c->GetLineNum()) +
                                            " is not accepted (a robot file is read alone, no other files)");
    const bool child_default = in_default || name == "default";
    if (name == "geom") {
      const char* type = c->Attribute("type");
      const bool asset_type = type && (std::string(type) == "mesh" || std::string(type) == "hfield" || std::string(type) == "sdf");
      if (!in_default && (c->Attribute("mesh") || c->Attribute("hfield") || asset_type)) {
        if (std::string(e->Name()) == "body" && inertia_from_geoms(*e, inertiafromgeom))
          throw InputError("MJCF body '" + std::string(e->Attribute("name") ? e->Attribute("name") : "") + "' (line " +
                           std::to_string(c->GetLineNum()) +
                           "): its mass and inertia come from a mesh or height-field geom, which is not read (no "
                           "files are read); expected an <inertial> element in the body (and inertiafromgeom not "
                           "\"true\")");
        e->DeleteChild(c);
        ++*dropped_geoms;
        c = next;
        continue;
      }
    }
    for (const char* attr : {"material", "mesh", "hfield", "texture", "file"}) c->DeleteAttribute(attr);
    strip_assets(c, child_default, inertiafromgeom, warnings, dropped_geoms);
    c = next;
  }
}

// The compiled tree (mujoco_adapter.h: MuJoCo's values as plain data) checked as an arm
std::string body_label(const CompiledBody& body, int b) {
  return "MJCF body " + (body.name.empty() ? "#" + std::to_string(b) : "'" + body.name + "'");
}

void check_model(const CompiledTree& t) {
  const int nbody = static_cast<int>(t.bodies.size());
  if (nbody - 1 > kMaxMjcfBodies)
    throw InputError("MJCF: " + std::to_string(nbody - 1) + " bodies; expected at most " + std::to_string(kMaxMjcfBodies));
  if (t.joints.empty()) throw InputError("MJCF: no joint; expected an arm with hinge or slide joints");
  for (int b = 1; b < nbody; ++b) {
    const CompiledBody& body = t.bodies[b];
    const std::string what = body_label(body, b);
    if (body.name.empty()) throw InputError(what + " has no name; expected every body named (points and flanges name bodies)");
    check_utf8(body.name, what + " name");
    const Eigen::Map<const Eigen::Vector3d> p(body.pos.data());
    if (!p.allFinite() || p.norm() > kMaxLength_m)
      throw InputError(what + ": pos is not within " + msg_num(kMaxLength_m) + " m of its parent");
    const double mass = body.mass;
    if (!std::isfinite(mass) || mass < 0.0 || mass > kMaxLinkMass_kg)
      throw InputError(what + ": mass " + msg_num(mass) + " kg; expected a finite value in [0, " + msg_num(kMaxLinkMass_kg) + "]");
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(body.inertia[k]) || body.inertia[k] < 0.0)
        throw InputError(what + ": inertia is not finite and non-negative");
    const Eigen::Map<const Eigen::Vector3d> ipos(body.ipos.data());
    if (!ipos.allFinite() || ipos.norm() > kMaxLength_m)
      throw InputError(what + ": centre of mass is not within " + msg_num(kMaxLength_m) + " m of the body");
  }
  for (std::size_t j = 0; j < t.joints.size(); ++j) {
    const CompiledJoint& joint = t.joints[j];
    const std::string what = "MJCF joint " + (joint.name.empty() ? "#" + std::to_string(j) : "'" + joint.name + "'") +
                             " (body '" + t.bodies[joint.body].name + "')";
    if (joint.type == CompiledJoint::Type::kOther)
      throw InputError(what + ": a free or ball joint; expected hinge or slide joints only (a fixed-base arm)");
    if (joint.name.empty()) throw InputError(what + " has no name; expected every joint named (trajectories name joints)");
    check_utf8(joint.name, what + " name");
    if (joint.limited && !(joint.range[0] < joint.range[1]))
      throw InputError(what + ": range " + msg_num(joint.range[0]) + " " + msg_num(joint.range[1]) + "; expected lower < upper");
    for (int k = 0; k < 2; ++k)
      if (!std::isfinite(joint.range[k])) throw InputError(what + ": range is not finite");
    if (!std::isfinite(joint.armature) || joint.armature > kMaxArmature)
      throw InputError(what + ": armature is not finite in [0, " + msg_num(kMaxArmature) + "]");
  }
}

// Effort limits by joint name from the actuators of the original text: force-limited motor
// and general actuators acting on a joint (others transmit through tendons or sites)
std::map<std::string, double> actuator_effort_limits(const tinyxml2::XMLElement* root) {
  std::map<std::string, double> out;
  auto numbers = [](const char* text, const std::string& what) {
    std::vector<double> v;
    std::istringstream in(text ? text : "");
    in.imbue(std::locale::classic());
    for (std::string t; in >> t;) {
      double x = 0.0;
      const auto r = std::from_chars(t.data(), t.data() + t.size(), x);
      if (r.ec != std::errc() || r.ptr != t.data() + t.size() || !std::isfinite(x))
        throw InputError("MJCF " + what + ": expected numbers, got '" + t + "'");
      v.push_back(x);
    }
    return v;
  };
  for (const tinyxml2::XMLElement* a = root->FirstChildElement("actuator"); a; a = a->NextSiblingElement("actuator")) {
    for (const tinyxml2::XMLElement* e = a->FirstChildElement(); e; e = e->NextSiblingElement()) {
      const std::string kind = e->Name();
      const char* joint = e->Attribute("joint");
      const char* limited = e->Attribute("forcelimited");
      if ((kind != "motor" && kind != "general") || !joint || !limited || std::string(limited) != "true") continue;
      const std::string what = "actuator on joint '" + std::string(joint) + "' (line " + std::to_string(e->GetLineNum()) + ")";
      const auto range = numbers(e->Attribute("forcerange"), what + " forcerange");
      const auto gear = numbers(e->Attribute("gear"), what + " gear");
      if (range.size() != 2) throw InputError("MJCF " + what + ": forcerange expects 2 numbers");
      const double g = gear.empty() ? 1.0 : std::abs(gear[0]);
      const double limit = g * std::max(std::abs(range[0]), std::abs(range[1]));
      if (!(limit <= kMaxEffortLimit)) throw InputError("MJCF " + what + ": effort limit above " + msg_num(kMaxEffortLimit));
      out[joint] = std::max(out[joint], limit);
    }
  }
  return out;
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

class Writer {
 public:
  Writer(const CompiledTree& t, const std::vector<bool>& dropped, const MjcfOptions& o,
         const std::map<std::string, double>& effort)
      : t_(t), dropped_(dropped), o_(o), effort_(effort) {}

  void body(int b, int indent, RobotMjcf* out) {
    const CompiledBody& body = t_.bodies[b];
    const std::string ind(2 * indent, ' ');
    s_ << ind << "<body name=\"" << xml_escape(body.name) << "\" pos=\"" << nums(body.pos) << "\" quat=\""
       << nums(body.quat) << "\">\n";
    if (body.mass > 0.0) {
      s_ << ind << "  <inertial pos=\"" << nums(body.ipos) << "\" quat=\"" << nums(body.iquat) << "\" mass=\""
         << exact_number(body.mass) << "\" diaginertia=\"" << nums(body.inertia) << "\"/>\n";
    }
    for (const int j : body.joints) {
      const CompiledJoint& joint = t_.joints[j];
      JointInfo info;
      info.name = joint.name;
      info.prismatic = joint.type == CompiledJoint::Type::kSlide;
      info.limited = joint.limited;
      info.lower = joint.range[0];
      info.upper = joint.range[1];
      if (const auto it = effort_.find(info.name); it != effort_.end()) info.effort_limit = it->second;
      out->joints.push_back(info);
      s_ << ind << "  <joint name=\"" << xml_escape(info.name) << "\" type=\"" << (info.prismatic ? "slide" : "hinge")
         << "\" pos=\"" << nums(joint.pos) << "\" axis=\"" << nums(joint.axis) << "\" limited=\""
         << (info.limited ? "true" : "false") << "\"";
      if (info.limited) s_ << " range=\"" << exact_number(info.lower) << " " << exact_number(info.upper) << "\"";
      s_ << " armature=\"" << exact_number(joint.armature + o_.armature) << "\" damping=\"0\"/>\n";
    }
    if (o_.form == MjcfForm::kScene) {
      for (const CompiledGeom& g : body.geoms) {
        const char* type = geom_type_name(g.type);
        if (!type) continue;
        s_ << ind << "  <geom type=\"" << type << "\" size=\"" << nums(g.size) << "\" pos=\"" << nums(g.pos)
           << "\" quat=\"" << nums(g.quat) << "\" contype=\"" << o_.contype << "\" conaffinity=\"" << o_.conaffinity
           << "\" rgba=\"" << nums(g.rgba) << "\"/>\n";
      }
    }
    out->body_names.push_back(body.name);
    LinkFrame f;
    f.link = f.body = body.name;
    out->links.push_back(f);
    out->total_mass_kg += body.mass;
    for (std::size_t c = b + 1; c < t_.bodies.size(); ++c)
      if (t_.bodies[c].parent == b && !dropped_[c]) this->body(static_cast<int>(c), indent + 1, out);
    s_ << ind << "</body>\n";
  }
  std::string text() const { return s_.str(); }

 private:
  const CompiledTree& t_;
  const std::vector<bool>& dropped_;
  const MjcfOptions& o_;
  const std::map<std::string, double>& effort_;
  std::ostringstream s_;
};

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
  if (!std::isfinite(options.armature) || options.armature < 0.0 || options.armature > kMaxArmature)
    throw InputError("armature: expected a value in [0, " + msg_num(kMaxArmature) + "], got " + msg_num(options.armature));
  tinyxml2::XMLDocument doc;
  const tinyxml2::XMLError e = doc.Parse(text.data(), text.size());
  if (e == tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED)
    throw InputError("MJCF: XML elements nested deeper than " + std::to_string(TINYXML2_MAX_ELEMENT_DEPTH) + " levels (line " +
                     std::to_string(doc.ErrorLineNum()) + ")");
  if (e != tinyxml2::XML_SUCCESS)
    throw InputError(std::string("MJCF: not well-formed XML (") + tinyxml2::XMLDocument::ErrorIDToName(e) + " at line " +
                     std::to_string(doc.ErrorLineNum()) + ")");
  tinyxml2::XMLElement* root = doc.RootElement();
  if (!root || std::string(root->Name()) != "mujoco") throw InputError("MJCF: expected the root element <mujoco>");
  RobotMjcf out;
  out.form = options.form;
  const std::map<std::string, double> effort = actuator_effort_limits(root);
  out.robot_name = root->Attribute("model") ? root->Attribute("model") : "mjcf_robot";
  check_utf8(out.robot_name, "MJCF model name");
  for (tinyxml2::XMLElement* c = root->FirstChildElement(); c;) {
    tinyxml2::XMLElement* next = c->NextSiblingElement();
    const std::string name = c->Name();
    if (name == "include") throw InputError("MJCF: <include> at line " + std::to_string(c->GetLineNum()) +
                                            " is not accepted (a robot file is read alone, no other files)");
    if (!kKept.count(name)) {
      if (kWarned.count(name)) out.warnings.push_back("MJCF: <" + name + "> dropped (the metrics use kinematics and inertia only)");
      root->DeleteChild(c);
    }
    c = next;
  }
  int dropped_geoms = 0;
  // MuJoCo takes any number of <compiler> elements, in order, each setting the attributes it
  // has: the last inertiafromgeom given is the one that counts
  const char* ifg = nullptr;
  for (const tinyxml2::XMLElement* c = root->FirstChildElement("compiler"); c; c = c->NextSiblingElement("compiler"))
    if (const char* a = c->Attribute("inertiafromgeom")) ifg = a;
  strip_assets(root, false, ifg ? ifg : "auto", &out.warnings, &dropped_geoms);
  if (dropped_geoms > 0)
    out.warnings.push_back("MJCF: " + std::to_string(dropped_geoms) + " mesh/height-field geoms dropped (no files are read)");
  // every body stays a body (points may name any), whatever any of the file's compilers says
  if (!root->FirstChildElement("compiler")) root->InsertNewChildElement("compiler");
  for (tinyxml2::XMLElement* c = root->FirstChildElement("compiler"); c; c = c->NextSiblingElement("compiler")) {
    c->SetAttribute("fusestatic", "false");
    for (const char* attr : {"meshdir", "texturedir", "assetdir"}) c->DeleteAttribute(attr);
  }
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  CompiledTree t;
  try {
    t = compile_tree(printer.CStr());
  } catch (const InputError& err) {
    throw InputError(std::string("MJCF (assets, meshes and actuators removed): ") + err.what());
  }
  check_model(t);
  const int nbody = static_cast<int>(t.bodies.size());
  // depth and dropped subtrees
  std::vector<bool> dropped(nbody, false);
  std::vector<int> depth(nbody, 0);
  for (int b = 1; b < nbody; ++b) {
    depth[b] = depth[t.bodies[b].parent] + 1;
    if (depth[b] > kMaxChainDepth)
      throw InputError("MJCF body '" + t.bodies[b].name + "' is " + std::to_string(depth[b]) +
                       " bodies deep; expected at most " + std::to_string(kMaxChainDepth));
  }
  for (const std::string& d : options.drop_links) {
    int b = 1;
    while (b < nbody && t.bodies[b].name != d) ++b;
    if (b == nbody) throw InputError("MJCF: no body named '" + d + "' to drop");
    dropped[b] = true;
  }
  for (int b = 1; b < nbody; ++b)
    if (dropped[t.bodies[b].parent]) dropped[b] = true;  // parents come first in MuJoCo's order
  Writer w(t, dropped, options, effort);
  for (int b = 1; b < nbody; ++b)
    if (t.bodies[b].parent == 0 && !dropped[b]) w.body(b, 2, &out);
  out.worldbody_xml = w.text();
  return out;
}

std::string export_robot_mjcf(const RobotMjcf& robot) {
  std::string doc = standalone_mjcf(robot);
  std::string motors;
  for (const JointInfo& j : robot.joints)
    if (j.effort_limit > 0.0)
      motors += "    <motor joint=\"" + xml_escape(j.name) + "\" forcelimited=\"true\" forcerange=\"" + exact_number(-j.effort_limit) + " " +
                exact_number(j.effort_limit) + "\"/>\n";
  if (motors.empty()) return doc;
  const auto end = doc.rfind("</mujoco>");
  MRMS_CHECK(end != std::string::npos, "standalone_mjcf ends with </mujoco>");
  return doc.substr(0, end) + "  <actuator>\n" + motors + "  </actuator>\n</mujoco>\n";
}

}  // namespace mrms
