// Fuzz target: the trajectory reader of `mrm --trajectory` (sim/tools/trajectory_file) and
// the check it feeds (src/robot/trajectory_check) on the shipped Panda. The first byte picks
// the format (even: CSV, odd: YAML); the rest is the file's text.
//
// One more rule than the others: an accepted trajectory gives finite numbers for every
// sample (speed, limits; the MRM finite or +inf at a singular posture), so no NaN can pass
// for a slow motion. A non-finite number there is a finding.
#include <cmath>
#include <stdexcept>

#include "sim/tools/trajectory_file.h"
#include "src/metrics/iso15066.h"
#include "src/robot/mujoco_adapter.h"
#include "tests/fuzz/fuzz_target.h"

namespace mrms::fuzz {

bool fuzz_one(const std::string& input) {
  install_mujoco_handlers();
  static const Robot robot{RobotOptions{}};
  static const PointOfInterest tcp = robot.point("tcp");
  if (input.empty()) return false;
  const std::string text = input.substr(1);
  const JointTrajectory traj = (input[0] & 1) ? tools::parse_trajectory_yaml(text, "t.yaml", robot)
                                              : tools::parse_trajectory_csv(text, "t.csv", robot);
  std::vector<const BodyRegion*> regions;
  for (const BodyRegion& r : iso15066_body_regions()) regions.push_back(&r);
  const TrajectoryCheck c = check_trajectory(robot, tcp, traj, regions);
  for (size_t i = 0; i < c.t_s.size(); ++i) {
    if (!std::isfinite(c.speed_mps[i])) throw std::logic_error("accepted trajectory with a non-finite speed");
    if (std::isnan(c.mrm_kg[i]) || !(c.mrm_kg[i] > 0.0)) throw std::logic_error("accepted trajectory with a NaN MRM");
    for (const RegionTrack& r : c.regions)
      if (!std::isfinite(r.limit_mps[i]) || r.limit_mps[i] < 0.0)
        throw std::logic_error("accepted trajectory with a non-finite limit");
  }
  return true;
}

}  // namespace mrms::fuzz
