// Fuzz target: the experiment YAML parser (sim/collide/experiment_config) and the
// constructions a loaded file feeds directly (cover law parameters, the F/T sensor's
// sampling and filter): whatever the loader accepts must not reach an internal check.
#include "sim/collide/experiment_config.h"
#include "sim/collide/force_sensor.h"
#include "tests/fuzz/fuzz_target.h"

namespace mrms::fuzz {

bool fuzz_one(const std::string& input) {
  const collide::ExperimentConfig cfg = collide::parse_experiment(input, "fuzz.yaml");
  const collide::CoverLawParams law = collide::cover_law_params(cfg);
  (void)law;
  collide::SampledSensor sensor(cfg.sensor.rate_hz, cfg.sensor.filter_cutoff_hz, cfg.sensor.phase_s,
                                cfg.sim.timestep_s);
  (void)sensor;
  return true;
}

}  // namespace mrms::fuzz
