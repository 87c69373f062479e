#pragma once
// The MJCF this suite reads, and the first step of the MJCF route (mjcf_robot.h): the user's
// file reduced to what MuJoCo 2.2.2 compiles for the metrics, checked before MuJoCo sees it.
//
// Robot files are written for the MuJoCo of their day (MuJoCo Menagerie follows the current
// release), the suite compiles with 2.2.2 (Debian 12). So every element and attribute the
// route meets has a rule, and each rule names the MuJoCo version that introduced what it is
// about (from MuJoCo's changelog; "2.2.2" for what 2.2.2 itself reads):
//   - keep:   passed to MuJoCo 2.2.2, which reads it as current MuJoCo does; it can change the
//             kinematic tree, a joint's range or zero, a mass, an inertia or an armature, or it
//             places a site (points and flanges may name sites);
//   - drop:   removed before compiling: it cannot change any of those (damping, friction,
//             contact and rendering settings, actuators, cameras, lights, ...); every dropped
//             item is listed, with counts, in ONE warning;
//   - read:   dropped, but read here first (a joint's actuatorfrcrange is its effort limit);
//   - refuse: an InputError: it could change those numbers and cannot be honoured (a <frame>
//             moves its children, shellinertia="true" changes a mass carried by a geom).
// Anything not in the tables (an attribute or element of a later MuJoCo release, or a typo)
// is refused naming it: the suite never guesses what an unknown attribute means.
//
// Defaults that changed: compiler/autolimits was added in 2.2.2 with the default "false" (a
// joint with a range and no `limited` is then a compile error) and has defaulted to "true"
// since 3.0.0. A file that states autolimits is read as it states; one that does not is read
// as current MuJoCo reads it (true), with a note saying so.
//
// Checks before MuJoCo (InputError "line N: <ELEMENT ...> ATTRIBUTE=...: expected ..."; the
// line is the user's file, and the reduced text keeps every element on its line, so MuJoCo's
// own messages name the user's lines too):
//   - at most kMaxMjcfBodies bodies, at most kMaxChainDepth nested (before anything is
//     compiled: MuJoCo 2.2.2's compile time grows quadratically with the body count);
//   - <inertial> mass finite in (0, kMaxLinkMass_kg], or 0 only with zero inertia;
//     diaginertia / fullinertia finite, principal moments >= 0 and the triangle inequality
//     (kInertiaTolerance), fullinertia positive definite (what 2.2.2 requires of it);
//   - geom mass finite in [0, kMaxLinkMass_kg], density finite in [0, kMaxDensity_kgm3];
//   - joint armature finite in [0, kMaxArmature] (in defaults too), ref finite;
//   - a geom that needs a file (mesh, height field) is dropped; refused if its body is moved
//     by a joint and takes its mass from its geoms (the link would be lighter than the file
//     says); a body welded to the world needs no mass, so its mesh geoms are simply dropped.

#include <map>
#include <string>
#include <string_view>
#include <vector>

namespace mrms {

// Bodies an MJCF robot may have: serial arms have ~10, a two-arm scene a few dozen.
inline constexpr int kMaxMjcfBodies = 1000;
// Geom density [kg/m^3]: the densest element (osmium) is 22,590; above 1e5 it is a unit error.
inline constexpr double kMaxDensity_kgm3 = 1e5;

enum class MjcfRule { kKeep, kDrop, kRead, kRefuse };

// One rule of the dialect: an attribute of an element (attribute empty: the element itself).
// `context` is where the element sits: "compiler", "default" (inside <default>), "body"
// (inside <worldbody> or a <body>) or "mujoco" (a top-level section).
struct MjcfRuleEntry {
  std::string_view context;
  std::string_view element;
  std::string_view attribute;
  MjcfRule rule;
  std::string_view since;  // MuJoCo version that introduced it ("2.2.2": read by 2.2.2)
  std::string_view why;    // for drops and refusals: why it cannot matter, or cannot be honoured
};

// The rule for an element (attribute empty) or attribute in a context; nullptr if the dialect
// has none (the file is then refused).
const MjcfRuleEntry* mjcf_rule(std::string_view context, std::string_view element, std::string_view attribute);

// Every rule, for tests and documentation.
const std::vector<MjcfRuleEntry>& mjcf_rules();

// Joints an equality constraint of the file couples (the constraint is dropped: the metrics
// treat them as independent joints).
struct MjcfCoupling {
  std::string what;                 // e.g. "<joint joint1=\"a\" joint2=\"b\"> (line 190)"
  std::vector<std::string> joints;  // the joints it couples
};

struct ReducedMjcf {
  std::string text;                  // what MuJoCo 2.2.2 compiles; every element on its line of the file
  std::string model_name;            // <mujoco model=...>, "mjcf_robot" if none
  std::vector<std::string> warnings;  // the one list of what was dropped, and notes (autolimits)
  // Effort limit per joint name [Nm] or [N]: |gear| max|forcerange| of the force-limited
  // actuators on the joint (the largest), capped by the joint's actuatorfrcrange where it is
  // force-limited; joints without either have none (no torque clamping).
  std::map<std::string, double> effort_limits;
  std::vector<MjcfCoupling> couplings;
};

// Reduces an MJCF document (text of the user's file) as described above. Throws InputError
// ("line N: ...") for what is refused or out of range.
ReducedMjcf reduce_mjcf(const std::string& text);

}  // namespace mrms
