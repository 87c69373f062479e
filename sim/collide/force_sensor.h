#pragma once
#include <vector>
// Emulation of the pendulum's 6-DoF F/T sensor read at 300 Hz.
//
// A real sensor digitises its strain gauges far above its output rate and low-passes them
// before decimation (anti-aliasing). Emulated: the simulated sensor signal (full simulation
// rate) passes a 2nd-order Butterworth low-pass (bilinear transform, cutoff prewarped) at
// cutoff_hz, and is read at t_k = phase_s + k / rate_hz by linear interpolation between the
// two simulation steps around t_k. cutoff_hz = 0 disables the filter (point sampling).
// Default cutoff: the Nyquist frequency of the output (150 Hz at 300 Hz).

namespace mrms::collide {

class ButterworthLowPass {
 public:
  // cutoff_hz <= 0: pass-through. Requires cutoff_hz < sample_rate_hz / 2.
  ButterworthLowPass(double cutoff_hz, double sample_rate_hz);
  double step(double x);
  void reset(double x);  // steady state at x

 private:
  bool pass_{true};
  double b0_{1}, b1_{0}, b2_{0}, a1_{0}, a2_{0};
  double x1_{0}, x2_{0}, y1_{0}, y2_{0};
};

struct SensorSample {
  double t_s{0.0};
  double force_N{0.0};
};

class SampledSensor {
 public:
  SampledSensor(double rate_hz, double cutoff_hz, double phase_s, double sim_dt_s);
  // Feeds the signal at simulation time t (called once per step, increasing t).
  void feed(double t_s, double value);
  const std::vector<SensorSample>& samples() const { return samples_; }
  double filtered() const { return y_prev_; }

 private:
  ButterworthLowPass lp_;
  double period_, phase_;
  long long k_{0};  // index of the next sample: t_k = phase + k period (no accumulated round-off)
  double t_prev_{-1.0}, y_prev_{0.0};
  bool have_prev_{false};
  std::vector<SensorSample> samples_;
};

}  // namespace mrms::collide
