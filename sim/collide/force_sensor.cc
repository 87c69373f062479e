#include "sim/collide/force_sensor.h"

#include <algorithm>
#include <cmath>

#include "src/common/errors.h"

namespace mrms::collide {

ButterworthLowPass::ButterworthLowPass(double fc, double fs) {
  if (fc <= 0.0) return;
  MRMS_CHECK(fc < 0.5 * fs, "filter cutoff must lie below the simulation's Nyquist frequency");
  pass_ = false;
  const double k = std::tan(M_PI * fc / fs), q = std::sqrt(2.0), norm = 1.0 / (1.0 + q * k + k * k);
  b0_ = k * k * norm;
  b1_ = 2.0 * b0_;
  b2_ = b0_;
  a1_ = 2.0 * (k * k - 1.0) * norm;
  a2_ = (1.0 - q * k + k * k) * norm;
}

void ButterworthLowPass::reset(double x) { x1_ = x2_ = y1_ = y2_ = x; }

double ButterworthLowPass::step(double x) {
  if (pass_) return x;
  const double y = b0_ * x + b1_ * x1_ + b2_ * x2_ - a1_ * y1_ - a2_ * y2_;
  x2_ = x1_, x1_ = x, y2_ = y1_, y1_ = y;
  return y;
}

SampledSensor::SampledSensor(double rate_hz, double cutoff_hz, double phase_s, double sim_dt_s)
    : lp_(cutoff_hz, 1.0 / sim_dt_s), period_(1.0 / rate_hz), phase_(phase_s) {}

void SampledSensor::feed(double t, double value) {
  if (!have_prev_) lp_.reset(value);
  const double y = lp_.step(value);
  auto next_t = [&] { return phase_ + static_cast<double>(k_) * period_; };
  if (!have_prev_) {
    while (next_t() < t) ++k_;
  }
  while (have_prev_ && next_t() <= t) {
    const double w = (t > t_prev_) ? (next_t() - t_prev_) / (t - t_prev_) : 1.0;
    samples_.push_back({next_t(), y_prev_ + std::clamp(w, 0.0, 1.0) * (y - y_prev_)});
    ++k_;
  }
  have_prev_ = true;
  t_prev_ = t;
  y_prev_ = y;
}

}  // namespace mrms::collide
