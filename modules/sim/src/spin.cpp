#include "spinpdr/sim/spin.h"

#include <cmath>
#include <stdexcept>

#include "spinpdr/core/angles.h"

namespace spinpdr::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Integral of smootherstep from 0 to u (u in [0, 1]).
double smootherstep_integral(double u) {
  const double u4 = u * u * u * u;
  return u4 * (2.5 + u * (-3.0 + u));
}

ScalarJet scaled_smootherstep(double tau, double width) {
  auto s = smootherstep(tau / width);
  return {s.v, s.d / width, s.dd / (width * width)};
}

}  // namespace

Spin::Spin(const SpinParams& params, double start_s) : p_(params), start_s_(start_s) {
  if (p_.turns <= 0) return;
  rate_radps_ = 2.0 * kPi / p_.turn_period_s;
  sustain_s_ = p_.turns * p_.turn_period_s - p_.ramp_s;
  if (sustain_s_ < 0.0)
    throw std::invalid_argument("the spin's turns take less time than its ramps");
  duration_s_ = sustain_s_ + 2.0 * p_.ramp_s;
}

double Spin::total_turn_rad() const {
  return (p_.counter_clockwise ? 1.0 : -1.0) * 2.0 * kPi * std::max(p_.turns, 0);
}

ScalarJet Spin::window(double tau) const {
  const auto up = scaled_smootherstep(tau, p_.ramp_s);
  const auto down = scaled_smootherstep(tau - p_.ramp_s - sustain_s_, p_.ramp_s);
  return up * ScalarJet{1.0 - down.v, -down.d, -down.dd};
}

ScalarJet Spin::nominal_angle(double tau) const {
  const double w = rate_radps_, r = p_.ramp_s, total = 2.0 * kPi * p_.turns;
  if (tau <= 0.0) return {0.0, 0.0, 0.0};
  if (tau >= duration_s_) return {total, 0.0, 0.0};
  if (tau < r) {
    const auto s = smootherstep(tau / r);
    return {w * r * smootherstep_integral(tau / r), w * s.v, w * s.d / r};
  }
  if (tau <= r + sustain_s_) return {w * (0.5 * r + (tau - r)), w, 0.0};
  const double u = (duration_s_ - tau) / r;
  const auto s = smootherstep(u);
  return {total - w * r * smootherstep_integral(u), w * s.v, -w * s.d / r};
}

SpinMotion Spin::at(double t_s) const {
  SpinMotion m;
  if (duration_s_ <= 0.0) return m;
  const double tau = t_s - start_s_;
  const double sign = p_.counter_clockwise ? 1.0 : -1.0;
  if (tau >= duration_s_) {
    m.yaw_rad = {total_turn_rad(), 0.0, 0.0};
    return m;
  }
  if (tau <= 0.0) return m;
  const ScalarJet win = window(tau);
  const auto osc = [&](double amplitude, double hz, bool use_cos) {
    const double w = 2.0 * kPi * hz;
    const double s = std::sin(w * tau), c = std::cos(w * tau);
    const ScalarJet wave =
        use_cos ? ScalarJet{c, -w * s, -w * w * c} : ScalarJet{s, w * c, -w * w * s};
    return amplitude * (win * wave);
  };
  // The irregularity term's rate is about rate_wobble x the sustained rate, once per turn.
  const double turn_hz = 1.0 / p_.turn_period_s;
  const ScalarJet irregular =
      osc(p_.rate_wobble * rate_radps_ / (2.0 * kPi * turn_hz), turn_hz, false);
  m.yaw_rad = sign * (nominal_angle(tau) + irregular);
  const double tilt = p_.tilt_wobble_deg * core::kDegToRad;
  m.pitch_rad = osc(tilt, p_.tilt_wobble_hz, false);
  m.roll_rad = osc(tilt, p_.tilt_wobble_hz, true);
  m.vertical_m = osc(p_.bob_m, p_.bob_hz, false);
  return m;
}

}  // namespace spinpdr::sim
