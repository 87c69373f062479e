// Example 4: a custom replay from an experiment file.
//
//   build/examples/04_custom_replay [EXPERIMENT.yaml]     (default: experiments/table1.yaml)
//
// Reads the experiment (pendulum, cover, controller, striking point), changes it in code -
// a softer cover, as a study of one unknown would - and strikes the pendulum once at q_max
// with 150 mm/s: peak forces of the simulation and of the emulated 300 Hz F/T sensor, and
// the eq. (16) prediction with the reflected mass along the direction of motion.

#include <cstdio>
#include <exception>

#include "sim/collide/experiment_config.h"
#include "sim/collide/replay.h"
#include "src/common/data_path.h"
#include "src/robot/mujoco_adapter.h"
#include "src/robot/robot.h"

int main(int argc, char** argv) {
  try {
    mrms::install_mujoco_handlers();
    const std::string path = argc > 1 ? argv[1] : mrms::data_file("experiments/table1.yaml").string();
    mrms::collide::ExperimentConfig cfg = mrms::collide::load_experiment(path);  // InputError names file and key
    cfg.cover.modulus_scale = 0.8;  // a 20 % softer cover than the one derived from 75 Shore A

    const mrms::Robot robot(cfg.robot);
    mrms::collide::ReplayOptions options;
    options.log_states = false;  // no clip: the snapshots for rendering are not needed
    const mrms::collide::ReplayResult r = mrms::collide::run_replay(cfg, robot, cfg.postures.at("q_max"), 0.15, options);

    std::printf("%s, q_max, 150 mm/s, cover modulus x0.8\n", path.c_str());
    std::printf("contact at %.4f m/s (MRM %.3f kg, m_u %.3f kg)\n", r.v_contact_mps, r.mrm_kg,
                r.reflected_mass_normal_kg);
    std::printf("peak force %.1f N (cover), %.1f N (300 Hz sensor), eq. (16) with m_u %.1f N\n", r.peak_force_N,
                r.peak_sensor_300hz_N, r.predicted_mu.force_N);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "04_custom_replay: %s\n", e.what());
    return 2;
  }
}
