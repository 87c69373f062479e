// Tests sim/collide/force_sensor.h: the 2nd-order Butterworth low-pass against the exact
// magnitude of the bilinear-transformed Butterworth, and the 300 Hz sampler against signals
// it must reproduce exactly.
#include "sim/collide/force_sensor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mrms::collide {
namespace {

constexpr double kPi = std::numbers::pi;

// |H(e^{j 2 pi f / fs})| of the bilinear transform of the analog Butterworth of order 2
// with its cutoff prewarped to fc: 1 / sqrt(1 + (tan(pi f / fs) / tan(pi fc / fs))^4).
double butterworth_gain(double f, double fc, double fs) {
  const double r = std::tan(kPi * f / fs) / std::tan(kPi * fc / fs);
  return 1.0 / std::sqrt(1.0 + r * r * r * r);
}

// Steady-state gain and phase of the filter for a sine of frequency f: run 2 s (the
// transient of poles at |z| < 0.999 is below 1e-12 by then), then project the output of a
// whole number of periods onto sin and cos.
double measured_gain(double f, double fc, double fs) {
  ButterworthLowPass lp(fc, fs);
  const int settle = static_cast<int>(2.0 * fs);
  const int periods = 60;  // 60 fs / f samples: a whole number for every f tested
  const int n = static_cast<int>(std::lround(periods * fs / f));
  double s = 0.0, c = 0.0;
  for (int k = 0; k < settle + n; ++k) {
    const double phase = 2.0 * kPi * f * k / fs;
    const double y = lp.step(std::sin(phase));
    if (k >= settle) {
      s += y * std::sin(phase);
      c += y * std::cos(phase);
    }
  }
  return 2.0 * std::hypot(s, c) / n;
}

TEST(ForceSensorTest, ButterworthGainIsTheAnalyticResponse) {
  const double fs = 2000.0, fc = 150.0;  // the replay's step rate and the sensor's default cutoff
  // the projection spans whole periods (sin and cos are exactly orthogonal there), so it is
  // exact up to round-off; 1e-9 leaves room for sums of 10^3-10^4 terms
  for (double f : {10.0, 50.0, 100.0, 150.0, 200.0, 250.0, 400.0}) {
    EXPECT_NEAR(measured_gain(f, fc, fs), butterworth_gain(f, fc, fs), 1e-9) << f << " Hz";
  }
  EXPECT_NEAR(butterworth_gain(fc, fc, fs), 1.0 / std::sqrt(2.0), 1e-15);  // -3 dB at the cutoff
}

TEST(ForceSensorTest, ButterworthHasUnitDcGainAndNoOvershootBeyondTheAnalogOne) {
  // step response: DC gain 1 (b0 + b1 + b2 = 1 + a1 + a2); a Butterworth of order 2 has
  // zeta = 1/sqrt(2), overshoot exp(-pi zeta / sqrt(1 - zeta^2)) = exp(-pi) = 4.3 %
  ButterworthLowPass lp(150.0, 2000.0);
  lp.reset(0.0);
  double y = 0.0, peak = 0.0;
  for (int k = 0; k < 4000; ++k) {
    y = lp.step(1.0);
    peak = std::max(peak, y);
  }
  EXPECT_NEAR(y, 1.0, 1e-12);
  EXPECT_GT(peak, 1.0 + 0.5 * std::exp(-kPi));  // it does overshoot, by about the analog amount
  EXPECT_LT(peak, 1.0 + 1.5 * std::exp(-kPi));
}

TEST(ForceSensorTest, ResetIsASteadyStateAndZeroCutoffPassesThrough) {
  ButterworthLowPass lp(100.0, 1000.0);
  lp.reset(3.5);
  for (int k = 0; k < 5; ++k) EXPECT_NEAR(lp.step(3.5), 3.5, 1e-14);
  ButterworthLowPass pass(0.0, 1000.0);
  for (double x : {0.0, -2.0, 7.25}) EXPECT_EQ(pass.step(x), x);
}

TEST(ForceSensorTest, SamplerReadsALinearSignalExactlyAtItsClock) {
  // point sampling (cutoff 0) of f(t) = a t + b: linear interpolation between the steps
  // around each t_k is exact, and t_k = phase + k / rate without accumulated round-off
  const double rate = 300.0, phase = 0.0011, dt = 0.0005, a = 40.0, b = -3.0;
  SampledSensor sensor(rate, 0.0, phase, dt);
  const int steps = 400;  // 0 .. 0.1995 s
  for (int i = 0; i < steps; ++i) {
    const double t = i * dt;
    sensor.feed(t, a * t + b);
  }
  const double t_last = (steps - 1) * dt;
  const auto& s = sensor.samples();
  ASSERT_EQ(static_cast<int>(s.size()), static_cast<int>(std::floor((t_last - phase) * rate)) + 1);
  for (std::size_t k = 0; k < s.size(); ++k) {
    EXPECT_DOUBLE_EQ(s[k].t_s, phase + static_cast<double>(k) / rate);
    EXPECT_NEAR(s[k].force_N, a * s[k].t_s + b, 1e-12) << k;
  }
}

TEST(ForceSensorTest, SamplerFiltersBeforeItSamples) {
  // a 1 kHz sine at 2 kHz steps, filtered at 150 Hz: the samples carry its attenuated
  // amplitude (analytic gain), not the raw signal's
  const double fs = 2000.0, f = 500.0, fc = 150.0;
  SampledSensor sensor(300.0, fc, 0.0, 1.0 / fs);
  for (int i = 0; i < 4000; ++i) sensor.feed(i / fs, std::sin(2.0 * kPi * f * i / fs));
  double peak = 0.0;
  for (const SensorSample& s : sensor.samples())
    if (s.t_s > 1.0) peak = std::max(peak, std::abs(s.force_N));
  // linear interpolation between steps can only lower the envelope of the filtered signal
  const double gain = butterworth_gain(f, fc, fs);
  EXPECT_LE(peak, gain * (1.0 + 1e-9));
  // the 300 Hz clock meets the 500 Hz sine at three phases 120 degrees apart, one of them
  // within 30 degrees of a crest or trough; the chord over the quarter period (one 2 kHz step) around
  // such a point stays above 0.6 of the crest (worst case: ends at -70 and +20 degrees)
  EXPECT_GT(peak, 0.6 * gain);
  EXPECT_LT(butterworth_gain(f, fc, fs), 0.1);  // the raw amplitude (1) is far above
}

}  // namespace
}  // namespace mrms::collide
