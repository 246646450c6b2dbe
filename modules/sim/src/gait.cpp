#include "spinpdr/sim/gait.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace spinpdr::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegToRad = kPi / 180.0;
// Starting and stopping: the first and the last step, and the settling after the last heel
// strike, take this many times a normal step period. Covering a whole step length from rest
// in one normal period would need about 8 m/s^2 of forward acceleration (a spurious step in
// |a|); twice the time gives about 2 m/s^2, as in real gait initiation.
constexpr double kStartStopFactor = 2.0;

// sin(w x) and cos(w x) as jets in x.
ScalarJet sin_jet(double w, double x) {
  return {std::sin(w * x), w * std::cos(w * x), -w * w * std::sin(w * x)};
}
ScalarJet cos_jet(double w, double x) {
  return {std::cos(w * x), -w * std::sin(w * x), -w * w * std::cos(w * x)};
}

double draw(Rng& rng, double mean, double sd, double lo, double hi) {
  return std::clamp(mean + sd * rng.normal(), lo, hi);
}

}  // namespace

Gait::Gait(const WalkerParams& params, double t_start_s, double distance_m, Rng& rng)
    : p_(params), t_start_s_(t_start_s), distance_m_(distance_m) {
  if (!(distance_m > 0.0)) throw std::invalid_argument("the walk needs a positive distance");
  const int n = std::max(2, static_cast<int>(std::lround(distance_m / p_.step_length_m)));
  std::vector<double> length(n), period(n + 1);
  double sum = 0.0;
  for (int k = 0; k < n; ++k) {
    length[k] = draw(rng, p_.step_length_m, p_.step_length_sd_m, 0.5 * p_.step_length_m,
                     1.5 * p_.step_length_m);
    sum += length[k];
  }
  for (auto& l : length) l *= distance_m / sum;
  for (int k = 0; k <= n; ++k)
    period[k] = draw(rng, p_.step_period_s, p_.step_period_sd_s, 0.7 * p_.step_period_s,
                     1.3 * p_.step_period_s);
  period[0] *= kStartStopFactor;
  period[n - 1] *= kStartStopFactor;
  period[n] = kStartStopFactor * p_.step_period_s;  // the settling after the last heel strike

  std::vector<SplineKnot> x_of_t{{t_start_s, 0.0, 1.0 / period[0], 0.0}};
  std::vector<SplineKnot> s_of_x{{0.0, 0.0, 0.0, 0.0}};
  std::vector<double> centres, lengths, periods;
  double t = t_start_s, s = 0.0;
  for (int k = 1; k <= n + 1; ++k) {
    t += period[k - 1];
    const double rate = k <= n ? 2.0 / (period[k - 1] + period[k]) : 1.0 / period[n];
    x_of_t.push_back({t, static_cast<double>(k), rate, 0.0});
    centres.push_back(k - 0.5);
    periods.push_back(period[k - 1]);
    if (k > n) break;
    s += length[k - 1];
    const double slope = k < n ? 0.5 * (length[k - 1] + length[k]) : 0.0;
    s_of_x.push_back({static_cast<double>(k), k < n ? s : distance_m, slope, 0.0});
    lengths.push_back(length[k - 1]);
    steps_.push_back({t, length[k - 1], period[k - 1]});
  }
  t_end_s_ = t;
  index_of_time_ = QuinticSpline(x_of_t);
  distance_of_index_ = QuinticSpline(s_of_x);
  length_of_index_ = staircase(std::vector<double>(centres.begin(), centres.end() - 1), lengths);
  period_of_index_ = staircase(centres, periods);
}

ScalarJet Gait::forward_envelope(double x) const {
  const double n = static_cast<double>(steps_.size());
  const auto up = smootherstep(x);
  const auto down = smootherstep(x - (n - 1.0));
  return up * ScalarJet{1.0 - down.v, -down.d, -down.dd};
}

ScalarJet Gait::bounce_envelope(double x) const {
  const double n = static_cast<double>(steps_.size());
  const auto up = smootherstep(x);
  const auto down = smootherstep(x - n);
  return up * ScalarJet{1.0 - down.v, -down.d, -down.dd};
}

GaitMotion Gait::at(double t_s) const {
  GaitMotion m;
  if (steps_.empty()) return m;
  const ScalarJet X = index_of_time_.at(t_s);  // jet in t
  const double x = X.v;
  const ScalarJet len = length_of_index_.at(x);
  const ScalarJet fwd = forward_envelope(x), env = bounce_envelope(x);

  // Distance: the smooth mean progression plus a within-step speed swing that vanishes at
  // every heel strike, so the distance at heel strike k is exactly the sum of k step lengths.
  ScalarJet swing = sin_jet(2.0 * kPi, x);
  swing = (1.0 / (2.0 * kPi)) * swing;
  m.s_m = compose(distance_of_index_.at(x) + p_.speed_swing * (fwd * len * swing), X);

  // Vertical: lowest (and accelerating up hardest) at integer x. Displacement amplitude
  // chosen so that the acceleration amplitude is bounce_mps2_per_m x step length.
  const ScalarJet T = period_of_index_.at(x);
  const ScalarJet amp = (p_.bounce_mps2_per_m / (4.0 * kPi * kPi)) * (len * T * T);
  const ScalarJet shape =
      constant_jet(0.0) - (cos_jet(2.0 * kPi, x) + p_.bounce_harmonic2 * cos_jet(4.0 * kPi, x));
  m.vertical_m = compose(env * amp * shape, X);

  // Trunk rotation and rocking grow with the step length (amplitudes are for the mean step).
  const ScalarJet stride_sin = sin_jet(kPi, x), stride_cos = cos_jet(kPi, x);
  const ScalarJet rel = (1.0 / p_.step_length_m) * len;
  m.lateral_m = compose(p_.lateral_sway_m * (env * stride_sin), X);
  m.yaw_rad = compose((p_.yaw_sway_deg * kDegToRad) * (env * rel * stride_cos), X);
  m.pitch_rad = compose((p_.pitch_sway_deg * kDegToRad) * (env * rel * cos_jet(2.0 * kPi, x)), X);
  m.roll_rad = compose((-p_.roll_sway_deg * kDegToRad) * (env * stride_sin), X);
  return m;
}

}  // namespace spinpdr::sim
