#pragma once
// The database strategy's attractor (the paper's Sec. V: "the configurations from the
// database are utilized as attractive minima for redundancy resolution"), computed for the
// path's own poses with the exact manifold minimiser of the cube sweep
// (sim/workspace/manifold_minimum.h): at knots every database_knot_spacing_m along the path,
// the Panda's self-motion manifold as q7 intervals per IK branch and the MRM minimum of each.
//
// Continuity rule. The robot can reach by self-motion only the connected component of the
// manifold it is on: an interval joined to another branch's where their ends are one posture
// (a branch end, where two IK branches' roots merge, or q2 passing through 0, where the
// shoulder's two solutions swap labels: the manifold continues smoothly on the other
// branch), but not across a joint limit or the q7 range. So the attractor is a minimum of the component that holds
// the robot's posture (its IK branch and q7 identify the interval), never one that only a
// branch switch (a jump) could reach. Among that component's local MRM minima the attractor
// follows the one it followed at the knot before (the nearest in joint space), and moves to
// the component's lowest minimum only when that is lower by more than database_switch_fraction
// of the MRM: two nearly equal minima far apart along the self-motion would otherwise take
// turns as "the" minimum from knot to knot and drag the arm to and fro, which costs joint
// accelerations for nothing. Between knots the attractor is interpolated linearly in joint
// space (the pull is projected into the null space, so only its direction along the
// self-motion acts). Where the global minimum is out of reach, or the followed minimum is
// above it, a note says where and by how much (collect_notes).
//
// Panda only (the closed-form self-motion, src/robot/self_motion.h) and tasks that hold the
// full orientation (a 1-D self-motion per pose).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/motion/redundancy.h"
#include "sim/workspace/manifold_minimum.h"
#include "src/robot/self_motion.h"

namespace mrms::motion {

// One knot: the manifold at a path pose, its local MRM minima and its components.
struct AttractorKnot {
  double s_m{0.0};
  EndEffectorPose pose;
  std::vector<SelfMotionInterval> intervals;
  std::vector<workspace::ManifoldPoint> minima;  // every local MRM minimum
  std::vector<int> minimum_interval;             // per minimum: its interval
  std::vector<int> component;                    // per interval: its component id
  workspace::ManifoldPoint global_min;
};

class DatabaseAttractor {
 public:
  // Computes the knots (setup's path, grid and primary point). Throws InputError if the
  // setup's task is not a fixed-orientation task.
  DatabaseAttractor(RobotKinematics& kin, const PandaSelfMotion& self_motion, const ResolutionSetup& setup);

  // The posture the self-motion is drawn to at sample k with the robot at q there.
  Eigen::VectorXd target(RobotKinematics& kin, int k, const Eigen::VectorXd& q);
  // The strategy's start posture: the lowest local MRM minimum at the path's start that
  // keeps every joint at least half the limit margin from its limits (a minimum on a joint
  // limit, an interval end, leaves the path no room to move that joint outwards: the first
  // step could stop there), else the global minimum; branch -1 if the first pose has none.
  const workspace::ManifoldPoint& start() const { return start_; }
  // The MRM of the attractor at each sample the resolution asked for (NaN elsewhere) [kg].
  const std::vector<double>& attractor_mrm_kg() const { return attractor_mrm_; }
  // Where the global minimum lay on another component than the robot's.
  void collect_notes(std::vector<std::string>* notes) const;
  const std::vector<AttractorKnot>& knots() const { return knots_; }

 private:
  // the component of the robot's posture at knot j (-1: its branch has no interval there)
  int component_at(int j, int branch, double q7) const;
  // the attractor at knot j + 1 given the one at knot j and the robot's component there
  workspace::ManifoldPoint next_attractor(int j, int branch, double q7, const workspace::ManifoldPoint& from);

  const PandaSelfMotion* sm_;
  const ResolutionSetup* setup_;
  std::vector<AttractorKnot> knots_;
  std::vector<double> attractor_mrm_;
  workspace::ManifoldPoint start_;
  int span_{-1};                          // the knot span [j, j + 1] the attractor ends are for
  workspace::ManifoldPoint a_lo_, a_hi_;  // the attractor at its two knots
  Eigen::VectorXd last_target_;
  // what the notes report
  int switches_{0};
  std::vector<double> switch_s_;
  int unreachable_{0};          // knots where the global minimum was on another component
  double unreachable_gap_kg_{0.0};
  int above_global_{0};         // knots where the followed minimum was above the global one
  double above_gap_kg_{0.0};
};

}  // namespace mrms::motion
