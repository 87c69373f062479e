#pragma once
// The struck human body region as a collision target: the two-body model of ISO/TS 15066
// Annex A. The region is its effective mass m_H, free to move along the contact normal,
// behind its effective spring k_H (linear, physical units N/m, a function of the
// compression alone: the same law whatever strikes it). Clamped variant: the region backed
// by a fixed wall (it cannot move away; the quasi-static case of the standard).
//
// Frames: L the region's surface frame, origin at the surface point the striking point
// touches at the contact posture, z_L = -u_W out of the body (as the pendulum's plate).

#include <Eigen/Core>
#include <string>
#include <vector>

#include "sim/collide/cover_contact.h"
#include "sim/collide/cover_law.h"
#include "src/metrics/iso15066.h"
#include "src/robot/mjcf_element.h"

namespace mrms::collide {

// What the robot strikes in a replay.
enum class TargetKind {
  kPendulum,           // the paper's pendulum rig (pendulum_rig.h)
  kBodyRegion,         // ISO/TS 15066 region, free along the normal
  kBodyRegionClamped,  // the same region backed by a fixed wall
};

struct TargetConfig {
  TargetKind kind{TargetKind::kPendulum};
  std::string region{"chest"};  // iso15066_body_region key (body-region kinds only)
};

const char* to_string(TargetKind k);
// "pendulum", "body_region" or "body_region_clamped"; throws InputError naming `what`.
TargetKind parse_target_kind(const std::string& text, const std::string& what);
inline bool is_body_region(TargetKind k) { return k != TargetKind::kPendulum; }

// The region's contact law: linear spring k_H, undamped (Annex A's model has no damping).
CoverLawParams body_region_law(const BodyRegion& region);

// Lateral half-width of the region's contact surface [m]: the law holds over a patch far
// wider than any striking sphere's lateral drift during a contact.
inline constexpr double kRegionHalfWidth_m = 0.25;

// The region body placed with its surface point at surface_W and its normal along -u_W
// (z_L = -u_W): body "body_region" (a slide joint "body_region_slide" along u_W when free,
// none when clamped), mass m_H, a site "ft_site" at the surface, one visual geom that takes
// no MuJoCo contact.
MjcfElement body_region_body(const BodyRegion& region, bool clamped, const Eigen::Vector3d& surface_W,
                             const Eigen::Vector3d& u_W);
// body_region_body as MJCF text, indented for a <worldbody>.
std::string body_region_body_xml(const BodyRegion& region, bool clamped, const Eigen::Vector3d& surface_W,
                                 const Eigen::Vector3d& u_W);

// The <actuator> element that holds a free region's weight along its slide (a constant
// force m_H g u_z: the standard's region moves only through the contact, and a slide with
// a vertical component would otherwise fall). Empty for a clamped region or a horizontal u.
std::vector<MjcfElement> body_region_weight(const BodyRegion& region, bool clamped, const Eigen::Vector3d& u_W,
                                            double gravity_mps2);
// body_region_weight as MJCF text ("" when there is none).
std::string body_region_weight_xml(const BodyRegion& region, bool clamped, const Eigen::Vector3d& u_W,
                                   double gravity_mps2);

// Contact geometry of a striking sphere against the region surface (body region_body).
CoverContactGeometry body_region_contact(int impactor_body, const Eigen::Vector3d& sphere_centre_B,
                                         double sphere_radius_m, int region_body);

// Analytic peaks of the linear two-body model [N] for a free striker of mass m_robot_kg
// closing at v_mps: free region F = v sqrt(mu k), mu the reduced mass (eq. 16); clamped
// F = v sqrt(m_robot k) (the region's mass does not move).
double body_region_peak_free_N(const BodyRegion& region, double m_robot_kg, double v_mps);
double body_region_peak_clamped_N(const BodyRegion& region, double m_robot_kg, double v_mps);

}  // namespace mrms::collide
