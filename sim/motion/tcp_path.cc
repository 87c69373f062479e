#include "sim/motion/tcp_path.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "src/common/errors.h"

namespace mrms::motion {
namespace {

// Corners turning less than this are straight (no arc, no stop) [rad]: a 1e-9 rad kink
// moves the tangent by less than the IK's tolerance over any segment.
constexpr double kStraight_rad = 1e-9;
// A corner turning more than pi minus this reverses the path: no arc can round it [rad].
constexpr double kReversal_rad = 1e-6;

std::string wp(int k) { return "waypoints[" + std::to_string(k) + "]"; }

std::string mm(double m) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", 1e3 * m);
  return b;
}

// smoothstep sigma(tau) and its first two derivatives with respect to tau
void smoothstep5(double tau, double* f, double* df, double* ddf) {
  tau = std::clamp(tau, 0.0, 1.0);
  const double t2 = tau * tau;
  *f = t2 * tau * (10.0 - 15.0 * tau + 6.0 * t2);
  *df = 30.0 * t2 * (1.0 - 2.0 * tau + t2);
  *ddf = 60.0 * tau * (1.0 - 3.0 * tau + 2.0 * t2);
}

}  // namespace

TcpPath::TcpPath(const MotionTask& task) : orientation_(task.orientation) {
  const std::vector<Waypoint>& w = task.waypoints;
  const int m = static_cast<int>(w.size());
  if (m < 2) throw InputError(task.source + ": waypoints: expected at least 2");
  std::vector<double> seg_len(static_cast<size_t>(m - 1));
  std::vector<Eigen::Vector3d> dir(static_cast<size_t>(m - 1));
  for (int k = 0; k + 1 < m; ++k) {
    const Eigen::Vector3d d = w[static_cast<size_t>(k + 1)].p_tcp_W - w[static_cast<size_t>(k)].p_tcp_W;
    seg_len[static_cast<size_t>(k)] = d.norm();
    if (!(d.norm() >= kMinSegment_m))
      throw InputError(task.source + ": " + wp(k) + " and " + wp(k + 1) + ": a zero-length segment (" + mm(d.norm()) +
                       " mm apart); expected at least " + mm(kMinSegment_m) +
                       " mm of TCP travel (a pure reorientation is not a TCP path)");
    dir[static_cast<size_t>(k)] = d / d.norm();
  }
  // the blend at each interior corner (0: none), checked against its segments
  std::vector<double> blend(static_cast<size_t>(m), 0.0), turn(static_cast<size_t>(m), 0.0);
  for (int k = 1; k + 1 < m; ++k) {
    const double c = std::clamp(dir[static_cast<size_t>(k - 1)].dot(dir[static_cast<size_t>(k)]), -1.0, 1.0);
    turn[static_cast<size_t>(k)] = std::acos(c);
    const double b = w[static_cast<size_t>(k)].blend_m;
    if (turn[static_cast<size_t>(k)] < kStraight_rad || b == 0.0) continue;
    if (turn[static_cast<size_t>(k)] > M_PI - kReversal_rad)
      throw InputError(task.source + ": " + wp(k) + ": the path reverses there; no blend can round a reversal (set its "
                                                   "blend_m: 0 to stop at it)");
    blend[static_cast<size_t>(k)] = b;
  }
  for (int k = 0; k + 1 < m; ++k) {
    const double need = blend[static_cast<size_t>(k)] + blend[static_cast<size_t>(k + 1)];
    if (need > seg_len[static_cast<size_t>(k)])
      throw InputError(task.source + ": " + wp(k) + " to " + wp(k + 1) + ": the blends at their ends (" +
                       mm(blend[static_cast<size_t>(k)]) + " + " + mm(blend[static_cast<size_t>(k + 1)]) +
                       " mm) do not fit the segment (" + mm(seg_len[static_cast<size_t>(k)]) +
                       " mm); expected blend_m of two neighbouring waypoints to sum to at most their distance");
  }
  // pieces: the line from the previous corner's arc end to this corner's arc start, then the arc
  Eigen::Vector3d from = w.front().p_tcp_W;
  cumulative_.push_back(0.0);
  waypoint_s_.push_back(0.0);
  stops_.push_back(0.0);
  const auto add_line = [&](const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    const double len = (b - a).norm();
    if (len <= 0.0) return;
    Piece p;
    p.a = a;
    p.e1 = (b - a) / len;
    p.length_m = len;
    pieces_.push_back(p);
    cumulative_.push_back(cumulative_.back() + len);
  };
  for (int k = 1; k < m; ++k) {
    const Eigen::Vector3d& corner = w[static_cast<size_t>(k)].p_tcp_W;
    const double b = k + 1 < m ? blend[static_cast<size_t>(k)] : 0.0;
    if (b == 0.0) {
      add_line(from, corner);
      waypoint_s_.push_back(cumulative_.back());
      if (k + 1 < m && turn[static_cast<size_t>(k)] >= kStraight_rad) stops_.push_back(cumulative_.back());
      from = corner;
      continue;
    }
    const Eigen::Vector3d& d0 = dir[static_cast<size_t>(k - 1)];
    const Eigen::Vector3d& d1 = dir[static_cast<size_t>(k)];
    const double phi = turn[static_cast<size_t>(k)];
    const Eigen::Vector3d start = corner - b * d0;
    add_line(from, start);
    // arc tangent to d0 at start: centre along the in-plane normal towards d1
    const Eigen::Vector3d n_in = (d1 - d1.dot(d0) * d0).normalized();
    Piece arc;
    arc.arc = true;
    arc.radius_m = b / std::tan(0.5 * phi);
    arc.a = start + arc.radius_m * n_in;
    arc.e1 = -n_in;  // from the centre to the arc's start
    arc.e2 = d0;     // the direction of motion at the start
    arc.length_m = arc.radius_m * phi;
    pieces_.push_back(arc);
    waypoint_s_.push_back(cumulative_.back() + 0.5 * arc.length_m);
    cumulative_.push_back(cumulative_.back() + arc.length_m);
    from = corner + b * d1;
  }
  stops_.push_back(cumulative_.back());

  // orientation turns between consecutive waypoints
  R_first_ = w.front().R_WF;
  if (task.orientation == OrientationMode::kToolAxis) {
    // a representative orientation with z along the first tool axis
    const Eigen::Vector3d z = w.front().tool_axis_W;
    R_first_ = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), z).toRotationMatrix();
  }
  Eigen::Matrix3d R_k = R_first_;
  for (int k = 0; k + 1 < m; ++k) {
    Turn t;
    t.q_k = Eigen::Quaterniond(R_k);
    if (task.orientation == OrientationMode::kFixed) {
      const Eigen::AngleAxisd rel(R_k.transpose() * w[static_cast<size_t>(k + 1)].R_WF);
      t.angle_rad = rel.angle();
      t.axis_W = R_k * rel.axis();
      R_k = w[static_cast<size_t>(k + 1)].R_WF;
    } else {
      const Eigen::Vector3d z0 = w[static_cast<size_t>(k)].tool_axis_W, z1 = w[static_cast<size_t>(k + 1)].tool_axis_W;
      const Eigen::Vector3d n = z0.cross(z1);
      const double angle = std::atan2(n.norm(), z0.dot(z1));
      if (angle > M_PI - kReversal_rad)
        throw InputError(task.source + ": " + wp(k) + " to " + wp(k + 1) +
                         ": the tool axes point opposite ways; the turn between them has no defined axis (add a "
                         "waypoint in between)");
      t.angle_rad = angle;
      t.axis_W = n.norm() > 0.0 ? Eigen::Vector3d(n / n.norm()) : Eigen::Vector3d::UnitZ();
      R_k = Eigen::AngleAxisd(angle, t.axis_W).toRotationMatrix() * R_k;
    }
    turns_.push_back(t);
  }
}

PathPoint TcpPath::at(double s) const {
  PathPoint pt;
  s = std::clamp(s, 0.0, length_m());
  // position: the piece holding s
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  size_t i = static_cast<size_t>(std::max<std::ptrdiff_t>(0, (it - cumulative_.begin()) - 1));
  i = std::min(i, pieces_.size() - 1);
  const Piece& p = pieces_[i];
  const double l = s - cumulative_[i];
  if (!p.arc) {
    pt.p_W = p.a + l * p.e1;
    pt.dp_ds = p.e1;
  } else {
    const double th = l / p.radius_m;
    const Eigen::Vector3d r = std::cos(th) * p.e1 + std::sin(th) * p.e2;
    pt.p_W = p.a + p.radius_m * r;
    pt.dp_ds = -std::sin(th) * p.e1 + std::cos(th) * p.e2;
    pt.d2p_ds2 = -r / p.radius_m;
  }
  // orientation: the turn between the waypoints around s
  const auto wt = std::upper_bound(waypoint_s_.begin(), waypoint_s_.end(), s);
  size_t k = static_cast<size_t>(std::max<std::ptrdiff_t>(0, (wt - waypoint_s_.begin()) - 1));
  k = std::min(k, turns_.size() - 1);
  const Turn& t = turns_[k];
  const double span = waypoint_s_[k + 1] - waypoint_s_[k];
  double f = 0.0, df = 0.0, ddf = 0.0;
  smoothstep5((s - waypoint_s_[k]) / span, &f, &df, &ddf);
  pt.R_WF = Eigen::AngleAxisd(f * t.angle_rad, t.axis_W).toRotationMatrix() * t.q_k.toRotationMatrix();
  pt.tool_axis_W = pt.R_WF.col(2);
  pt.omega_W = t.axis_W * (t.angle_rad * df / span);
  pt.domega_W = t.axis_W * (t.angle_rad * ddf / (span * span));
  return pt;
}

std::string TcpPath::where(double s) const {
  const auto wt = std::upper_bound(waypoint_s_.begin(), waypoint_s_.end(), s);
  int k = static_cast<int>(std::max<std::ptrdiff_t>(0, (wt - waypoint_s_.begin()) - 1));
  k = std::min(k, waypoints() - 2);
  char b[96];
  std::snprintf(b, sizeof b, "s = %.4f m, between waypoints %d and %d", s, k, k + 1);
  return b;
}

}  // namespace mrms::motion
