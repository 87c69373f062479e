#include "src/robot/self_motion.h"

#include <numbers>
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "src/common/errors.h"
#include "src/metrics/brent.h"

namespace mrms {
namespace {
// DH vs. URDF agreement required to trust the closed form on this robot. The shipped URDF
// writes pi/2 to 17 digits, so the two agree to round-off (~1e-12); 1e-7 leaves room for
// URDFs printed with fewer digits (1.570796327 is 2e-10 rad off) and still rejects any
// real difference in geometry (a different arm or TCP differs by millimetres)
constexpr double kModelTol = 1e-7;
// interval ends are refined until their bracket is 2 * 1e-14 rad wide (plus 4 eps |q7|):
// round-off of q7 itself
constexpr double kEndTol = 1e-14;
// a hidden extremum is searched to 1e-9 rad in q7: enough to see a sign change whose
// piece is wider than that, the refinement of its ends then goes to round-off
constexpr double kExtremumTol = 1e-9;

// signed angular distance of angle theta to the nearest limit of [lo, hi] on the circle:
// >= 0 inside (distance to the nearer limit), < 0 outside; continuous in theta
double joint_margin(double theta, double lo, double hi, double* fitted) {
  if (hi - lo >= 2.0 * std::numbers::pi) {
    if (fitted) *fitted = theta >= lo && theta <= hi ? theta : theta + 2.0 * std::numbers::pi * std::round((0.5 * (lo + hi) - theta) / (2.0 * std::numbers::pi));
    return std::numbers::pi;
  }
  const double v = lo + std::fmod(std::fmod(theta - lo, 2.0 * std::numbers::pi) + 2.0 * std::numbers::pi, 2.0 * std::numbers::pi);  // in [lo, lo + 2 pi)
  if (fitted) *fitted = v;
  if (v <= hi) return std::min(v - lo, hi - v);
  return -std::min(v - hi, lo + 2.0 * std::numbers::pi - v);
}

}  // namespace

const char* to_string(IntervalEnd end) {
  switch (end) {
    case IntervalEnd::kQ7Limit: return "q7_limit";
    case IntervalEnd::kJointLimit: return "joint_limit";
    case IntervalEnd::kBranchEnd: return "branch_end";
  }
  return "?";
}

PandaSelfMotion::PandaSelfMotion(const Robot& robot, const SelfMotionOptions& options) : options_(options) {
  if (options_.q7_samples < 2) {
    throw InputError("q7 samples: expected an integer >= 2, got " + std::to_string(options_.q7_samples));
  }
  if (!(options_.duplicate_tol_rad >= 0.0)) throw InputError("duplicate tolerance: expected >= 0 rad");
  if (options_.interval_refinement < 1 || options_.interval_refinement > 1000) {
    throw InputError("interval refinement: expected 1..1000, got " + std::to_string(options_.interval_refinement));
  }
  if (robot.dof() != 7 || robot.joints().size() != 7) {
    throw InputError("self-motion enumeration needs the 7-joint Panda, got a robot with " +
                     std::to_string(robot.dof()) + " degrees of freedom");
  }
  for (int i = 0; i < 7; ++i) {
    const JointInfo& j = robot.joints()[static_cast<size_t>(i)];
    if (j.prismatic) throw InputError("self-motion enumeration: joint '" + j.name + "' is prismatic, expected a hinge");
    lower_[i] = j.limited ? j.lower : -std::numbers::pi;
    upper_[i] = j.limited ? j.upper : std::numbers::pi;
  }
  if (!robot.tcp_offset_F())
    throw InputError("self-motion enumeration: robot '" + robot.options().urdf_path +
                     "' has no TCP offset of its own (only the shipped Panda has); give it (--tcp-offset x,y,z in the "
                     "flange frame, m; the Franka Hand's is 0,0,0.1034) and the flange (--flange LINK)");
  tcp_offset_F_ = *robot.tcp_offset_F();
  // the closed form is the Panda's: check the robot against it at a few postures
  RobotKinematics kin(robot);
  const PointOfInterest flange = robot.point("flange");
  const double test_q[3][7] = {{0, 0, 0, -1.5, 0, 1.5, 0},
                               {1.81, -1.76, -0.75, -2.43, -2.35, 1.86, -2.27},
                               {-0.7, 0.4, 1.1, -0.9, 2.0, 0.3, 1.2}};
  for (const auto& row : test_q) {
    const Vector7d q = Eigen::Map<const Vector7d>(row);
    kin.set_posture(q);
    const PoseError e = pose_error(kin.link_pose_W(flange), panda_flange_pose_W(dh_, q));
    if (e.position_m > kModelTol || e.rotation_rad > kModelTol) {
      throw InputError("self-motion enumeration: the robot's flange pose differs from the Panda DH model by " +
                       std::to_string(e.position_m) + " m / " + std::to_string(e.rotation_rad) +
                       " rad (more than 1e-7); the closed-form inverse kinematics supports the Panda only");
    }
  }
}

double PandaSelfMotion::q7_at(int index) const {
  const int n = options_.q7_samples;
  return lower_[6] + (upper_[6] - lower_[6]) * static_cast<double>(index) / static_cast<double>(n - 1);
}

Eigen::Isometry3d PandaSelfMotion::flange_pose_W(const EndEffectorPose& pose) const {
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.linear() = pose.R_WF;
  T.translation() = pose.p_tcp_W - pose.R_WF * tcp_offset_F_;
  return T;
}

bool PandaSelfMotion::fit_to_limits(Vector7d* q) const {
  for (int i = 0; i < 7; ++i) {
    bool found = false;
    for (const double shift : {0.0, 2.0 * std::numbers::pi, -2.0 * std::numbers::pi}) {
      const double v = (*q)[i] + shift;
      if (v >= lower_[i] && v <= upper_[i]) {
        (*q)[i] = v;
        found = true;
        break;
      }
    }
    if (!found) return false;
  }
  return true;
}

std::vector<SelfMotionConfiguration> PandaSelfMotion::solve_at_q7(const EndEffectorPose& pose, double q7) const {
  std::vector<SelfMotionConfiguration> out;
  for (const PandaIkSolution& s : panda_ik_fixed_q7(dh_, flange_pose_W(pose), q7)) {
    SelfMotionConfiguration c;
    c.q = s.q;
    c.branch = s.branch;
    if (!fit_to_limits(&c.q)) continue;
    bool duplicate = false;
    for (const auto& o : out) duplicate = duplicate || (o.q - c.q).cwiseAbs().maxCoeff() <= options_.duplicate_tol_rad;
    if (!duplicate) out.push_back(c);
  }
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.branch < b.branch; });
  return out;
}

std::vector<SelfMotionConfiguration> PandaSelfMotion::enumerate(const EndEffectorPose& pose) const {
  std::vector<SelfMotionConfiguration> out;
  for (int i = 0; i < options_.q7_samples; ++i) {
    for (SelfMotionConfiguration& c : solve_at_q7(pose, q7_at(i))) {
      c.q7_index = i;
      out.push_back(c);
    }
  }
  return out;
}

namespace {

// f of one branch from the closed form's output; the active constraint in *active
// (-1 existence, 0..5 joint), the fitted posture in *q, and every constraint's value in
// c[0] (existence), c[1 + j] (joint j's margin; NaN where the branch does not exist)
double feasibility_of(const PandaIkBranches& all, int branch, const Vector7d& lower, const Vector7d& upper,
                      Vector7d* q, int* active, double* c = nullptr) {
  const double e = all.existence(branch);
  if (active) *active = -1;
  if (c) {
    c[0] = e;
    for (int j = 0; j < 6; ++j) c[1 + j] = std::numeric_limits<double>::quiet_NaN();
  }
  if (e < 0.0) return e;
  if (!all.exists(branch)) return -1.0;  // unreachable: e >= 0 means the roots were computed
  double f = e;
  const Vector7d& raw = all.q[static_cast<size_t>(branch)];
  Vector7d fitted = raw;
  for (int j = 0; j < 6; ++j) {
    const double m = joint_margin(raw[j], lower[j], upper[j], &fitted[j]);
    if (c) c[1 + j] = m;
    if (m < f) {
      f = m;
      if (active) *active = j;
    }
  }
  if (q) *q = fitted;
  return f;
}

}  // namespace

double PandaSelfMotion::branch_feasibility(const Eigen::Isometry3d& T_WF, int branch, double q7, Vector7d* q) const {
  const PandaIkBranches all = panda_ik_branches(dh_, T_WF, q7);
  Vector7d fitted;
  const double f = feasibility_of(all, branch, lower_, upper_, &fitted, nullptr);
  if (q && f >= 0.0) *q = fitted;
  return f;
}

std::vector<SelfMotionInterval> PandaSelfMotion::intervals(const EndEffectorPose& pose) const {
  const Eigen::Isometry3d T_WF = flange_pose_W(pose);
  const double lo7 = lower_[6], hi7 = upper_[6];
  const int n = (options_.q7_samples - 1) * options_.interval_refinement + 1;
  struct Sample {
    double t, f;
    double c[7];  // the constraints (feasibility_of)
  };
  std::vector<std::vector<Sample>> samples(8);
  for (auto& s : samples) s.reserve(static_cast<size_t>(n) + 8);
  for (int k = 0; k < n; ++k) {
    const double t = k == n - 1 ? hi7 : lo7 + (hi7 - lo7) * static_cast<double>(k) / static_cast<double>(n - 1);
    const PandaIkBranches all = panda_ik_branches(dh_, T_WF, t);
    for (int b = 0; b < 8; ++b) {
      Sample smp{t, 0.0, {}};
      smp.f = feasibility_of(all, b, lower_, upper_, nullptr, nullptr, smp.c);
      samples[static_cast<size_t>(b)].push_back(smp);
    }
  }
  std::vector<SelfMotionInterval> out;
  for (int b = 0; b < 8; ++b) {
    const auto f = [&](double t) { return branch_feasibility(T_WF, b, t); };
    std::vector<Sample>& s = samples[static_cast<size_t>(b)];
    // hidden pieces: discrete maxima of f below 0, near 0; hidden gaps: discrete minima of
    // one constraint above 0, near 0 (a constraint that is not the active one at the
    // samples can still dip below 0 between them, so f's own samples need not show it)
    std::vector<Sample> extra;
    const auto search = [&](int k, int which) {  // which: -1 f (maximum), 0..6 constraint (minimum)
      const auto value = [&](const Sample& x) { return which < 0 ? x.f : x.c[which]; };
      const double fk = value(s[static_cast<size_t>(k)]);
      if (std::isnan(fk)) return;
      double fl = k > 0 ? value(s[static_cast<size_t>(k - 1)]) : fk;
      double fr = k < n - 1 ? value(s[static_cast<size_t>(k + 1)]) : fk;
      if (std::isnan(fl)) fl = fk;
      if (std::isnan(fr)) fr = fk;
      if (which < 0 ? !(fk < 0.0 && fk >= fl && fk >= fr) : !(fk >= 0.0 && fk <= fl && fk <= fr)) return;
      const double diff = std::max(std::abs(fk - fl), std::abs(fk - fr));
      if (std::abs(fk) > 4.0 * diff) return;  // too far from 0 for the cell's variation
      const double a = s[static_cast<size_t>(std::max(k - 1, 0))].t, c = s[static_cast<size_t>(std::min(k + 1, n - 1))].t;
      const double x0 = k == 0 || k == n - 1 ? 0.5 * (a + c) : s[static_cast<size_t>(k)].t;
      const auto objective = [&](double t) {
        const PandaIkBranches all = panda_ik_branches(dh_, T_WF, t);
        double cs[7];
        const double ft = feasibility_of(all, b, lower_, upper_, nullptr, nullptr, cs);
        if (which < 0) return -ft;
        return std::isnan(cs[which]) ? cs[0] : std::min(cs[0], cs[which]);
      };
      const BrentMinimum m = brent_minimise(objective, a, c, x0, kExtremumTol, 100);
      if ((which < 0 && -m.f >= 0.0) || (which >= 0 && m.f < 0.0)) {
        Sample smp{m.x, 0.0, {}};
        smp.f = feasibility_of(panda_ik_branches(dh_, T_WF, m.x), b, lower_, upper_, nullptr, nullptr, smp.c);
        extra.push_back(smp);
      }
    };
    for (int k = 0; k < n; ++k) {
      for (int which = -1; which < 7; ++which) search(k, which);
    }
    if (!extra.empty()) {
      s.insert(s.end(), extra.begin(), extra.end());
      std::sort(s.begin(), s.end(), [](const Sample& x, const Sample& y) { return x.t < y.t; });
    }
    // runs of samples with f >= 0, their ends refined
    const size_t m = s.size();
    for (size_t k = 0; k < m; ++k) {
      if (s[k].f < 0.0 || (k > 0 && s[k - 1].f >= 0.0)) continue;
      size_t e = k;
      while (e + 1 < m && s[e + 1].f >= 0.0) ++e;
      SelfMotionInterval iv;
      iv.branch = b;
      int active = -1;
      if (k == 0) {
        iv.q7_lo_rad = s[0].t;
      } else {
        iv.q7_lo_rad = brent_root(f, s[k - 1].t, s[k].t, s[k - 1].f, s[k].f, kEndTol).x_b;
      }
      if (e == m - 1) {
        iv.q7_hi_rad = s[m - 1].t;
      } else {
        iv.q7_hi_rad = brent_root(f, s[e].t, s[e + 1].t, s[e].f, s[e + 1].f, kEndTol).x_a;
      }
      PandaIkBranches all = panda_ik_branches(dh_, T_WF, iv.q7_lo_rad);
      feasibility_of(all, b, lower_, upper_, &iv.q_lo, &active);
      iv.lo_end = k == 0 ? IntervalEnd::kQ7Limit : active < 0 ? IntervalEnd::kBranchEnd : IntervalEnd::kJointLimit;
      iv.lo_joint = k == 0 ? -1 : active;
      all = panda_ik_branches(dh_, T_WF, iv.q7_hi_rad);
      feasibility_of(all, b, lower_, upper_, &iv.q_hi, &active);
      iv.hi_end = e == m - 1 ? IntervalEnd::kQ7Limit : active < 0 ? IntervalEnd::kBranchEnd : IntervalEnd::kJointLimit;
      iv.hi_joint = e == m - 1 ? -1 : active;
      out.push_back(iv);
      k = e;
    }
  }
  return out;
}

std::vector<SelfMotionConfiguration> PandaSelfMotion::sample_intervals(const EndEffectorPose& pose) const {
  const Eigen::Isometry3d T_WF = flange_pose_W(pose);
  std::vector<SelfMotionConfiguration> out;
  for (const SelfMotionInterval& iv : intervals(pose)) {
    out.push_back({iv.q_lo, -1, iv.branch});
    for (int i = 0; i < options_.q7_samples; ++i) {
      const double t = q7_at(i);
      SelfMotionConfiguration c;
      c.q7_index = i;
      c.branch = iv.branch;
      if (t > iv.q7_lo_rad && t < iv.q7_hi_rad && branch_feasibility(T_WF, iv.branch, t, &c.q) >= 0.0) out.push_back(c);
    }
    if (iv.q7_hi_rad > iv.q7_lo_rad) out.push_back({iv.q_hi, -1, iv.branch});
  }
  return out;
}

EndEffectorPose end_effector_pose(RobotKinematics& kin, const Eigen::VectorXd& q) {
  const Robot& robot = kin.robot();
  const PointOfInterest tcp = robot.point("tcp");
  kin.set_posture(q);
  EndEffectorPose pose;
  pose.p_tcp_W = kin.point_position_W(tcp);
  pose.R_WF = kin.link_pose_W(tcp).linear();
  return pose;
}

}  // namespace mrms
