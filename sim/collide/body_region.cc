#include "sim/collide/body_region.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "src/common/errors.h"
#include "src/metrics/collision_force.h"
#include "src/common/number_format.h"

namespace mrms::collide {
namespace {

std::string vec(const Eigen::Vector3d& v) { return exact_number(v[0]) + " " + exact_number(v[1]) + " " + exact_number(v[2]); }

// orientation of L: z_L = -u, x_L any unit vector normal to it (horizontal where possible)
Eigen::Matrix3d surface_frame(const Eigen::Vector3d& u_W) {
  Eigen::Matrix3d R;
  R.col(2) = -u_W.normalized();
  const Eigen::Vector3d ref = std::abs(R.col(2).z()) < 0.9 ? Eigen::Vector3d::UnitZ() : Eigen::Vector3d::UnitX();
  R.col(0) = ref.cross(R.col(2)).normalized();
  R.col(1) = R.col(2).cross(R.col(0));
  return R;
}

// the region's mass sits behind the surface (a 0.1 m slab); its rotational inertia does
// not enter (the slide is its only motion)
constexpr double kSlabDepth_m = 0.1;
constexpr const char* kSkinColour = "0.93 0.74 0.62 0.6";

}  // namespace

const char* to_string(TargetKind k) {
  switch (k) {
    case TargetKind::kPendulum: return "pendulum";
    case TargetKind::kBodyRegion: return "body_region";
    case TargetKind::kBodyRegionClamped: return "body_region_clamped";
  }
  return "?";
}

TargetKind parse_target_kind(const std::string& text, const std::string& what) {
  for (TargetKind k : {TargetKind::kPendulum, TargetKind::kBodyRegion, TargetKind::kBodyRegionClamped})
    if (text == to_string(k)) return k;
  throw InputError(what + ": expected one of pendulum, body_region, body_region_clamped, got '" + text + "'");
}

CoverLawParams body_region_law(const BodyRegion& region) {
  CoverLawParams p;
  p.kind = CoverLawKind::kLinear;
  p.k_power = region.k_N_per_m;
  p.damping_s_per_m = 0.0;
  p.layer_correction = false;
  return p;
}

MjcfElement body_region_body(const BodyRegion& region, bool clamped, const Eigen::Vector3d& surface_W,
                             const Eigen::Vector3d& u_W) {
  const Eigen::Matrix3d R = surface_frame(u_W);
  const double m = region.m_kg, h = kRegionHalfWidth_m, d = 0.5 * kSlabDepth_m;
  // box inertia of the slab (it only needs to be a valid body: the slide does not rotate)
  const double ixx = m / 3.0 * (h * h + d * d), izz = m / 3.0 * (2.0 * h * h);
  MjcfElement body{"body", {{"name", "body_region"}, {"pos", vec(surface_W)}, {"xyaxes", vec(R.col(0)) + " " + vec(R.col(1))}}, {}};
  // the slide axis is -z_L = u: the region is pushed along the strike
  if (!clamped)
    body.children.push_back(MjcfElement{
        "joint", {{"name", "body_region_slide"}, {"type", "slide"}, {"axis", "0 0 -1"}, {"limited", "false"}, {"damping", "0"}}, {}});
  body.children.push_back(MjcfElement{
      "inertial", {{"pos", "0 0 " + exact_number(-d)}, {"mass", exact_number(m)}, {"diaginertia", exact_number(ixx) + " " + exact_number(ixx) + " " + exact_number(izz)}}, {}});
  body.children.push_back(MjcfElement{"geom",
                                      {{"name", "body_region"},
                                       {"type", "box"},
                                       {"size", exact_number(0.4 * h) + " " + exact_number(0.4 * h) + " " + exact_number(d)},
                                       {"pos", "0 0 " + exact_number(-d)},
                                       {"contype", "0"},
                                       {"conaffinity", "0"},
                                       {"rgba", kSkinColour}},
                                      {}});
  body.children.push_back(MjcfElement{"site", {{"name", "ft_site"}, {"pos", "0 0 0"}, {"size", "0.005"}}, {}});
  return body;
}

std::string body_region_body_xml(const BodyRegion& region, bool clamped, const Eigen::Vector3d& surface_W,
                                 const Eigen::Vector3d& u_W) {
  return write_mjcf(body_region_body(region, clamped, surface_W, u_W), 2);
}

std::vector<MjcfElement> body_region_weight(const BodyRegion& region, bool clamped, const Eigen::Vector3d& u_W,
                                            double gravity_mps2) {
  const double f = region.m_kg * gravity_mps2 * u_W.normalized().z();  // weight along -u is m g u_z
  if (clamped || f == 0.0) return {};
  // gain 0, affine bias (f, 0, 0): a constant joint force whatever ctrl holds
  return {MjcfElement{"actuator",
                      {},
                      {MjcfElement{"general",
                                   {{"name", "body_region_weight"},
                                    {"joint", "body_region_slide"},
                                    {"gainprm", "0"},
                                    {"biastype", "affine"},
                                    {"biasprm", exact_number(f) + " 0 0"}},
                                   {}}}}};
}

std::string body_region_weight_xml(const BodyRegion& region, bool clamped, const Eigen::Vector3d& u_W,
                                   double gravity_mps2) {
  return write_mjcf(body_region_weight(region, clamped, u_W, gravity_mps2), 1);
}

CoverContactGeometry body_region_contact(int impactor_body, const Eigen::Vector3d& sphere_centre_B,
                                         double sphere_radius_m, int region_body) {
  CoverContactGeometry g;
  g.impactor_body = impactor_body;
  g.sphere_centre_B = sphere_centre_B;
  g.sphere_radius_m = sphere_radius_m;
  g.plate_body = region_body;
  g.surface_point_P = Eigen::Vector3d::Zero();
  g.normal_out_P = Eigen::Vector3d::UnitZ();
  g.half_side_m = kRegionHalfWidth_m;
  return g;
}

double body_region_peak_free_N(const BodyRegion& region, double m_robot_kg, double v_mps) {
  return collision_force_N(m_robot_kg, region.m_kg, region.k_N_per_m, v_mps);
}

double body_region_peak_clamped_N(const BodyRegion& region, double m_robot_kg, double v_mps) {
  return std::sqrt(m_robot_kg * region.k_N_per_m) * v_mps;
}

}  // namespace mrms::collide
