#pragma once
// Closing the loop, route 3: the executed motion (motion_execution.h) struck. At sampled
// instants - the tightest margins of executed speed to limit, and instants evenly spaced in
// time - the ISO/TS 15066 body-region rig of `collide check` (sim/collide/body_region_rig.h,
// the strike check of sim/safety/strike_check.h: the Table I replay's controller, approach
// and robot physics) is struck at that instant's posture, along that point's executed
// direction of motion, at its executed speed plus the human's speed (the relative speed of
// ISO/TS 15066), in the region whose limit is the strictest there. The simulated peak is set
// against the region's permissible transient force.
//
// A strike is a finding when the plan called it safe by eq. (16) (the Annex A two-body
// peak with m_u at that speed within the limit) and the simulation exceeds the limit: the
// controller keeps pushing along the commanded path during the contact (README, "What the
// simulation says"). For each finding the largest speed the simulation passes at that
// posture and direction is found by bisection (find_vmax), and the margin a planner would
// need is its ratio to eq. (16)'s limit there.

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/collide/experiment_config.h"
#include "sim/safety/strike_check.h"
#include "sim/safety/vmax_search.h"
#include "sim/motion/motion_execution.h"
#include "sim/motion/motion_planner.h"

namespace mrms::motion {

struct StrikeSelection {
  int tightest{3};              // instants of the smallest margin (executed speed / limit highest)
  int evenly_spaced{3};         // instants evenly spaced over the motion's duration
  double min_speed_mps{0.05};   // slower instants are not struck (a strike needs an approach)
  double min_separation_s{0.05};  // two struck instants at least this far apart [s]
  bool vmax_for_findings{true};   // bisect the simulated safe speed of each finding
};

struct MotionStrike {
  std::string why;          // "tightest margin" or "evenly spaced"
  double t_s{0.0};
  int point{-1}, region{-1};  // the point of interest and the plan's region index
  Eigen::VectorXd q;        // executed posture
  Eigen::Vector3d u_W{Eigen::Vector3d::Zero()};  // executed direction of motion of the point
  double robot_speed_mps{0.0};   // executed speed of the point
  double strike_speed_mps{0.0};  // + the human's speed
  double plan_limit_mps{0.0};    // the plan's limit there (robot speed, human speed subtracted)
  bool struck{false};
  std::string skipped;           // !struck: why (e.g. the rig's approach leaves the joint limits)
  safety::RegionCheck check;    // struck: the simulated strike
  bool eq16_safe{false};         // eq. (16) with m_u within the limit at strike_speed
  bool finding{false};           // eq16_safe and the simulation fails
  bool have_vmax{false};
  safety::VmaxResult vmax;      // findings: the simulated largest safe speed
  double needed_fraction{1.0};   // findings: v_sim / v_eq16(m_u): the fraction of eq. (16)'s limit that is safe
};

// Strikes one executed strategy. cfg: the experiment of the strike rig (its target and
// strike sections are set per strike).
std::vector<MotionStrike> strike_motion(const collide::ExperimentConfig& cfg, const Robot& robot, const MotionPlan& plan,
                                        const ExecutionResult& executed, const StrikeSelection& selection);

}  // namespace mrms::motion
