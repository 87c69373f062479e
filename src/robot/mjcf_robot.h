#pragma once
// MJCF -> the robot's body tree (RobotMjcf, as urdf_to_mjcf.h makes from a URDF): a robot
// described the way MuJoCo's users describe it. Links are the MJCF bodies and sites (the
// flange and points name a body or a site, like a URDF link), joints its hinge and slide
// joints.
//
// Route: the file is reduced to what MuJoCo 2.2.2 compiles for the metrics and checked
// (mjcf_dialect.h: the dialect of current MuJoCo read, every element and attribute kept,
// dropped and listed in one warning, read or refused; masses, inertias, armature and ref
// checked with the line of the user's file; no files are read), compiled by MuJoCo (which
// applies the file's <default> classes and <compiler> settings: degrees, euler sequences,
// geom-derived inertia; its messages name the user's lines), checked, and written back as
// canonical MJCF from the compiled model (positions, quaternions, principal inertias, the
// joints' ref; radians). So the robot the metrics see is exactly what MuJoCo compiled from
// the file. Locked joints (MjcfOptions::locked_joints) are folded into their body's pose at
// their value, as MuJoCo would place the body there.
//
// What the compiled robot must satisfy (else InputError naming the body or joint):
//   - a fixed base: hinge and slide joints only (no free or ball joints), at least one left
//     after locking;
//   - every body and joint named (names are what points, flanges and trajectories use),
//     non-empty UTF-8, unique; a named site not named like a body;
//   - bodies within kMaxLength_m of their parent, masses finite in [0, kMaxLinkMass_kg],
//     inertias finite; a body moved by a joint must carry mass (MuJoCo's own check);
//   - joint ranges lower < upper where limited, armature in [0, kMaxArmature] (the joint's
//     own is kept and the armature option added to it), ref within kMaxJointValue.
// Joint effort limits are not part of MJCF 2.2.2 joints: they are read from the actuators on
// the joint and the joint's actuatorfrcrange (mjcf_dialect.h; 0, unknown, without either).
// Velocity limits are 0 (unknown). Joints the file couples by equality constraints (which
// are dropped) are named in a warning, so that a user knows to lock them.

#include <string>

#include "src/robot/urdf_to_mjcf.h"

namespace mrms {

// True when the text's first element is <mujoco> (after an XML declaration, comments,
// whitespace): the file is MJCF, not URDF.
bool looks_like_mjcf(const std::string& text);

// The body tree of an MJCF robot in the requested form (options.form: scene form with its
// primitive geoms, or dynamics form without geoms). drop_links names bodies whose subtrees
// are removed, locked_joints joints held at a value; name_prefix is not supported
// (InputError if set).
RobotMjcf mjcf_to_robot_mjcf(const std::string& mjcf_text, const MjcfOptions& options);

// A standalone MJCF document of the robot (standalone_mjcf) with one force-limited motor per
// joint that has an effort limit, so that the MJCF route reads the limits back.
std::string export_robot_mjcf(const RobotMjcf& robot);

}  // namespace mrms
