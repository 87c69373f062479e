#pragma once
// MJCF -> the robot's body tree (RobotMjcf, as urdf_to_mjcf.h makes from a URDF): a robot
// described the way MuJoCo's users describe it. Links are the MJCF bodies (the flange and
// points name a body, like a URDF link), joints its hinge and slide joints.
//
// Route: the text is checked as XML, reduced to what describes the arm's kinematics and
// inertia (no files are read: <include> is refused; <asset>, mesh and height-field geoms,
// materials, actuators, sensors, tendons, equalities, contacts, keyframes are dropped with
// a warning each), compiled by MuJoCo (which applies the file's <default> classes and
// <compiler> settings: degrees, euler sequences, geom-derived inertia), checked, and
// written back as canonical MJCF from the compiled model (positions, quaternions, principal
// inertias; radians). So the robot the metrics see is exactly what MuJoCo compiled from
// the file.
//
// What an MJCF robot must satisfy (else InputError naming the element, body or joint):
//   - well-formed XML nested at most 100 levels, root <mujoco>, no <include>;
//   - a fixed base: hinge and slide joints only (no free or ball joints), at least one;
//   - every body and joint named (names are what points, flanges and trajectories use),
//     non-empty UTF-8, unique;
//   - bodies within kMaxLength_m of their parent, masses finite in [0, kMaxLinkMass_kg],
//     inertias finite, at most kMaxChainDepth bodies deep; a body moved by a joint must
//     carry mass (MuJoCo's own check, reported with its message);
//   - joint ranges lower < upper where limited; the joint's own armature is kept and the
//     armature option added to it.
// Joint effort limits are not part of MJCF 2.2.2 joints: a joint's effort limit is read from
// the <actuator> section instead, |gear| max(|forcerange|) of a force-limited <motor> or
// <general> actuator on the joint (0, unknown, without one). Velocity limits are 0 (unknown).

#include <string>

#include "src/robot/urdf_to_mjcf.h"

namespace mrms {

// True when the text's first element is <mujoco> (after an XML declaration, comments,
// whitespace): the file is MJCF, not URDF.
bool looks_like_mjcf(const std::string& text);

// The body tree of an MJCF robot in the requested form (options.form: scene form with its
// primitive geoms, or dynamics form without geoms). drop_links names bodies whose subtrees
// are removed; name_prefix is not supported (InputError if set).
RobotMjcf mjcf_to_robot_mjcf(const std::string& mjcf_text, const MjcfOptions& options);

// A standalone MJCF document of the robot (standalone_mjcf) with one force-limited motor per
// joint that has an effort limit, so that the MJCF route reads the limits back.
std::string export_robot_mjcf(const RobotMjcf& robot);

}  // namespace mrms
