// Tests src/robot/mjcf_dialect.h: every rule of the dialect table against the MuJoCo 2.2.2
// the suite links (an attribute said to be 2.2.2's is read by it, one said to be later is
// not), each kind of rule on a file (kept, dropped and listed once, read, refused naming line
// and attribute), the checks of masses, inertias and armature before compiling, the body
// bound, the user's lines in MuJoCo's own messages, autolimits, welded bodies, effort limits
// through default classes, couplings, and the exact diagonalisation of fullinertia.
#include "src/robot/mjcf_dialect.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <set>
#include <string>

#include "src/common/errors.h"
#include "src/metrics/symmetric_eigen3.h"
#include "src/robot/mjcf_robot.h"
#include "src/robot/mujoco_adapter.h"

namespace mrms {
namespace {

// MuJoCo 2.2.2's verdict on a document: "" if it compiles, else its message
std::string mujoco_error(const std::string& xml) {
  try {
    load_model_from_xml(xml);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// A document that puts `element` (attribute="value") where `context` says
std::string placed(std::string_view context, std::string_view element, std::string_view attribute) {
  const std::string a = attribute.empty() ? "" : " " + std::string(attribute) + "=\"zz\"";
  const std::string e = "<" + std::string(element) + a + "/>";
  if (context == "mujoco") return element == "mujoco" ? "<mujoco" + a + "/>" : "<mujoco>" + e + "</mujoco>";
  if (context == "compiler")
    return element == "compiler" ? "<mujoco>" + e + "</mujoco>" : "<mujoco><compiler>" + e + "</compiler></mujoco>";
  if (context == "default") return "<mujoco><default>" + e + "</default></mujoco>";
  return "<mujoco><worldbody><body>" + e + "</body></worldbody></mujoco>";  // "body"
}

TEST(MjcfDialectTest, EveryRuleNamesWhatMujoco222ReadsAndWhatCameLater) {
  int checked = 0;
  for (const MjcfRuleEntry& r : mjcf_rules()) {
    const std::string xml = placed(r.context, r.element, r.attribute);
    const std::string error = mujoco_error(xml);
    const bool unknown = error.find("unrecognized attribute") != std::string::npos ||
                         error.find("unrecognized element") != std::string::npos;
    const std::string what = std::string(r.context) + " <" + std::string(r.element) + "> " + std::string(r.attribute);
    if (r.since == "2.2.2") {
      EXPECT_FALSE(unknown) << what << " is said to be MuJoCo 2.2.2's: " << error;
    } else {
      EXPECT_TRUE(unknown) << what << " is said to be later than 2.2.2 (" << r.since << "), but 2.2.2 reads it";
    }
    EXPECT_FALSE(r.rule != MjcfRule::kKeep && r.why.empty()) << what << ": a drop or refusal says why";
    ++checked;
  }
  EXPECT_GT(checked, 150);
  // the table is what the route follows: a kept attribute is read, a dropped one is not
  EXPECT_EQ(mjcf_rule("body", "joint", "armature")->rule, MjcfRule::kKeep);
  EXPECT_EQ(mjcf_rule("body", "joint", "actuatorfrcrange")->rule, MjcfRule::kRead);
  EXPECT_EQ(mjcf_rule("body", "frame", "")->rule, MjcfRule::kRefuse);
  EXPECT_EQ(mjcf_rule("body", "joint", "no_such_attribute"), nullptr);
}

// A two-link arm in the style of current Menagerie files (classes, actuator defaults with
// later attributes, a camera with resolution, actuatorfrcrange, autolimits unstated, a mesh
// on the base, which is welded to the world and has no inertial)
const char* kArm = R"(<mujoco model="styled">
  <compiler angle="radian" meshdir="assets"/>
  <option integrator="implicitfast"/>
  <default>
    <default class="arm">
      <joint axis="0 0 1" armature="0.1" damping="2" frictionloss="0.5" actuatorfrcrange="-40 40"/>
      <position kp="100" kv="10" inheritrange="1"/>
      <general forcerange="-30 30"/>
      <geom group="3" contype="1"/>
      <site size="0.01" rgba="1 0 0 1"/>
    </default>
  </default>
  <asset><mesh name="base" file="base.stl"/></asset>
  <worldbody>
    <light pos="0 0 2"/>
    <body name="base" childclass="arm">
      <geom type="mesh" mesh="base"/>
      <body name="l1" pos="0 0 0.1">
        <joint name="j1" range="-2 2"/>
        <inertial pos="0.2 0 0" mass="2" diaginertia="0.01 0.02 0.02"/>
        <geom type="capsule" fromto="0 0 0 0.4 0 0" size="0.03"/>
        <body name="l2" pos="0.4 0 0">
          <joint name="j2" range="-2.5 2.5" actuatorfrcrange="-10 10"/>
          <inertial pos="0.15 0 0" mass="1" fullinertia="0.002 0.003 0.0031 0.0004 0 0.0001"/>
          <camera name="c" pos="0 0 0.1" resolution="640 480"/>
          <site name="tool" pos="0.3 0 0" quat="1 0 1 0"/>
        </body>
      </body>
    </body>
  </worldbody>
  <actuator>
    <position class="arm" joint="j1"/>
    <position class="arm" joint="j2" forcerange="-50 50"/>
  </actuator>
</mujoco>
)";

std::string with(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

std::string error_of(const std::string& text) {
  try {
    MjcfOptions o;
    mjcf_to_robot_mjcf(text, o);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(MjcfDialectTest, AFileOfTodayIsReducedListingWhatWasDroppedOnce) {
  const ReducedMjcf r = reduce_mjcf(kArm);
  ASSERT_EQ(r.warnings.size(), 2u);
  const std::string& dropped = r.warnings[0];
  for (const char* item : {"<option>", "<asset>", "<actuator>", "<light>", "<camera>", "default <position>",
                           "default <general>", "joint damping", "joint frictionloss", "geom contype", "site rgba",
                           "joint actuatorfrcrange (MuJoCo 3.0.0; read as the effort limit) x2",
                           "1 geoms that need mesh or height-field files", "compiler meshdir"})
    EXPECT_NE(dropped.find(item), std::string::npos) << item << " in: " << dropped;
  EXPECT_NE(r.warnings[1].find("does not state compiler/autolimits"), std::string::npos) << r.warnings[1];
  // nothing of it reaches MuJoCo, every element stays on its line
  for (const char* gone : {"kv", "inheritrange", "resolution", "damping", "actuatorfrcrange", "<camera", "mesh"})
    EXPECT_EQ(r.text.find(gone), std::string::npos) << gone;
  EXPECT_NE(r.text.find("autolimits=\"true\""), std::string::npos);
  int line = 1;
  for (std::size_t i = 0; i < r.text.find("<body name=\"l2\""); ++i) line += r.text[i] == '\n';
  EXPECT_EQ(line, 22);  // as in kArm
  // effort limits: the joint's actuatorfrcrange caps the actuator's |gear| max|forcerange|
  // (the class's general forcerange counts for a position actuator: one actuator default
  // per class; with autolimits on, a range alone limits)
  EXPECT_EQ(r.effort_limits.at("j1"), 30.0);  // actuator 30 (class), joint 40 (class)
  EXPECT_EQ(r.effort_limits.at("j2"), 10.0);  // actuator 50 (own), joint 10 (own)
  // and the robot loads: joints limited by autolimits, the welded base needs no mass
  const RobotMjcf robot = mjcf_to_robot_mjcf(kArm, {});
  ASSERT_EQ(robot.joints.size(), 2u);
  EXPECT_TRUE(robot.joints[0].limited);
  EXPECT_EQ(robot.joints[1].upper, 2.5);
  EXPECT_EQ(robot.joints[0].armature_file, 0.1);
  EXPECT_EQ(robot.joints[0].effort_limit, 30.0);
  bool site = false;
  for (const LinkFrame& f : robot.links) site = site || (f.link == "tool" && f.body == "l2" && f.p_BL.x() == 0.3);
  EXPECT_TRUE(site) << "the site is a point";
}

TEST(MjcfDialectTest, AutolimitsIsReadAsTheFileStatesIt) {
  // stated true: no note
  EXPECT_EQ(reduce_mjcf(with(kArm, "meshdir=\"assets\"", "autolimits=\"true\"")).warnings.size(), 1u);
  // stated false: a range without `limited` is MuJoCo's own error, on the user's line
  const std::string e = error_of(with(kArm, "meshdir=\"assets\"", "autolimits=\"false\""));
  EXPECT_NE(e.find("joint has `range` but not `limited`"), std::string::npos) << e;
  EXPECT_NE(e.find("line = 19"), std::string::npos) << e;
  // a later compiler overrides an earlier one, as in MuJoCo
  const ReducedMjcf r = reduce_mjcf(with(kArm, "<option", "<compiler autolimits=\"false\"/><compiler autolimits=\"true\"/><option"));
  EXPECT_EQ(r.warnings.size(), 1u);
}

TEST(MjcfDialectTest, MujocosOwnMessagesNameTheLinesOfTheUsersFile) {
  const std::string e = error_of(with(kArm, "range=\"-2.5 2.5\"", "range=\"-2.5 2.5 3\""));
  EXPECT_NE(e.find("attribute 'range' has too much data"), std::string::npos) << e;
  EXPECT_NE(e.find("Element 'joint', line 23"), std::string::npos) << e;
  EXPECT_NE(e.find("lines as in the file"), std::string::npos) << e;
}

TEST(MjcfDialectTest, WhatCouldChangeTheNumbersAndCannotBeHonouredIsRefusedNamingIt) {
  struct Case {
    std::string what, from, to, message;
  };
  const std::vector<Case> cases = {
      {"an unknown attribute", "<joint name=\"j2\"", "<joint name=\"j2\" stiffnes=\"1\"",
       "line 23: <joint name=\"j2\"> stiffnes=\"1\": not an attribute of <joint>"},
      {"an attribute of a later MuJoCo the table does not know", "<body name=\"l2\" pos=\"0.4 0 0\">",
       "<body name=\"l2\" pos=\"0.4 0 0\" simple=\"true\">", "line 22: <body name=\"l2\"> simple=\"true\": not an attribute"},
      {"a frame", "<site name=\"tool\"", "<frame pos=\"1 0 0\"/><site name=\"tool\"", "line 26: <frame>: refused: it moves"},
      {"a replicate", "<site name=\"tool\"", "<replicate count=\"2\"/><site name=\"tool\"", "<replicate>: refused"},
      {"an attach", "<site name=\"tool\"", "<attach model=\"m\"/><site name=\"tool\"", "<attach>: refused"},
      {"a composite", "<site name=\"tool\"", "<composite type=\"grid\" count=\"2 2 1\"/><site name=\"tool\"",
       "<composite>: refused: it generates bodies"},
      {"an include", "<option", "<include file=\"other.xml\"/><option", "line 3: <include>: refused"},
      {"an unknown section", "<option", "<world/><option", "line 3: <world>: not an MJCF section"},
      {"global coordinates", "meshdir=\"assets\"", "coordinate=\"global\"", "coordinate=\"global\": refused"},
      {"settotalmass", "meshdir=\"assets\"", "settotalmass=\"10\"", "settotalmass=\"10\": refused"},
      {"shellinertia on a geom carrying a moving link's mass", "<inertial pos=\"0.2 0 0\" mass=\"2\" diaginertia=\"0.01 0.02 0.02\"/>\n        <geom type=\"capsule\"",
       "<geom shellinertia=\"true\" type=\"capsule\"", "line 20: <geom> shellinertia=\"true\": refused"},
      {"a mesh carrying a moving link's mass", "<inertial pos=\"0.2 0 0\" mass=\"2\" diaginertia=\"0.01 0.02 0.02\"/>",
       "<geom type=\"mesh\" mesh=\"base\"/>", "line 20: <geom> mesh=\"base\": body 'l1' is moved by a joint"},
      // values, before MuJoCo (which compiles a negative mass as 0 and accepts a negative armature)
      {"a negative mass", "mass=\"1\"", "mass=\"-0.73\"", "line 24: <inertial> mass=\"-0.73\": expected a finite value in (0, 100000] kg"},
      {"a mass of 0 with an inertia", "mass=\"1\"", "mass=\"0\"", "line 24: <inertial> mass=\"0\": a body without mass has no inertia"},
      {"a mass beyond 1e5 kg", "mass=\"1\"", "mass=\"2e5\"", "mass=\"2e5\": expected a finite value"},
      {"a mass that is not a number", "mass=\"1\"", "mass=\"1kg\"", "mass=\"1kg\": expected numbers"},
      {"a NaN mass", "mass=\"1\"", "mass=\"nan\"", "mass=\"nan\": expected a finite value"},
      {"a triangle inequality violated", "diaginertia=\"0.01 0.02 0.02\"", "diaginertia=\"0.01 0.01 0.03\"",
       "line 20: <inertial> diaginertia=\"0.01 0.01 0.03\": not the inertia of a body"},
      {"a negative moment", "diaginertia=\"0.01 0.02 0.02\"", "diaginertia=\"-0.01 0.02 0.02\"", "not the inertia of a body"},
      {"a diaginertia of 2 numbers", "diaginertia=\"0.01 0.02 0.02\"", "diaginertia=\"0.01 0.02\"", "expected 3 numbers"},
      {"a full tensor that is not positive definite", "fullinertia=\"0.002 0.003 0.0031 0.0004 0 0.0001\"",
       "fullinertia=\"0.002 0.003 0.0031 0.004 0 0.0001\"", "line 24: <inertial> fullinertia="},
      {"a negative armature on a joint", "<joint name=\"j2\"", "<joint name=\"j2\" armature=\"-0.005\"",
       "line 23: <joint name=\"j2\"> armature=\"-0.005\": expected a rotor inertia"},
      {"a negative armature in a default", "armature=\"0.1\"", "armature=\"-5\"", "line 6: <joint> armature=\"-5\""},
      {"an armature beyond 1000", "armature=\"0.1\"", "armature=\"1e4\"", "armature=\"1e4\": expected a rotor inertia"},
      {"a negative geom mass", "size=\"0.03\"", "size=\"0.03\" mass=\"-1\"", "line 21: <geom> mass=\"-1\""},
      {"a negative density", "size=\"0.03\"", "size=\"0.03\" density=\"-1000\"", "<geom> density=\"-1000\""},
      {"a NaN ref", "<joint name=\"j2\"", "<joint name=\"j2\" ref=\"nan\"", "ref=\"nan\": expected a finite number"},
      {"a negative boundmass", "meshdir=\"assets\"", "boundmass=\"-1\"", "line 2: <compiler> boundmass=\"-1\""},
      // what would make the reading itself loop: a class nested in itself
      {"a repeated default class", "<site size", "<default class=\"arm\"/><site size",
       "line 10: <default> class=\"arm\": a default class of this name is defined twice"},
  };
  for (const Case& c : cases) {
    const std::string e = error_of(with(kArm, c.from, c.to));
    EXPECT_NE(e.find(c.message), std::string::npos) << c.what << ":\n" << e;
  }
}

TEST(MjcfDialectTest, ABodyWeldedToTheWorldNeedsNoMassAndADroppedShellInertiaIsHarmless) {
  // the base takes its mass from a mesh and is welded to the world: its mass cannot enter M
  EXPECT_EQ(error_of(kArm), "(accepted)");
  // shellinertia on a geom whose body states its inertia decides nothing
  EXPECT_EQ(error_of(with(kArm, "<geom type=\"capsule\"", "<geom shellinertia=\"true\" type=\"capsule\"")), "(accepted)");
  // fusestatic and discardvisual are forced off in every compiler
  const ReducedMjcf r = reduce_mjcf(with(kArm, "meshdir=\"assets\"", "fusestatic=\"true\" discardvisual=\"true\""));
  EXPECT_EQ(r.text.find("\"true\" discardvisual"), std::string::npos);
  EXPECT_NE(r.text.find("fusestatic=\"false\""), std::string::npos);
  EXPECT_NE(r.text.find("discardvisual=\"false\""), std::string::npos);
}

TEST(MjcfDialectTest, AHundredThousandBodiesAreRefusedBeforeAnythingIsCompiled) {
  std::string text = "<mujoco><worldbody>\n<!-- <body> in a comment is not a body -->\n";
  for (int i = 0; i < 100000; ++i)
    text += "<body name=\"b" + std::to_string(i) + "\"><joint name=\"j" + std::to_string(i) +
            "\"/><inertial pos=\"0 0 0\" mass=\"1\" diaginertia=\"1 1 1\"/></body>\n";
  text += "</worldbody></mujoco>\n";
  const auto t0 = std::chrono::steady_clock::now();
  const std::string e = error_of(text);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_NE(e.find("line 1003: <body>: more than 1000 bodies"), std::string::npos) << e;
  RecordProperty("refused_in_s", std::to_string(s));  // the bound is measured by the report, not asserted
  // 1000 bodies and bodies in comments are fine; 65 nested are not
  std::string nested = "<mujoco><worldbody>";
  for (int i = 0; i < 65; ++i) nested += "<body name=\"b" + std::to_string(i) + "\">";
  for (int i = 0; i < 65; ++i) nested += "</body>";
  EXPECT_NE(error_of(nested + "</worldbody></mujoco>").find("bodies nested 65 deep; expected at most 64"), std::string::npos);
}

TEST(MjcfDialectTest, JointsCoupledByEqualityConstraintsAreNamed) {
  const std::string coupled = with(kArm, "<actuator>",
                                   "<tendon><fixed name=\"t\"><joint joint=\"j1\" coef=\"1\"/></fixed></tendon>"
                                   "<equality><joint joint1=\"j1\" joint2=\"j2\"/><tendon tendon1=\"t\"/>"
                                   "<connect body1=\"l2\" body2=\"base\" anchor=\"0 0 0\"/>"
                                   "<joint joint1=\"j2\" active=\"false\"/></equality><actuator>");
  const ReducedMjcf r = reduce_mjcf(coupled);
  ASSERT_EQ(r.couplings.size(), 3u);  // the inactive one is not a coupling
  EXPECT_EQ(r.couplings[0].joints, (std::vector<std::string>{"j1", "j2"}));
  EXPECT_EQ(r.couplings[1].joints, (std::vector<std::string>{"j1"}));
  EXPECT_EQ(r.couplings[2].joints, (std::vector<std::string>{"j1", "j2"}));  // the loop l2 - base
  const RobotMjcf robot = mjcf_to_robot_mjcf(coupled, {});
  EXPECT_NE(robot.warnings.back().find("<joint joint1=\"j1\" joint2=\"j2\"> (line 31): j1, j2"), std::string::npos)
      << robot.warnings.back();
  // bodies of the same name around a closed chain (MuJoCo refuses them; reading them ends)
  const std::string twins = with(with(coupled, "<body name=\"l2\"", "<body name=\"l1\""), "body1=\"l2\"", "body1=\"l1\"");
  EXPECT_NE(error_of(twins).find("MuJoCo rejected the model"), std::string::npos) << error_of(twins);
  // locked joints are not named
  MjcfOptions o;
  o.locked_joints = {{"j1", 0.0}, {"j2", 0.0}};
  EXPECT_THROW(mjcf_to_robot_mjcf(coupled, o), InputError);  // nothing left to move
  o.locked_joints = {{"j2", 0.0}};
  const RobotMjcf one = mjcf_to_robot_mjcf(coupled, o);
  EXPECT_NE(one.warnings.back().find("joint2=\"j2\"> (line 31): j1;"), std::string::npos) << one.warnings.back();
  EXPECT_EQ(one.warnings.back().find(": j1, j2"), std::string::npos) << one.warnings.back();
}

TEST(MjcfDialectTest, AFullInertiaReachesMujocoDiagonalisedExactly) {
  const ReducedMjcf r = reduce_mjcf(kArm);
  EXPECT_EQ(r.text.find("fullinertia"), std::string::npos);
  const CompiledTree t = compile_tree(r.text);
  const CompiledBody& l2 = t.bodies[3];
  ASSERT_EQ(l2.name, "l2");
  // the compiled tensor R diag(I) R^T is the file's to round-off
  Eigen::Matrix3d I_file;
  I_file << 0.002, 0.0004, 0, 0.0004, 0.003, 0.0001, 0, 0.0001, 0.0031;
  const Eigen::Quaterniond q(l2.iquat[0], l2.iquat[1], l2.iquat[2], l2.iquat[3]);
  const Eigen::Matrix3d R = q.toRotationMatrix();
  const Eigen::Matrix3d I = R * Eigen::Vector3d(l2.inertia[0], l2.inertia[1], l2.inertia[2]).asDiagonal() * R.transpose();
  EXPECT_LE((I - I_file).cwiseAbs().maxCoeff(), 1e-17);
}

}  // namespace
}  // namespace mrms
