#pragma once
// The q_max / q_min force ratio of Table I over the striking directions and points: in
// which direction (and at which point of the hand or flange) would the two postures differ
// as the paper measured?
//
// Directions: u_W(lat, lon) = (cos lat cos lon, cos lat sin lon, sin lat) in the robot base
// frame W; lat is the elevation above the base x-y plane, lon the azimuth from +x0 about
// +z0. Our default direction (strike.direction tool_z = +x0 at q_min and q_max) is (0, 0).
//
// How the rig is re-oriented for a direction u (pendulum_rig.h, unchanged): the strike uses
// strike.direction = u; the hinge stays horizontal and perpendicular to the horizontal part
// of u, the plate normal follows u (the cover faces the approaching point), and the pivot is
// placed so that the pendulum hangs at rest with the cover centre touching the striking
// point at the contact posture. So a direction turns the whole device about the vertical and
// tilts the plate in its swing plane; the robot approaches along u on a straight line.
//
// Which directions are physically possible (flags per direction and posture):
//   rig      |lat| <= max_elevation_deg: a pendulum on a horizontal hinge cannot be struck
//            from (nearly) above or below (build_rig refuses within 60 deg of vertical).
//   leading  the named striking point is what touches the cover first: no other robot
//            geometry (the URDF collision geoms at the contact posture, in the plate's
//            footprint) lies further along u than the point by more than
//            leading_tolerance_m. Away from the tool axis the fingers' edges or the hand's
//            side lead; lead_offset_m says how far from the named point that part is.
//   approach (simulated map only) the replay reached the cover: the approach path along u
//            is reachable from the contact posture (differential IK within the joint
//            limits), the contact speed and posture checks passed and no robot link
//            touched the pendulum's arm, load or sensor.
//
// The eq. (16) map evaluates, per direction, m_u = 1 / (u^T Lambda_v^-1 u) at both postures
// and the pendulum's effective mass for that orientation of the rig, and the force ratio of
// eq. (16) with the cover linearised energy-equivalently (predict_eq16, exactly as the
// Table I predictions). The simulated map replays all four Table I rows per direction with
// run_replay and the strike direction set to u.

#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "sim/collide/experiment_config.h"
#include "src/robot/robot.h"

#include "sim/studies/direction_map_config.h"

namespace mrms::studies {

// A direction of a grid.
struct MapDirection {
  int index{0};
  double lat_deg{0}, lon_deg{0};
  Eigen::Vector3d u_W{Eigen::Vector3d::UnitX()};
};
Eigen::Vector3d direction_from_lat_lon_deg(double lat_deg, double lon_deg);
// The whole sphere: n_lat cell-centred latitudes (odd: a row on the equator), n_lon
// longitudes -180 + j 360/n_lon (even: a column on +x0). Row-major, latitude outer.
std::vector<MapDirection> sphere_grid(int n_lat, int n_lon);
// The band |lat| <= max_lat_deg, cell-centred in latitude, longitudes as above.
std::vector<MapDirection> band_grid(int n_lat, int n_lon, double max_lat_deg);

// The two postures and scenarios a ratio is made of (high / low MRM posture, q_max / q_min,
// per scenario: posture_pairs). The map compares one pair in every scenario; throws
// InputError when no scenario has a pair or scenarios compare different pairs.
struct RatioRows {
  std::string low, high;                    // the postures (posture_pairs), "q_min" and "q_max"
  std::vector<std::string> scenarios;       // in the config's order, those with both postures
  std::vector<double> velocity_mps;         // per scenario
  std::vector<double> paper_ratio;          // per scenario: the paper's high / low force ratio
  std::string label(const std::string& slash = " / ") const { return high + slash + low; }  // "q_max / q_min"
};
RatioRows ratio_rows(const collide::ExperimentConfig& cfg);

// Where a direction stands for a posture: is the named point what strikes?
struct LeadCheck {
  double lead_gap_m{0};     // how far the front-most other geometry lies beyond the point along u (<= 0: none)
  double lead_offset_m{0};  // distance of that geometry's front point from the named point
  bool ok{false};           // lead_gap_m <= tolerance
};

// The robot's collision geometry at a posture, for the leading-point check of many
// directions (built once per posture and point).
class LeadingGeometry {
 public:
  LeadingGeometry(const collide::ExperimentConfig& cfg, const Robot& robot, const Eigen::VectorXd& q, const std::string& point);
  LeadCheck check(const Eigen::Vector3d& u_W, double tolerance_m) const;

 private:
  struct Box {  // every robot geom as an oriented box or a capsule-like swept sphere
    int type{0};
    Eigen::Vector3d c{Eigen::Vector3d::Zero()};
    Eigen::Matrix3d R{Eigen::Matrix3d::Identity()};
    Eigen::Vector3d size{Eigen::Vector3d::Zero()};
  };
  std::vector<Box> geoms_;
  Eigen::Vector3d p_W_{Eigen::Vector3d::Zero()};
  double footprint_m_{0};  // half diagonal of the plate
};

// One direction of the eq. (16) map.
struct Eq16MapRow {
  MapDirection dir;
  bool rig_ok{false};
  LeadCheck lead_min, lead_max;          // at q_min, q_max
  double m_u_min_kg{0}, m_u_max_kg{0};   // reflected mass along u
  double m_pendulum_kg{0};               // the rig's pendulum at the contact point along u (NaN outside the band)
  double linear_ratio_fixed{0};          // sqrt of the reduced-mass ratio with the +x0 pendulum mass (linear cover)
  std::vector<double> ratio;             // per scenario: eq. (16), cover linearised, this orientation's pendulum
};

struct Eq16Map {
  MapPoint point;
  RatioRows rows;
  double m_pendulum_x0_kg{0};  // the pendulum's effective mass for the default orientation
  std::vector<Eq16MapRow> cells;
  double wall_s{0};            // time of the evaluation (not written to result files)
  int rig_builds{0};
};

// The eq. (16) map of one point over dirs.
Eq16Map compute_eq16_map(const collide::ExperimentConfig& cfg, const Robot& robot, const MapPoint& point,
                         const std::vector<MapDirection>& dirs, double max_elevation_deg, double leading_tolerance_m);

// One replay of the simulated map.
struct SimCell {
  bool ran{false};        // the replay ran (false: refused, see status)
  bool ok{false};         // contact, speed/posture checks passed, separated, no robot-pendulum contact
  double peak_300hz_N{NAN}, peak_full_N{NAN}, predicted_mu_N{NAN};
  double m_u_kg{NAN}, m_pendulum_kg{NAN};
  std::string status;     // "ok" or why not
};

// One direction of the simulated map: the four Table I rows.
struct SimMapRow {
  MapDirection dir;
  bool rig_ok{false};
  LeadCheck lead_min, lead_max;
  std::vector<SimCell> q_min, q_max;  // per scenario
};

struct SimMapOptions {
  int threads{1};
  int shard{1}, shard_count{1};
  bool progress{false};
};

// Replays the shard's directions of dirs (all four rows each), on options.threads threads;
// each replay writes its own slot, so the result does not depend on the thread count.
std::vector<SimMapRow> compute_sim_map(const collide::ExperimentConfig& cfg, const Robot& robot, const DirectionMapConfig& mc,
                                       const std::vector<MapDirection>& dirs, const SimMapOptions& options);


// The verdict of a map: per scenario the largest ratio and where; the directions that
// reproduce both measured ratios within the tolerance.
struct MapVerdict {
  std::string what;                      // e.g. "eq. (16), point tcp, rig and leading checks"
  int directions{0};                     // counted (feasible) directions
  std::vector<double> max_ratio;         // per scenario
  std::vector<MapDirection> argmax;      // per scenario
  std::vector<double> ratio_at_x0;       // per scenario, at the grid's +x0 cell (NaN if absent)
  std::vector<MapDirection> matches;     // both ratios within tolerance
};
// values[i][s]: ratio of direction i in scenario s; feasible[i]: counted.
MapVerdict map_verdict(const std::string& what, const std::vector<MapDirection>& dirs,
                       const std::vector<std::vector<double>>& values, const std::vector<bool>& feasible,
                       const RatioRows& rr, double tolerance);

}  // namespace mrms::studies
