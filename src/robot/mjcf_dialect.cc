#include "src/robot/mjcf_dialect.h"

#include <tinyxml2.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <functional>
#include <optional>
#include <set>
#include <utility>

#include "src/common/errors.h"
#include "src/common/number_format.h"
#include "src/metrics/mass_properties.h"
#include "src/metrics/symmetric_eigen3.h"
#include "src/robot/mjcf_element.h"
#include "src/robot/xml_document.h"
#include "src/robot/urdf_to_mjcf.h"

namespace mrms {
namespace {

using R = MjcfRule;

// Reasons, shared by many rules
constexpr std::string_view kNotMetrics = "cannot change the kinematic tree, ranges, masses, inertias or armature";
constexpr std::string_view kFiles = "names files, which are not read";

// The dialect. Versions from MuJoCo's changelog (doc/changelog.rst); "later" where an
// attribute appeared after 2.2.2 without a changelog entry of its own. That 2.2.2 reads
// every "2.2.2" name and none of the others is checked against the linked MuJoCo by
// tests/src/robot/mjcf_dialect_test.cc.
std::vector<MjcfRuleEntry> make_rules() {
  std::vector<MjcfRuleEntry> r;
  auto add = [&](std::string_view context, std::string_view element, std::string_view attribute, R rule,
                 std::string_view since, std::string_view why = {}) {
    r.push_back({context, element, attribute, rule, since, why});
  };
  // ---- top-level sections
  add("mujoco", "mujoco", "model", R::kKeep, "2.2.2");
  for (const char* s : {"compiler", "default", "worldbody"}) add("mujoco", s, "", R::kKeep, "2.2.2");
  add("mujoco", "include", "", R::kRefuse, "2.2.2", "it reads another file; a robot file is read alone");
  for (const char* s : {"option", "size", "visual", "statistic", "custom", "asset", "contact", "equality", "tendon",
                        "actuator", "sensor", "keyframe"})
    add("mujoco", s, "", R::kDrop, "2.2.2", kNotMetrics);
  add("mujoco", "extension", "", R::kDrop, "2.3.0", "plugins: simulation extensions");
  add("mujoco", "deformable", "", R::kDrop, "3.0.0", "flexes and skins are not part of an arm's rigid bodies");

  // ---- <compiler>
  for (const char* a : {"angle", "eulerseq", "inertiafromgeom", "inertiagrouprange", "boundmass", "boundinertia",
                        "balanceinertia", "autolimits"})
    add("compiler", "compiler", a, R::kKeep, "2.2.2");
  add("compiler", "compiler", "fusestatic", R::kKeep, "2.2.2", "forced to false: every body stays one (points name bodies)");
  add("compiler", "compiler", "discardvisual", R::kKeep, "2.2.2",
      "forced to false: visual geoms keep their mass, as current MuJoCo keeps it (3.16.0)");
  add("compiler", "compiler", "coordinate", R::kKeep, "2.2.2",
      "\"local\" only: \"global\" was removed in 2.3.4, so current MuJoCo cannot read such a file either");
  add("compiler", "compiler", "settotalmass", R::kRefuse, "2.2.2",
      "it rescales every mass to a total that includes geoms this route cannot read (deprecated in 3.16.0): state the "
      "masses");
  for (const char* a : {"meshdir", "texturedir", "strippath"}) add("compiler", "compiler", a, R::kDrop, "2.2.2", kFiles);
  for (const char* a : {"exactmeshinertia", "convexhull", "fitaabb"})
    add("compiler", "compiler", a, R::kDrop, "2.2.2", "mesh settings; no meshes are read");
  add("compiler", "compiler", "usethread", R::kDrop, "2.2.2", kNotMetrics);
  add("compiler", "compiler", "assetdir", R::kDrop, "2.3.0", kFiles);
  add("compiler", "compiler", "alignfree", R::kDrop, "3.2.3", "free joints only, which an arm has none of");
  for (const char* a : {"saveinertial", "conflict", "savecompiled", "savecanonical"})
    add("compiler", "compiler", a, R::kDrop, "later", kNotMetrics);
  add("compiler", "lengthrange", "", R::kDrop, "2.2.2", "actuator length ranges");

  // ---- elements of the body tree and of defaults
  for (const char* ctx : {"body", "default"}) {
    const bool body = std::string_view(ctx) == "body";
    for (const char* e : {"joint", "geom", "site"}) add(ctx, e, "", R::kKeep, "2.2.2");
    for (const char* e : {"camera", "light"}) add(ctx, e, "", R::kDrop, "2.2.2", kNotMetrics);
    if (body) {
      for (const char* e : {"body", "inertial", "freejoint"}) add(ctx, e, "", R::kKeep, "2.2.2");
      add(ctx, "composite", "", R::kRefuse, "2.2.2", "it generates bodies and joints");
      add(ctx, "flexcomp", "", R::kRefuse, "3.0.0", "it generates bodies");
      add(ctx, "frame", "", R::kRefuse, "3.1.0",
          "it moves its children (MuJoCo 2.2.2 cannot read it): give them their composed poses");
      add(ctx, "replicate", "", R::kRefuse, "3.1.5", "it repeats a subtree (MuJoCo 2.2.2 cannot read it)");
      add(ctx, "attach", "", R::kRefuse, "3.2.0", "it attaches a body tree from another file");
      add(ctx, "plugin", "", R::kDrop, "later", "passive-force plugins: forces, not inertia");
    } else {
      add(ctx, "default", "", R::kKeep, "2.2.2");
      for (const char* e : {"mesh", "material", "pair", "equality", "tendon", "general", "motor", "position", "velocity",
                            "cylinder", "muscle", "adhesion", "intvelocity", "damper"})
        add(ctx, e, "", R::kDrop, "2.2.2", "defaults of elements that are dropped");
      add(ctx, "dcmotor", "", R::kDrop, "later", "defaults of elements that are dropped");
      add(ctx, "texture", "", R::kDrop, "later", "defaults of elements that are dropped");
    }
    // <joint>
    // (an element in a default has no name or class of its own)
    for (const char* a : {"type", "pos", "axis", "limited", "range", "ref", "armature"})
      add(ctx, "joint", a, R::kKeep, "2.2.2");
    if (body) for (const char* a : {"name", "class"}) add(ctx, "joint", a, R::kKeep, "2.2.2");
    for (const char* a : {"group", "springdamper", "solreflimit", "solimplimit", "solreffriction", "solimpfriction",
                          "stiffness", "margin", "damping", "frictionloss", "user"})
      add(ctx, "joint", a, R::kDrop, "2.2.2", kNotMetrics);
    add(ctx, "joint", "springref", R::kDrop, "2.2.2",
        "the rest angle of the joint's spring, not its zero: the metrics and the replay use no joint springs");
    for (const char* a : {"actuatorfrcrange", "actuatorfrclimited"})
      add(ctx, "joint", a, R::kRead, "3.0.0", "read as the joint's effort limit (2.3.7 called it actuatorforcerange)");
    add(ctx, "joint", "actuatorgravcomp", R::kDrop, "3.1.4", "gravity compensation: a force, not an inertia");
    // <geom>
    for (const char* a : {"type", "size", "fromto", "pos", "quat", "axisangle", "xyaxes", "zaxis", "euler", "mass",
                          "density", "group", "rgba"})
      add(ctx, "geom", a, R::kKeep, "2.2.2");
    if (body) add(ctx, "geom", "class", R::kKeep, "2.2.2");
    if (body) add(ctx, "geom", "name", R::kDrop, "2.2.2", kNotMetrics);
    for (const char* a : {"contype", "conaffinity", "condim", "priority", "material", "friction", "solmix", "solref",
                          "solimp", "margin", "gap", "fluidshape", "fluidcoef", "user", "fitscale"})
      add(ctx, "geom", a, R::kDrop, "2.2.2", kNotMetrics);
    for (const char* a : {"mesh", "hfield"})
      add(ctx, "geom", a, R::kDrop, "2.2.2", "the geom needs a file; dropped with it (refused where it carries a moving link's mass)");
    add(ctx, "geom", "shellinertia", R::kDrop, "2.2.2",
        "\"true\" is refused where the geom carries a link's mass (2.2.2: meshes only; every geom type since 3.2.3)");
    add(ctx, "geom", "surfacevel", R::kDrop, "later", kNotMetrics);
    // <site>
    for (const char* a : {"type", "size", "fromto", "pos", "quat", "axisangle", "xyaxes", "zaxis", "euler"})
      add(ctx, "site", a, R::kKeep, "2.2.2");
    if (body) for (const char* a : {"name", "class"}) add(ctx, "site", a, R::kKeep, "2.2.2");
    for (const char* a : {"group", "material", "rgba", "user"}) add(ctx, "site", a, R::kDrop, "2.2.2", kNotMetrics);
    add(ctx, "site", "mesh", R::kDrop, "3.13.0", kNotMetrics);
  }
  add("default", "default", "class", R::kKeep, "2.2.2");
  // <body>, <inertial>, <freejoint>
  for (const char* a : {"name", "childclass", "pos", "quat", "axisangle", "xyaxes", "zaxis", "euler", "mocap"})
    add("body", "body", a, R::kKeep, "2.2.2");
  add("body", "body", "user", R::kDrop, "2.2.2", kNotMetrics);
  add("body", "body", "gravcomp", R::kDrop, "2.3.1", "gravity compensation: a force, not an inertia");
  add("body", "body", "sleep", R::kDrop, "later", "a simulation setting");
  add("body", "body", "fuse", R::kDrop, "3.16.0", "fusestatic is forced off");
  for (const char* a : {"pos", "quat", "axisangle", "xyaxes", "zaxis", "euler", "mass", "diaginertia", "fullinertia"})
    add("body", "inertial", a, R::kKeep, "2.2.2");
  add("body", "freejoint", "name", R::kKeep, "2.2.2");
  add("body", "freejoint", "group", R::kDrop, "2.2.2", kNotMetrics);
  add("body", "freejoint", "align", R::kDrop, "later", kNotMetrics);
  return r;
}

// ---- numbers and messages ----

std::string num_text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.10g", x);
  return buf;
}

std::string element_label(const MjcfElement& e) {
  const std::string* name = e.get("name");
  return "<" + e.tag + (name ? " name=\"" + *name + "\"" : "") + ">";
}

[[noreturn]] void refuse(const MjcfElement& e, const std::string& attribute, const std::string& expected) {
  std::string m = "line " + std::to_string(e.line) + ": " + element_label(e);
  if (!attribute.empty()) {
    const std::string* v = e.get(attribute);
    m += " " + attribute + (v ? "=\"" + *v + "\"" : "");
  }
  throw InputError(m + ": " + expected);
}

// The numbers of an attribute, as MuJoCo reads them (whitespace-separated decimals).
std::vector<double> numbers(const MjcfElement& e, const std::string& attribute) {
  std::vector<double> v;
  const std::string* text = e.get(attribute);
  if (!text) return v;
  const char* p = text->data();
  const char* end = p + text->size();
  while (p < end) {
    while (p < end && (*p == ' ' || *p == '\t' || *p == '\n' || *p == '\r')) ++p;
    if (p == end) break;
    double x = 0.0;
    const auto r = std::from_chars(p, end, x);
    if (r.ec != std::errc() || (r.ptr < end && !(*r.ptr == ' ' || *r.ptr == '\t' || *r.ptr == '\n' || *r.ptr == '\r')))
      refuse(e, attribute, "expected numbers");
    v.push_back(x);
    p = r.ptr;
  }
  return v;
}

double one_number(const MjcfElement& e, const std::string& attribute) {
  const auto v = numbers(e, attribute);
  if (v.size() != 1) refuse(e, attribute, "expected one number");
  return v[0];
}

void check_range(const MjcfElement& e, const std::string& attribute, double lo, double hi, const std::string& what) {
  if (!e.get(attribute)) return;
  const double x = one_number(e, attribute);
  if (!std::isfinite(x) || x < lo || x > hi)
    refuse(e, attribute, "expected " + what + ", a finite value in [" + num_text(lo) + ", " + num_text(hi) + "]");
}

// <inertial>: mass in (0, kMaxLinkMass_kg] (0 only without inertia), a body's inertia
void check_inertial(const MjcfElement& e) {
  const double max_inertia = kMaxLinkMass_kg * kMaxLength_m * kMaxLength_m;
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
  std::string given;
  if (e.get("diaginertia")) {
    const auto d = numbers(e, "diaginertia");
    if (d.size() != 3) refuse(e, "diaginertia", "expected 3 numbers (principal moments, kg m^2)");
    I.diagonal() << d[0], d[1], d[2];
    given = "diaginertia";
  }
  if (e.get("fullinertia")) {
    const auto f = numbers(e, "fullinertia");
    if (f.size() != 6) refuse(e, "fullinertia", "expected 6 numbers (Ixx Iyy Izz Ixy Ixz Iyz, kg m^2)");
    I << f[0], f[3], f[4], f[3], f[1], f[5], f[4], f[5], f[2];
    given = "fullinertia";
  }
  if (!given.empty()) {
    if (!I.allFinite() || I.cwiseAbs().maxCoeff() > max_inertia)
      refuse(e, given, "expected finite values within +-" + num_text(max_inertia) + " kg m^2");
    const Eigen::Vector3d m = principal_moments(I);
    if (!is_body_inertia(m, kInertiaTolerance))
      refuse(e, given,
             "not the inertia of a body: principal moments " + num_text(m[0]) + " " + num_text(m[1]) + " " +
                 num_text(m[2]) + " kg m^2 must be >= 0 and satisfy the triangle inequality I1 + I2 >= I3 (to " +
                 num_text(kInertiaTolerance) + " of their sum)");
    // what MuJoCo 2.2.2 requires of a full tensor ("inertia must have positive eigenvalues")
    if (given == "fullinertia" && !(m[0] > 0.0))
      refuse(e, given, "expected a positive definite tensor (principal moments " + num_text(m[0]) + " " +
                           num_text(m[1]) + " " + num_text(m[2]) + " kg m^2)");
  }
  if (!e.get("mass")) return;  // MuJoCo requires it and says so
  const double mass = one_number(e, "mass");
  if (!std::isfinite(mass) || mass < 0.0 || mass > kMaxLinkMass_kg)
    refuse(e, "mass", "expected a finite value in (0, " + num_text(kMaxLinkMass_kg) + "] kg");
  if (mass == 0.0 && !I.isZero(0.0))
    refuse(e, "mass", "a body without mass has no inertia either; expected a mass > 0 with this " + given +
                          " (MuJoCo would keep the inertia and the rewrite lose it)");
}

// ---- default classes (MuJoCo's rule: an element takes its class attribute, else the
// childclass of the innermost body around it, else "main"; a class inherits from the class
// it is nested in) ----

const std::set<std::string> kActuatorKinds = {"general", "motor",   "position", "velocity", "intvelocity", "damper",
                                              "cylinder", "muscle", "adhesion", "dcmotor",  "plugin"};

class DefaultClasses {
 public:
  explicit DefaultClasses(const MjcfElement* top) {
    if (top) add(*top, top->get("class") ? *top->get("class") : "main", "");
  }

  // The value the class gives attribute `attr` of an element of kind `kind` (for actuators
  // any shortcut: they share one default per class, the last one given counts).
  std::optional<std::string> value(const std::string& cls, const std::string& kind, const std::string& attr) const {
    for (auto it = classes_.find(cls); it != classes_.end(); it = classes_.find(it->second.parent)) {
      const MjcfElement& d = *it->second.element;
      std::optional<std::string> found;
      for (const MjcfElement& c : d.children) {
        const bool match = kind == "actuator" ? kActuatorKinds.count(c.tag) > 0 : c.tag == kind;
        if (match && c.get(attr)) found = *c.get(attr);
      }
      if (found) return found;
      if (it->second.parent.empty()) break;
    }
    return std::nullopt;
  }

 private:
  struct Class {
    const MjcfElement* element;
    std::string parent;
  };
  void add(const MjcfElement& d, const std::string& name, const std::string& parent) {
    // MuJoCo refuses a repeated class too; here it would make a class its own parent
    if (!classes_.emplace(name, Class{&d, parent}).second)
      refuse(d, "class", "a default class of this name is defined twice; expected unique class names");
    for (const MjcfElement& c : d.children)
      if (c.tag == "default" && c.get("class")) add(c, *c.get("class"), name);
  }
  std::map<std::string, Class> classes_;
};

// An attribute of an element, or what its class gives it
std::optional<std::string> resolved(const MjcfElement& e, const std::string& kind, const std::string& attr,
                                    const std::string& childclass, const DefaultClasses& classes) {
  if (const std::string* v = e.get(attr)) return *v;
  return classes.value(e.get("class") ? *e.get("class") : childclass, kind, attr);
}

// Force limit of a range attribute as MuJoCo applies it: limited="true", or "auto" / unset
// with a range given and autolimits on
std::optional<double> force_limit(const MjcfElement& e, const std::string& kind, const std::string& range_attr,
                                  const std::string& limited_attr, const std::string& childclass,
                                  const DefaultClasses& classes, bool autolimits) {
  const auto range = resolved(e, kind, range_attr, childclass, classes);
  const auto limited = resolved(e, kind, limited_attr, childclass, classes);
  const bool on = limited ? (*limited == "true" || (*limited == "auto" && autolimits && range))
                          : (autolimits && range.has_value());
  if (!on || !range) return std::nullopt;
  MjcfElement holder{e.tag, {{range_attr, *range}}, {}, e.line};
  const auto r = numbers(holder, range_attr);
  if (r.size() != 2 || !std::isfinite(r[0]) || !std::isfinite(r[1]))
    refuse(holder, range_attr, "expected two finite numbers (lower upper)");
  return std::max(std::abs(r[0]), std::abs(r[1]));
}

// Largest effort limit read [Nm] or [N]: above the largest industrial drives' ~1e5 Nm.
constexpr double kMaxEffortLimit = 1e7;

// ---- the reduction ----

class Reducer {
 public:
  ReducedMjcf run(MjcfElement root) {
    out_.model_name = root.get("model") ? *root.get("model") : "mjcf_robot";
    // settings every later step depends on: the compilers, in order (the last value given counts)
    const MjcfElement* top_default = nullptr;
    for (const MjcfElement& c : root.children) {
      if (c.tag == "compiler") {
        if (c.get("autolimits")) autolimits_ = *c.get("autolimits") == "true";
        if (c.get("inertiafromgeom")) inertiafromgeom_ = *c.get("inertiafromgeom");
        autolimits_stated_ = autolimits_stated_ || c.get("autolimits");
      }
      if (c.tag == "default" && !top_default) top_default = &c;
    }
    // what is read from the file as written (before anything is dropped): classes, effort
    // limits, couplings
    {
      const DefaultClasses classes(top_default);
      for (const MjcfElement& c : root.children)
        if (c.tag == "worldbody") read_tree(c, "main", "", classes);
      for (const MjcfElement& c : root.children)
        if (c.tag == "actuator") read_actuators(c, classes);
      for (const MjcfElement& c : root.children)
        if (c.tag == "tendon") read_tendons(c);
      for (const MjcfElement& c : root.children)
        if (c.tag == "equality") read_couplings(c);
      merge_joint_efforts();
    }
    // the reduction
    std::vector<MjcfElement> kept;
    for (MjcfElement& c : root.children) {
      if (dropped_element(c, "mujoco", "an MJCF section", "<" + c.tag + ">")) continue;
      if (c.tag == "compiler") reduce_compiler(&c);
      if (c.tag == "default") reduce_default(&c);
      if (c.tag == "worldbody") reduce_body_children(&c, /*moved=*/false, /*in_body=*/false);
      kept.push_back(std::move(c));
    }
    root.children = std::move(kept);
    reduce_attributes(&root, "mujoco");
    // compiler settings the suite needs, in every compiler (a later one would override an earlier)
    bool any_compiler = false;
    for (MjcfElement& c : root.children) {
      if (c.tag != "compiler") continue;
      any_compiler = true;
      c.assign("fusestatic", "false");
      c.assign("discardvisual", "false");
    }
    if (!any_compiler) {
      MjcfElement c{"compiler", {{"fusestatic", "false"}, {"discardvisual", "false"}}, {}, root.line};
      root.children.insert(root.children.begin(), c);
    }
    if (!autolimits_stated_) {
      for (MjcfElement& c : root.children)
        if (c.tag == "compiler") {
          c.assign("autolimits", "true");
          break;
        }
      out_.warnings.push_back(
          "MJCF: the file does not state compiler/autolimits: read as current MuJoCo reads it (\"true\" since 3.0.0: a "
          "joint with a range is limited); MuJoCo 2.2.2's default was \"false\"");
    }
    if (dropped_mesh_geoms_ > 0) note(std::to_string(dropped_mesh_geoms_) + " geoms that need mesh or height-field files", nullptr);
    if (!dropped_.empty()) {
      std::string list;
      for (const auto& [what, n] : dropped_) list += (list.empty() ? "" : ", ") + what + (n > 1 ? " x" + std::to_string(n) : "");
      out_.warnings.insert(out_.warnings.begin(),
                           "MJCF: dropped before compiling (they cannot change the kinematic tree, joint ranges, masses, "
                           "inertias or armature; no files are read): " + list);
    }
    out_.text = write_mjcf_keeping_lines(root);
    return std::move(out_);
  }

 private:
  // ---- reading ----
  void read_tree(const MjcfElement& e, const std::string& childclass, const std::string& body,
                 const DefaultClasses& classes) {
    for (const MjcfElement& c : e.children) {
      if (c.tag == "body") {
        const std::string name = c.get("name") ? *c.get("name") : "";
        if (!name.empty()) parent_[name] = body;
        read_tree(c, c.get("childclass") ? *c.get("childclass") : childclass, name, classes);
      } else if (c.tag == "joint" && c.get("name")) {
        joints_of_[body].push_back(*c.get("name"));
        if (const auto limit = force_limit(c, "joint", "actuatorfrcrange", "actuatorfrclimited", childclass, classes, autolimits_))
          joint_effort_[*c.get("name")] = *limit;
      } else if (c.tag == "site" && c.get("name")) {
        body_of_site_[*c.get("name")] = body;
      }
    }
  }

  void read_actuators(const MjcfElement& section, const DefaultClasses& classes) {
    std::map<std::string, double> from_actuators;
    for (const MjcfElement& a : section.children) {
      const std::string* joint = a.get("joint") ? a.get("joint") : a.get("jointinparent");
      if (!joint || !kActuatorKinds.count(a.tag)) continue;
      const auto limit = force_limit(a, "actuator", "forcerange", "forcelimited", "main", classes, autolimits_);
      if (!limit) continue;
      const auto gear_text = resolved(a, "actuator", "gear", "main", classes);
      double gear = 1.0;
      if (gear_text) {
        const auto g = numbers(MjcfElement{a.tag, {{"gear", *gear_text}}, {}, a.line}, "gear");
        if (g.empty() || !std::isfinite(g[0])) refuse(a, "gear", "expected finite numbers");
        gear = std::abs(g[0]);
      }
      const double effort = gear * *limit;
      if (!(effort <= kMaxEffortLimit)) refuse(a, "forcerange", "an effort limit above " + num_text(kMaxEffortLimit));
      from_actuators[*joint] = std::max(from_actuators[*joint], effort);
    }
    for (const auto& [joint, limit] : from_actuators) out_.effort_limits[joint] = limit;
  }

  void read_tendons(const MjcfElement& section) {
    for (const MjcfElement& t : section.children) {
      if (t.tag != "fixed" || !t.get("name")) continue;
      for (const MjcfElement& j : t.children)
        if (j.tag == "joint" && j.get("joint")) tendon_joints_[*t.get("name")].push_back(*j.get("joint"));
    }
  }

  // joints of the bodies from `body` up to (not including) `stop`
  void joints_up(std::string body, const std::string& stop, std::vector<std::string>* out) const {
    for (int guard = 0; !body.empty() && body != stop && guard <= kMaxMjcfBodies; ++guard) {
      if (const auto it = joints_of_.find(body); it != joints_of_.end()) out->insert(out->end(), it->second.begin(), it->second.end());
      const auto p = parent_.find(body);
      body = p == parent_.end() ? "" : p->second;
    }
  }

  void read_couplings(const MjcfElement& section) {
    for (const MjcfElement& q : section.children) {
      if (q.get("active") && *q.get("active") == "false") continue;
      MjcfCoupling c;
      c.what = "<" + q.tag;
      for (const auto& [k, v] : q.attributes)
        if (k == "joint1" || k == "joint2" || k == "tendon1" || k == "tendon2" || k == "body1" || k == "body2" ||
            k == "site1" || k == "site2")
          c.what += " " + k + "=\"" + v + "\"";
      c.what += "> (line " + std::to_string(q.line) + ")";
      if (q.tag == "joint") {
        for (const char* k : {"joint1", "joint2"})
          if (q.get(k)) c.joints.push_back(*q.get(k));
      } else if (q.tag == "tendon") {
        for (const char* k : {"tendon1", "tendon2"})
          if (q.get(k) && tendon_joints_.count(*q.get(k)))
            for (const auto& j : tendon_joints_.at(*q.get(k))) c.joints.push_back(j);
      } else if (q.tag == "connect" || q.tag == "weld") {
        // a closed chain: the joints on the path between the two bodies
        auto body = [&](const char* b, const char* s) -> std::string {
          if (q.get(b)) return *q.get(b);
          if (q.get(s) && body_of_site_.count(*q.get(s))) return body_of_site_.at(*q.get(s));
          return "";
        };
        const std::string b1 = body("body1", "site1"), b2 = body("body2", "site2");
        std::set<std::string> up1;  // (bounded: bodies of the same name could make a cycle)
        std::string b = b1;
        for (int guard = 0; !b.empty() && guard <= kMaxMjcfBodies; ++guard) {
          up1.insert(b);
          b = parent_.count(b) ? parent_.at(b) : "";
        }
        std::string common = b2;
        for (int guard = 0; !common.empty() && !up1.count(common) && guard <= kMaxMjcfBodies; ++guard)
          common = parent_.count(common) ? parent_.at(common) : "";
        joints_up(b1, common, &c.joints);
        joints_up(b2, common, &c.joints);
      }
      std::sort(c.joints.begin(), c.joints.end());
      c.joints.erase(std::unique(c.joints.begin(), c.joints.end()), c.joints.end());
      if (!c.joints.empty()) out_.couplings.push_back(std::move(c));
    }
  }

  // ---- reducing ----
  void note(const std::string& what, const MjcfRuleEntry* rule) {
    std::string label = what;
    if (rule && rule->since != "2.2.2")
      label += " (MuJoCo " + std::string(rule->since == "later" ? "later than 2.2.2" : rule->since) +
               (rule->rule == R::kRead ? "; read as the effort limit" : "") + ")";
    for (auto& [w, n] : dropped_)
      if (w == label) {
        ++n;
        return;
      }
    dropped_.push_back({label, 1});
  }

  // The rule of element c in `context` (`what` it would be, for the message): InputError for
  // an unknown or refused one; true (and noted as `label`) when it is dropped.
  bool dropped_element(const MjcfElement& c, const char* context, const std::string& what, const std::string& label) {
    const MjcfRuleEntry* rule = mjcf_rule(context, c.tag, "");
    if (!rule) refuse(c, "", "not " + what + " this suite reads (MuJoCo 2.2.2's, or one known not to matter)");
    if (rule->rule == R::kRefuse) refuse(c, "", "refused: " + std::string(rule->why));
    if (rule->rule != R::kDrop) return false;
    note(label, rule);
    return true;
  }

  // Keeps, drops or refuses each attribute of e by the rules of `context`.
  void reduce_attributes(MjcfElement* e, const std::string& context) {
    std::vector<std::pair<std::string, std::string>> kept;
    for (const auto& [name, value] : e->attributes) {
      const MjcfRuleEntry* rule = mjcf_rule(context, e->tag, name);
      if (!rule)
        refuse(*e, name, "not an attribute of <" + e->tag +
                             "> in the MJCF this suite reads (MuJoCo 2.2.2's, and later ones known not to change the "
                             "kinematic tree, ranges, masses, inertias or armature); refused rather than guessed");
      if (rule->rule == R::kRefuse) refuse(*e, name, "refused: " + std::string(rule->why));
      if (rule->rule == R::kDrop || rule->rule == R::kRead) {
        note(e->tag + " " + name, rule);
        continue;
      }
      kept.emplace_back(name, value);
    }
    e->attributes = std::move(kept);
  }

  void reduce_compiler(MjcfElement* c) {
    if (const std::string* coordinate = c->get("coordinate"); coordinate && *coordinate != "local")
      refuse(*c, "coordinate", std::string("refused: ") + std::string(mjcf_rule("compiler", "compiler", "coordinate")->why));
    if (c->get("settotalmass") && one_number(*c, "settotalmass") <= 0.0) c->erase("settotalmass");  // <= 0: off
    check_range(*c, "boundmass", 0.0, kMaxLinkMass_kg, "a mass [kg]");
    check_range(*c, "boundinertia", 0.0, kMaxLinkMass_kg * kMaxLength_m * kMaxLength_m, "an inertia [kg m^2]");
    if (c->get("coordinate")) c->erase("coordinate");  // "local", the only value
    for (const MjcfElement& child : c->children) dropped_element(child, "compiler", "an element of <compiler>", "compiler <" + child.tag + ">");
    c->children.clear();
    reduce_attributes(c, "compiler");
  }

  // values of the kept attributes that decide masses and armature, wherever they are set
  void check_values(const MjcfElement& e) {
    if (e.tag == "joint") {
      check_range(e, "armature", 0.0, kMaxArmature, "a rotor inertia [kg m^2] (or [kg] on a slide)");
      // ref is in the file's angle unit here; its range is checked in radians once compiled
      if (e.get("ref") && !std::isfinite(one_number(e, "ref"))) refuse(e, "ref", "expected a finite number");
    } else if (e.tag == "geom") {
      check_range(e, "mass", 0.0, kMaxLinkMass_kg, "a mass [kg]");
      check_range(e, "density", 0.0, kMaxDensity_kgm3, "a density [kg/m^3]");
    } else if (e.tag == "inertial") {
      check_inertial(e);
    }
  }

  // A full inertia tensor diagonalised here, to full accuracy (symmetric_eigen3.h), and
  // handed to MuJoCo as diaginertia + quat: MuJoCo 2.2.2's own decomposition of fullinertia
  // stops at 1e-12 and leaves the axes of nearly equal moments (the Menagerie Panda's link 1:
  // 0.7034 and 0.7066 kg m^2) ~1e-6 rad off, which moves the MRM by ~4e-8.
  static void diagonalise_full_inertia(MjcfElement* e) {
    if (!e->get("fullinertia")) return;
    for (const char* o : {"quat", "axisangle", "xyaxes", "zaxis", "euler"})
      if (e->get(o)) return;  // MuJoCo's own rule applies (it refuses the combination)
    const auto f = numbers(*e, "fullinertia");
    Eigen::Matrix3d I;
    I << f[0], f[3], f[4], f[3], f[1], f[5], f[4], f[5], f[2];
    Eigen::Vector3d moments;
    Eigen::Matrix3d V;
    symmetric_eigen_3x3(I, &moments, &V);
    if (V.determinant() < 0.0) V.col(2) = -V.col(2);  // a rotation, not a reflection
    const Eigen::Quaterniond q(V);
    e->erase("fullinertia");
    e->assign("quat", exact_number(q.w()) + " " + exact_number(q.x()) + " " + exact_number(q.y()) + " " + exact_number(q.z()));
    e->assign("diaginertia", exact_number(moments[0]) + " " + exact_number(moments[1]) + " " + exact_number(moments[2]));
  }

  void reduce_default(MjcfElement* d) {
    std::vector<MjcfElement> kept;
    for (MjcfElement& c : d->children) {
      if (dropped_element(c, "default", "an element of <default>", "default <" + c.tag + ">")) continue;
      check_values(c);
      if (c.tag == "default") {
        reduce_default(&c);
      } else {
        if (c.tag == "geom") c.erase("shellinertia");  // a default decides nothing by itself; checked where used
        reduce_attributes(&c, "default");
      }
      kept.push_back(std::move(c));
    }
    d->children = std::move(kept);
    reduce_attributes(d, "default");
  }

  // Whether MuJoCo takes body b's mass and inertia from its geoms: always with
  // inertiafromgeom="true", and with the default "auto" when the body has no <inertial>.
  bool inertia_from_geoms(const MjcfElement& body) const {
    if (inertiafromgeom_ == "true") return true;
    if (inertiafromgeom_ == "false") return false;
    return std::none_of(body.children.begin(), body.children.end(), [](const MjcfElement& c) { return c.tag == "inertial"; });
  }

  void reduce_body_children(MjcfElement* body, bool moved, bool in_body) {
    // a body moved by a joint (its own or an ancestor's) carries mass into M(q); one welded
    // to the world does not
    for (const MjcfElement& c : body->children)
      if (c.tag == "joint" || c.tag == "freejoint") moved = true;
    const bool mass_from_geoms = in_body && moved && inertia_from_geoms(*body);
    std::vector<MjcfElement> kept;
    for (MjcfElement& c : body->children) {
      if (dropped_element(c, "body", "an element of a body", "<" + c.tag + ">")) continue;
      check_values(c);
      if (c.tag == "geom") {
        const std::string* type = c.get("type");
        const bool needs_file = c.get("mesh") || c.get("hfield") ||
                                (type && (*type == "mesh" || *type == "hfield" || *type == "sdf"));
        if (needs_file) {
          if (mass_from_geoms)
            refuse(c, c.get("mesh") ? "mesh" : "",
                   "body '" + (body->get("name") ? *body->get("name") : std::string()) +
                       "' is moved by a joint and its mass and inertia come from its geoms; this one needs a file, "
                       "which is not read: expected an <inertial> element in the body (and inertiafromgeom not "
                       "\"true\")");
          ++dropped_mesh_geoms_;
          continue;
        }
        if (const std::string* shell = c.get("shellinertia"); shell && *shell == "true" && mass_from_geoms)
          refuse(c, "shellinertia", std::string("refused: ") + std::string(mjcf_rule("body", "geom", "shellinertia")->why));
        for (const MjcfElement& g : c.children) note("geom <" + g.tag + ">", nullptr);
        c.children.clear();  // a geom's own children are plugins (a geom that needs none is kept)
      }
      if (c.tag == "body") reduce_body_children(&c, moved, true);
      if (c.tag == "inertial") diagonalise_full_inertia(&c);
      reduce_attributes(&c, "body");
      kept.push_back(std::move(c));
    }
    body->children = std::move(kept);
  }

  ReducedMjcf out_;
  bool autolimits_{true};  // current MuJoCo's default (3.0.0)
  bool autolimits_stated_{false};
  std::string inertiafromgeom_{"auto"};
  std::vector<std::pair<std::string, int>> dropped_;  // what, how many; in the order met
  int dropped_mesh_geoms_{0};
  std::map<std::string, std::string> parent_;                   // body -> parent body ("" world)
  std::map<std::string, std::vector<std::string>> joints_of_;   // body -> its joints
  std::map<std::string, std::string> body_of_site_;
  std::map<std::string, std::vector<std::string>> tendon_joints_;
  std::map<std::string, double> joint_effort_;                  // actuatorfrcrange limits

 public:
  // the joints' own limits cap the actuators' (both: the smaller)
  void merge_joint_efforts() {
    for (const auto& [joint, limit] : joint_effort_) {
      auto it = out_.effort_limits.find(joint);
      out_.effort_limits[joint] = it == out_.effort_limits.end() || it->second <= 0.0 ? limit : std::min(it->second, limit);
    }
  }
};

}  // namespace

const std::vector<MjcfRuleEntry>& mjcf_rules() {
  static const std::vector<MjcfRuleEntry> rules = make_rules();
  return rules;
}

const MjcfRuleEntry* mjcf_rule(std::string_view context, std::string_view element, std::string_view attribute) {
  for (const MjcfRuleEntry& r : mjcf_rules())
    if (r.context == context && r.element == element && r.attribute == attribute) return &r;
  return nullptr;
}

namespace {

// The body count and nesting, on the parsed document before anything else is made of it: a
// hostile file is refused in the time of its XML parse (tinyxml2 is linear).
void count_bodies(const tinyxml2::XMLElement& root) {
  int bodies = 0;
  struct Item {
    const tinyxml2::XMLElement* e;
    int depth;
  };
  std::vector<Item> stack;
  for (const auto* w = root.FirstChildElement("worldbody"); w; w = w->NextSiblingElement("worldbody")) stack.push_back({w, 0});
  while (!stack.empty()) {
    const Item it = stack.back();
    stack.pop_back();
    for (const auto* c = it.e->FirstChildElement("body"); c; c = c->NextSiblingElement("body")) {
      const std::string at = "line " + std::to_string(c->GetLineNum()) + ": <body>: ";
      if (++bodies > kMaxMjcfBodies)
        throw InputError(at + "more than " + std::to_string(kMaxMjcfBodies) + " bodies; expected a robot arm (at most " +
                         std::to_string(kMaxMjcfBodies) + ")");
      if (it.depth + 1 > kMaxChainDepth)
        throw InputError(at + "bodies nested " + std::to_string(it.depth + 1) + " deep; expected at most " +
                         std::to_string(kMaxChainDepth));
      stack.push_back({c, it.depth + 1});
    }
  }
}

// The same bound on the text, before it is parsed: tinyxml2 takes ~0.5 s for a 12 MB file of
// 100,000 bodies on a busy machine, a scan of the start tags ~10 ms. Comments, CDATA,
// declarations and processing instructions are skipped, as the parser skips them.
void count_body_tags(const std::string& text) {
  int bodies = 0, line = 1;
  std::size_t i = 0;
  auto skip_to = [&](const char* end) {
    const std::size_t at = text.find(end, i);
    const std::size_t stop = at == std::string::npos ? text.size() : at + std::char_traits<char>::length(end);
    line += static_cast<int>(std::count(text.begin() + static_cast<std::ptrdiff_t>(i), text.begin() + static_cast<std::ptrdiff_t>(stop), '\n'));
    i = stop;
  };
  while (i < text.size()) {
    const std::size_t lt = text.find('<', i);
    if (lt == std::string::npos) break;
    line += static_cast<int>(std::count(text.begin() + static_cast<std::ptrdiff_t>(i), text.begin() + static_cast<std::ptrdiff_t>(lt), '\n'));
    i = lt;
    if (text.compare(i, 4, "<!--") == 0) {
      skip_to("-->");
    } else if (text.compare(i, 9, "<![CDATA[") == 0) {
      skip_to("]]>");
    } else if (text.compare(i, 2, "<?") == 0) {
      skip_to("?>");
    } else if (text.compare(i, 2, "<!") == 0) {
      skip_to(">");
    } else {
      if (text.compare(i, 5, "<body") == 0 && i + 5 < text.size() &&
          (std::isspace(static_cast<unsigned char>(text[i + 5])) || text[i + 5] == '>' || text[i + 5] == '/') &&
          ++bodies > kMaxMjcfBodies)
        throw InputError("line " + std::to_string(line) + ": <body>: more than " + std::to_string(kMaxMjcfBodies) +
                         " bodies; expected a robot arm (at most " + std::to_string(kMaxMjcfBodies) + ")");
      ++i;
    }
  }
}

}  // namespace

ReducedMjcf reduce_mjcf(const std::string& text) {
  count_body_tags(text);
  tinyxml2::XMLDocument doc;
  parse_xml_document(text, "MJCF", &doc);
  const tinyxml2::XMLElement* xml_root = doc.RootElement();
  if (!xml_root || std::string(xml_root->Name()) != "mujoco")
    throw InputError(std::string("MJCF: expected the root element <mujoco>, got <") + (xml_root ? xml_root->Name() : "") + ">");
  count_bodies(*xml_root);
  Reducer r;
  return r.run(mjcf_element_of(*xml_root));
}

}  // namespace mrms
