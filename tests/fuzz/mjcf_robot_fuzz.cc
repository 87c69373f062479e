// Fuzz target: the MJCF robot route (src/robot/mjcf_robot): XML checks, the reduction to
// the arm, MuJoCo's compiler, the checks of the compiled tree, both model forms, and the
// export. The input is the text of an MJCF file.
//
// One more rule than the others: a file the route accepts, exported (export_robot_mjcf, what
// `mrm --save-mjcf` writes) and read again must be accepted again, with the same joints and
// the same total mass. A failure there means `mrm --save-mjcf` can write a robot that the
// suite itself refuses or reads differently.
#include <stdexcept>

#include "src/robot/mjcf_robot.h"
#include "src/robot/mujoco_adapter.h"
#include "tests/fuzz/fuzz_target.h"

namespace mrms::fuzz {

bool fuzz_one(const std::string& input) {
  // MuJoCo's default error handler waits for Enter; ours exits with status 3, which the
  // fuzzer reports (a MuJoCo error on a user's file must be a clean InputError instead)
  install_mujoco_handlers();
  if (!looks_like_mjcf(input)) return false;  // the robot loader takes the URDF route then
  MjcfOptions options;
  options.form = MjcfForm::kDynamics;
  const RobotMjcf dynamics = mjcf_to_robot_mjcf(input, options);
  options.form = MjcfForm::kScene;
  const RobotMjcf scene = mjcf_to_robot_mjcf(input, options);
  if (scene.joints.size() != dynamics.joints.size()) throw std::logic_error("the two forms have different joints");
  const std::string exported = export_robot_mjcf(scene);
  RobotMjcf again;
  try {
    again = mjcf_to_robot_mjcf(exported, options);
  } catch (const InputError& e) {
    throw std::logic_error(std::string("an accepted robot, exported, is refused: ") + e.what());
  }
  if (again.joints.size() != scene.joints.size()) throw std::logic_error("the exported robot has other joints");
  for (std::size_t j = 0; j < again.joints.size(); ++j) {
    const JointInfo &a = again.joints[j], &b = scene.joints[j];
    if (a.name != b.name || a.prismatic != b.prismatic || a.limited != b.limited || a.lower != b.lower ||
        a.upper != b.upper || a.effort_limit != b.effort_limit)
      throw std::logic_error("the exported robot's joint '" + b.name + "' reads back differently");
  }
  if (again.total_mass_kg != scene.total_mass_kg) throw std::logic_error("the exported robot's mass reads back differently");
  return true;
}

}  // namespace mrms::fuzz
