#include "src/robot/mjcf_robot.h"

#include <tinyxml2.h>

#include <charconv>
#include <cmath>
#include <locale>
#include <map>
#include <cstdio>
#include <set>
#include <sstream>
#include <vector>

#include "src/common/errors.h"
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

std::string num(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.17g", x);
  return b;
}
template <class T>
std::string nums(const T* x, int n) {
  std::string s;
  for (int i = 0; i < n; ++i) {
    if (i) s += ' ';
    s += num(static_cast<double>(x[i]));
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

// Removes file and asset references below e; geoms that need an asset (mesh, height field)
// are deleted in the world body and keep no asset attribute in defaults.
void strip_assets(tinyxml2::XMLElement* e, bool in_default, std::vector<std::string>* warnings, int* dropped_geoms) {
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
        e->DeleteChild(c);
        ++*dropped_geoms;
        c = next;
        continue;
      }
    }
    for (const char* attr : {"material", "mesh", "hfield", "texture", "file"}) c->DeleteAttribute(attr);
    strip_assets(c, child_default, warnings, dropped_geoms);
    c = next;
  }
}

// The compiled model reduced to the arm: checks and names
struct Compiled {
  MjModelPtr m;
  std::vector<bool> dropped;  // per body
  std::vector<int> depth;
};

std::string body_name(const mjModel* m, int b) {
  const char* n = mj_id2name(m, mjOBJ_BODY, b);
  return n ? n : "";
}
std::string joint_name(const mjModel* m, int j) {
  const char* n = mj_id2name(m, mjOBJ_JOINT, j);
  return n ? n : "";
}

void check_model(const mjModel* m) {
  if (m->nbody - 1 > kMaxMjcfBodies)
    throw InputError("MJCF: " + std::to_string(m->nbody - 1) + " bodies; expected at most " + std::to_string(kMaxMjcfBodies));
  if (m->njnt == 0) throw InputError("MJCF: no joint; expected an arm with hinge or slide joints");
  for (int b = 1; b < m->nbody; ++b) {
    const std::string n = body_name(m, b);
    const std::string what = "MJCF body " + (n.empty() ? "#" + std::to_string(b) : "'" + n + "'");
    if (n.empty()) throw InputError(what + " has no name; expected every body named (points and flanges name bodies)");
    check_utf8(n, what + " name");
    const Eigen::Map<const Eigen::Vector3d> p(m->body_pos + 3 * b);
    if (!p.allFinite() || p.norm() > kMaxLength_m)
      throw InputError(what + ": pos is not within " + msg_num(kMaxLength_m) + " m of its parent");
    const double mass = m->body_mass[b];
    if (!std::isfinite(mass) || mass < 0.0 || mass > kMaxLinkMass_kg)
      throw InputError(what + ": mass " + msg_num(mass) + " kg; expected a finite value in [0, " + msg_num(kMaxLinkMass_kg) + "]");
    for (int k = 0; k < 3; ++k)
      if (!std::isfinite(m->body_inertia[3 * b + k]) || m->body_inertia[3 * b + k] < 0.0)
        throw InputError(what + ": inertia is not finite and non-negative");
    if (!Eigen::Map<const Eigen::Vector3d>(m->body_ipos + 3 * b).allFinite() ||
        Eigen::Map<const Eigen::Vector3d>(m->body_ipos + 3 * b).norm() > kMaxLength_m)
      throw InputError(what + ": centre of mass is not within " + msg_num(kMaxLength_m) + " m of the body");
  }
  for (int j = 0; j < m->njnt; ++j) {
    const std::string n = joint_name(m, j);
    const std::string what = "MJCF joint " + (n.empty() ? "#" + std::to_string(j) : "'" + n + "'") + " (body '" +
                             body_name(m, m->jnt_bodyid[j]) + "')";
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE)
      throw InputError(what + ": a free or ball joint; expected hinge or slide joints only (a fixed-base arm)");
    if (n.empty()) throw InputError(what + " has no name; expected every joint named (trajectories name joints)");
    check_utf8(n, what + " name");
    if (m->jnt_limited[j] && !(m->jnt_range[2 * j] < m->jnt_range[2 * j + 1]))
      throw InputError(what + ": range " + msg_num(m->jnt_range[2 * j]) + " " + msg_num(m->jnt_range[2 * j + 1]) +
                       "; expected lower < upper");
    for (int k = 0; k < 2; ++k)
      if (!std::isfinite(m->jnt_range[2 * j + k])) throw InputError(what + ": range is not finite");
    if (!std::isfinite(m->dof_armature[m->jnt_dofadr[j]]) || m->dof_armature[m->jnt_dofadr[j]] > kMaxArmature)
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

class Writer {
 public:
  Writer(const mjModel* m, const std::vector<bool>& dropped, const MjcfOptions& o, const std::map<std::string, double>& effort)
      : m_(m), dropped_(dropped), o_(o), effort_(effort) {}

  void body(int b, int indent, RobotMjcf* out) {
    const mjModel* m = m_;
    const std::string ind(2 * indent, ' ');
    const std::string name = body_name(m, b);
    s_ << ind << "<body name=\"" << xml_escape(name) << "\" pos=\"" << nums(m->body_pos + 3 * b, 3) << "\" quat=\""
       << nums(m->body_quat + 4 * b, 4) << "\">\n";
    if (m->body_mass[b] > 0.0) {
      s_ << ind << "  <inertial pos=\"" << nums(m->body_ipos + 3 * b, 3) << "\" quat=\"" << nums(m->body_iquat + 4 * b, 4)
         << "\" mass=\"" << num(m->body_mass[b]) << "\" diaginertia=\"" << nums(m->body_inertia + 3 * b, 3) << "\"/>\n";
    }
    for (int j = m->body_jntadr[b]; j >= 0 && j < m->body_jntadr[b] + m->body_jntnum[b]; ++j) {
      JointInfo info;
      info.name = joint_name(m, j);
      info.prismatic = m->jnt_type[j] == mjJNT_SLIDE;
      info.limited = m->jnt_limited[j] != 0;
      info.lower = m->jnt_range[2 * j];
      info.upper = m->jnt_range[2 * j + 1];
      if (const auto it = effort_.find(info.name); it != effort_.end()) info.effort_limit = it->second;
      out->joints.push_back(info);
      s_ << ind << "  <joint name=\"" << xml_escape(info.name) << "\" type=\"" << (info.prismatic ? "slide" : "hinge")
         << "\" pos=\"" << nums(m->jnt_pos + 3 * j, 3) << "\" axis=\"" << nums(m->jnt_axis + 3 * j, 3) << "\" limited=\""
         << (info.limited ? "true" : "false") << "\"";
      if (info.limited) s_ << " range=\"" << num(info.lower) << " " << num(info.upper) << "\"";
      s_ << " armature=\"" << num(m->dof_armature[m->jnt_dofadr[j]] + o_.armature) << "\" damping=\"0\"/>\n";
    }
    if (o_.form == MjcfForm::kScene) {
      for (int g = m->body_geomadr[b]; g >= 0 && g < m->body_geomadr[b] + m->body_geomnum[b]; ++g) {
        const int t = m->geom_type[g];
        const char* type = t == mjGEOM_SPHERE ? "sphere" : t == mjGEOM_CAPSULE ? "capsule" : t == mjGEOM_ELLIPSOID ? "ellipsoid"
                           : t == mjGEOM_CYLINDER ? "cylinder" : t == mjGEOM_BOX ? "box" : nullptr;
        if (!type) continue;  // planes belong to the world, meshes were dropped
        s_ << ind << "  <geom type=\"" << type << "\" size=\"" << nums(m->geom_size + 3 * g, 3) << "\" pos=\""
           << nums(m->geom_pos + 3 * g, 3) << "\" quat=\"" << nums(m->geom_quat + 4 * g, 4) << "\" contype=\"" << o_.contype
           << "\" conaffinity=\"" << o_.conaffinity << "\" rgba=\"" << nums(m->geom_rgba + 4 * g, 4) << "\"/>\n";
      }
    }
    out->body_names.push_back(name);
    LinkFrame f;
    f.link = f.body = name;
    out->links.push_back(f);
    out->total_mass_kg += m->body_mass[b];
    for (int c = b + 1; c < m->nbody; ++c)
      if (m->body_parentid[c] == b && !dropped_[c]) body(c, indent + 1, out);
    s_ << ind << "</body>\n";
  }
  std::string text() const { return s_.str(); }

 private:
  const mjModel* m_;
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
  strip_assets(root, false, &out.warnings, &dropped_geoms);
  if (dropped_geoms > 0)
    out.warnings.push_back("MJCF: " + std::to_string(dropped_geoms) + " mesh/height-field geoms dropped (no files are read)");
  // every body stays a body (points may name any), whatever the file's compiler says
  tinyxml2::XMLElement* compiler = root->FirstChildElement("compiler");
  if (!compiler) compiler = root->InsertNewChildElement("compiler");
  compiler->SetAttribute("fusestatic", "false");
  for (const char* attr : {"meshdir", "texturedir", "assetdir"}) compiler->DeleteAttribute(attr);
  tinyxml2::XMLPrinter printer;
  doc.Print(&printer);
  MjModelPtr model;
  try {
    model = load_model_from_xml(printer.CStr());
  } catch (const InputError& err) {
    throw InputError(std::string("MJCF (assets, meshes and actuators removed): ") + err.what());
  }
  const mjModel* m = model.get();
  check_model(m);
  // depth and dropped subtrees
  std::vector<bool> dropped(m->nbody, false);
  std::vector<int> depth(m->nbody, 0);
  for (int b = 1; b < m->nbody; ++b) {
    depth[b] = depth[m->body_parentid[b]] + 1;
    if (depth[b] > kMaxChainDepth)
      throw InputError("MJCF body '" + body_name(m, b) + "' is " + std::to_string(depth[b]) + " bodies deep; expected at most " +
                       std::to_string(kMaxChainDepth));
  }
  for (const std::string& d : options.drop_links) {
    const int b = mj_name2id(m, mjOBJ_BODY, d.c_str());
    if (b <= 0) throw InputError("MJCF: no body named '" + d + "' to drop");
    dropped[b] = true;
  }
  for (int b = 1; b < m->nbody; ++b)
    if (dropped[m->body_parentid[b]]) dropped[b] = true;  // parents come first in MuJoCo's order
  Writer w(m, dropped, options, effort);
  for (int b = 1; b < m->nbody; ++b)
    if (m->body_parentid[b] == 0 && !dropped[b]) w.body(b, 2, &out);
  out.worldbody_xml = w.text();
  return out;
}

std::string export_robot_mjcf(const RobotMjcf& robot) {
  std::string doc = standalone_mjcf(robot);
  std::string motors;
  for (const JointInfo& j : robot.joints)
    if (j.effort_limit > 0.0)
      motors += "    <motor joint=\"" + xml_escape(j.name) + "\" forcelimited=\"true\" forcerange=\"" + num(-j.effort_limit) + " " +
                num(j.effort_limit) + "\"/>\n";
  if (motors.empty()) return doc;
  const auto end = doc.rfind("</mujoco>");
  MRMS_CHECK(end != std::string::npos, "standalone_mjcf ends with </mujoco>");
  return doc.substr(0, end) + "  <actuator>\n" + motors + "  </actuator>\n</mujoco>\n";
}

}  // namespace mrms
