#pragma once
// The ranges of the experiment file's numbers that the studies set (sim/studies/unknowns.h),
// declared once: the file's reader (experiment_config.cc) checks each key with its range,
// and every route that puts a value into a loaded config (--synthetic values, fitted
// values, documented unknowns ranges) checks the value with the same declaration. The
// reasons for each range are listed in experiment_config.h.

#include <string>

#include "src/robot/urdf_to_mjcf.h"  // kMaxArmature: the one armature range of the suite

namespace mrms::collide {

// The range of one number of the experiment file, declared once: the file's reader checks
// the key with it, and every route that puts a value into a loaded config (the studies'
// --synthetic values, fitted values, documented unknowns ranges) checks it with the same
// declaration, so no command-line value reaches the rig that the file would refuse.
struct KeyRange {
  const char* key;   // its path in the file, e.g. "rig.plate.mass_kg"
  double lo, hi;     // inclusive
  const char* unit;  // for messages ("kg"; "" for a factor)
};

// Throws InputError "WHAT = x: expected a value in [lo, hi] unit (the range of KEY in the
// experiment file)" unless x is finite and in [lo, hi].
void check_key_range(const KeyRange& r, double x, const std::string& what);

// The keys the studies set (sim/studies/unknowns.h), with the ranges experiment_config.h lists.
namespace key_ranges {
inline constexpr double kMinMassKg = 1e-3;
inline constexpr double kMaxRigMassKg = 50.0;
inline constexpr KeyRange kArmature{"robot.armature_kgm2", 0.0, kMaxArmature, "kg m^2"};
inline constexpr KeyRange kTcpOffset{"robot.tcp_offset_m[*]", -1.0, 1.0, "m"};
inline constexpr KeyRange kImpactorRadius{"strike.impactor_radius_m", 1e-3, 0.1, "m"};
inline constexpr KeyRange kPendulumLength{"rig.pendulum.length_m", 0.05, 5.0, "m"};
inline constexpr KeyRange kArmMass{"rig.pendulum.arm_mass_kg", kMinMassKg, kMaxRigMassKg, "kg"};
inline constexpr KeyRange kSensorMass{"rig.pendulum.sensor_mass_kg", kMinMassKg, kMaxRigMassKg, "kg"};
inline constexpr KeyRange kPlateMass{"rig.plate.mass_kg", kMinMassKg, kMaxRigMassKg, "kg"};
inline constexpr KeyRange kCoverThickness{"rig.cover.thickness_m", 1e-4, 0.1, "m"};
inline constexpr KeyRange kModulusScale{"rig.cover.modulus_scale", 0.01, 100.0, ""};
inline constexpr KeyRange kCoverDamping{"rig.cover.damping_s_per_m", 0.0, 10.0, "s/m"};
inline constexpr KeyRange kControllerStiffness{"controller.stiffness_Nm_per_rad[*]", 0.0, 1e5, "Nm/rad"};
inline constexpr KeyRange kDampingRatio{"controller.damping_ratio", 0.0, 10.0, ""};
inline constexpr KeyRange kVelocity{"scenarios.*.velocity_mps", 1e-3, 2.0, "m/s"};
}  // namespace key_ranges

}  // namespace mrms::collide
