#include "spinpdr/sim/gait.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "spinpdr/core/angles.h"

namespace spinpdr::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
// The starting and the closing step take this many normal periods: getting the torso from
// rest to walking speed over half a step in one period needs over 3 m/s^2, which with the
// bounce lifts |a| above the step detector's threshold; real first steps are slower too.
constexpr double kStartStopFactor = 1.3;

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

// Torso travel per step: the foot steps times `scale`, halves at the two ends, each cut to the
// bound where it starts (flagged in `cut` if given).
std::vector<double> bounded_torso(const std::vector<double>& foot, double scale,
                                  const StepBound& bound, std::vector<bool>* cut = nullptr) {
  std::vector<double> torso(foot.size());
  if (cut) cut->assign(foot.size(), false);
  double s = 0.0;
  for (std::size_t k = 0; k < foot.size(); ++k) {
    const double half = k == 0 || k + 1 == foot.size() ? 0.5 : 1.0;
    const double most = bound(s);
    torso[k] = std::min(half * scale * foot[k], most);
    if (cut && torso[k] == most) (*cut)[k] = true;
    s += torso[k];
  }
  return torso;
}

double total(const std::vector<double>& v) {
  double sum = 0.0;
  for (double d : v) sum += d;
  return sum;
}

// The scale at which the bounded steps add up to the distance; infinity if even 4 does not
// reach it. Step k ends at min(s_k + scale l_k, s_k + bound(s_k)), non-decreasing in s_k and
// in the scale when s + bound(s) is (a StepBound's contract), so the total is monotone and
// bisection finds it.
double bounded_scale(const std::vector<double>& foot, double distance_m, const StepBound& bound) {
  double lo = 0.0, hi = 4.0;
  if (total(bounded_torso(foot, hi, bound)) < distance_m)
    return std::numeric_limits<double>::infinity();
  for (int k = 0; k < 50; ++k) {
    const double mid = 0.5 * (lo + hi);
    (total(bounded_torso(foot, mid, bound)) < distance_m ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

bool within(const std::vector<double>& torso, const StepBound& bound) {
  double s = 0.0;
  for (double d : torso) {
    if (d > bound(s) + 1e-9) return false;  // the last step ends at the path's end, rounded
    s += d;
  }
  return true;
}

}  // namespace

double Gait::draw_foot_m(Rng& rng) const {
  return draw(rng, p_.step_length_m, p_.step_length_sd_m, 0.5 * p_.step_length_m,
              1.5 * p_.step_length_m);
}

double Gait::draw_period_s(Rng& rng) const {
  return draw(rng, p_.step_period_s, p_.step_period_sd_s, 0.7 * p_.step_period_s,
              1.3 * p_.step_period_s);
}

Gait::Gait(const WalkerParams& params, double t_start_s, double distance_m, Rng& rng,
           const StepBound& bound)
    : p_(params), t_start_s_(t_start_s), distance_m_(distance_m) {
  if (!(distance_m > 0.0)) throw std::invalid_argument("the walk needs a positive distance");
  // n full steps between a starting and a closing half step: n + 1 heel strikes.
  const int n = std::max(1, static_cast<int>(std::lround(distance_m / p_.step_length_m)));
  std::vector<double> foot(n + 1), period(n + 2);
  for (auto& l : foot) l = draw_foot_m(rng);
  for (auto& T : period) T = draw_period_s(rng);
  period.front() *= kStartStopFactor;
  period[n] *= kStartStopFactor;
  period.back() = p_.step_period_s;  // the settling after the last heel strike
  // The torso moves half a foot step while the first foot goes out from standing, and half
  // a step while the trailing foot closes up at the end; the foot steps are scaled so that
  // the torso's steps add up to the distance exactly.
  std::vector<double> torso = foot;
  torso.front() *= 0.5;
  torso.back() *= 0.5;
  const double sum = total(torso);
  for (auto& d : torso) d *= distance_m / sum;
  for (auto& l : foot) l *= distance_m / sum;
  std::vector<bool> cut(torso.size(), false);
  if (bound && !within(torso, bound)) {
    fit_to_bound(bound, distance_m / sum, rng, foot, period, torso, cut);
  }
  build(torso, foot, period, cut);
}

void Gait::fit_to_bound(const StepBound& bound, double unit, Rng& rng, std::vector<double>& foot,
                        std::vector<double>& period, std::vector<double>& torso,
                        std::vector<bool>& cut) const {
  // Cut steps leave distance to cover. More steps, before the closing one: first as many as
  // the shortfall at the drawn lengths holds, then one at a time while each brings the
  // others' scale nearer 1.
  const std::size_t most = 20 * foot.size() + 1000;
  const auto add = [&](std::vector<double>& f) {
    if (f.size() >= most)
      throw std::runtime_error(
          "the route turns too sharply to walk at [walker] "
          "max_turn_rate_dps: over " +
          std::to_string(most) + " steps");
    f.insert(f.end() - 1, draw_foot_m(rng) * unit);
  };
  const double short_m = distance_m_ - total(bounded_torso(foot, 1.0, bound));
  for (int k = 0; k < std::floor(short_m / (unit * p_.step_length_m)); ++k) {
    add(foot);
    period.insert(period.end() - 2, draw_period_s(rng));
  }
  double scale = bounded_scale(foot, distance_m_, bound);
  for (;;) {
    auto more = foot;
    add(more);
    const double s2 = bounded_scale(more, distance_m_, bound);
    if (std::isfinite(scale) && std::abs(s2 - 1.0) >= std::abs(scale - 1.0)) break;
    foot = std::move(more);
    period.insert(period.end() - 2, draw_period_s(rng));
    scale = s2;
  }
  torso = bounded_torso(foot, scale, bound, &cut);
  for (std::size_t k = 0; k < foot.size(); ++k)
    foot[k] = torso[k] * (k == 0 || k + 1 == foot.size() ? 2.0 : 1.0);
}

void Gait::build(const std::vector<double>& torso, const std::vector<double>& foot,
                 const std::vector<double>& period, const std::vector<bool>& cut) {
  const int n = static_cast<int>(torso.size());  // heel strikes
  // Step rates at the knots: 2 / (T_k + T_k+1) inside; at the two ends the rate that keeps
  // the mean over the end interval at 1 / T.
  const auto rate_at = [&](int k) {
    if (k == 0) return 2.0 / period[0] - 2.0 / (period[0] + period[1]);
    if (k == n + 1) return 2.0 / period[n] - 2.0 / (period[n - 1] + period[n]);
    return 2.0 / (period[k - 1] + period[k]);
  };
  std::vector<SplineKnot> x_of_t{{t_start_s_, 0.0, rate_at(0), 0.0}};
  std::vector<SplineKnot> s_of_x{{0.0, 0.0, 0.0, 0.0}};
  // Step k's amplitudes hold from mid-step to just after its heel strike and change over
  // x in [k + 0.1, k + 0.5]: all their derivatives vanish at the heel strike, so the vertical
  // acceleration peaks exactly there, and the valley before the peak (early in the step)
  // already has mostly this step's amplitude.
  std::vector<double> centres, lengths, periods;
  double t = t_start_s_, s = 0.0;
  for (int k = 1; k <= n + 1; ++k) {
    t += period[k - 1];
    x_of_t.push_back({t, static_cast<double>(k), rate_at(k), 0.0});
    if (k > n) break;
    s += torso[k - 1];
    // Into and out of a step cut short for a sharp turn the walker's pace is the shorter
    // step's: the mean of the two would carry a long step's speed into a short one, where
    // s(x) overshoots (walks backwards) and the torso pivots at full speed.
    const bool slow = k < n && (cut[k - 1] || cut[k]);
    const double slope =
        k < n ? (slow ? std::min(torso[k - 1], torso[k]) : 0.5 * (torso[k - 1] + torso[k])) : 0.0;
    s_of_x.push_back({static_cast<double>(k), k < n ? s : distance_m_, slope, 0.0});
    for (double c : {k - 0.5, k + 0.1}) {
      centres.push_back(c);
      lengths.push_back(foot[k - 1]);
      periods.push_back(1.0 / rate_at(k));
    }
    steps_.push_back({t, torso[k - 1], period[k - 1]});
  }
  t_end_s_ = t;
  index_of_time_ = QuinticSpline(x_of_t);
  distance_of_index_ = QuinticSpline(s_of_x);
  length_of_index_ = staircase(centres, lengths);
  period_of_index_ = staircase(centres, periods);
}

ScalarJet Gait::forward_envelope(double x) const {
  const double n = static_cast<double>(steps_.size());
  const auto up = smootherstep(x);
  const auto down = smootherstep(x - (n - 1.0));  // the closing step
  return up * ScalarJet{1.0 - down.v, -down.d, -down.dd};
}

GaitMotion Gait::oscillation(double x) const {
  GaitMotion m;  // jets in x, not yet in time
  const ScalarJet len = length_of_index_.at(x);
  const ScalarJet fwd = forward_envelope(x), env = smootherstep(x);

  // Distance: the smooth mean progression plus a within-step speed swing that vanishes at
  // every heel strike, so the distance at heel strike k is exactly the sum of k step lengths.
  const ScalarJet swing = (1.0 / (2.0 * kPi)) * sin_jet(2.0 * kPi, x);
  m.s_m = distance_of_index_.at(x) + p_.speed_swing * (fwd * len * swing);

  // Vertical: lowest (and accelerating up hardest) at integer x. Displacement amplitude
  // chosen so that the acceleration amplitude is bounce_mps2_per_m x step length.
  const ScalarJet T = period_of_index_.at(x);
  const ScalarJet amp = (p_.bounce_mps2_per_m / (4.0 * kPi * kPi)) * (len * T * T);
  const ScalarJet shape =
      constant_jet(0.0) - (cos_jet(2.0 * kPi, x) + p_.bounce_harmonic2 * cos_jet(4.0 * kPi, x));
  m.vertical_m = env * amp * shape;

  // Trunk rotation and rocking grow with the step length (amplitudes are for the mean step).
  const ScalarJet stride_sin = sin_jet(kPi, x), stride_cos = cos_jet(kPi, x);
  const ScalarJet rel = (1.0 / p_.step_length_m) * len;
  m.lateral_m = p_.lateral_sway_m * (env * stride_sin);
  m.yaw_rad = (p_.yaw_sway_deg * core::kDegToRad) * (env * rel * stride_cos);
  m.pitch_rad = (p_.pitch_sway_deg * core::kDegToRad) * (env * rel * cos_jet(2.0 * kPi, x));
  m.roll_rad = (-p_.roll_sway_deg * core::kDegToRad) * (env * stride_sin);
  return m;
}

namespace {

ScalarJet settle_to_rest(const ScalarJet& start, double u) {
  // The quintic on [0, 1] from (value, slope, curvature) = start to rest, as QuinticSpline.
  if (u >= 1.0) return {0.0, 0.0, 0.0};
  const double c0 = start.v, c1 = start.d, c2 = 0.5 * start.dd;
  const double P = -c0 - c1 - c2, Q = -c1 - 2.0 * c2, R = -2.0 * c2;
  const double c3 = 10.0 * P - 4.0 * Q + 0.5 * R, c4 = -15.0 * P + 7.0 * Q - R,
               c5 = 6.0 * P - 3.0 * Q + 0.5 * R;
  return {c0 + u * (c1 + u * (c2 + u * (c3 + u * (c4 + u * c5)))),
          c1 + u * (2.0 * c2 + u * (3.0 * c3 + u * (4.0 * c4 + u * 5.0 * c5))),
          2.0 * c2 + u * (6.0 * c3 + u * (12.0 * c4 + u * 20.0 * c5))};
}

}  // namespace

GaitMotion Gait::at(double t_s) const {
  GaitMotion m;
  if (steps_.empty()) return m;
  const ScalarJet X = index_of_time_.at(t_s);  // jet in t
  const double n = static_cast<double>(steps_.size());
  GaitMotion o = oscillation(std::min(X.v, n));
  if (X.v > n) {
    // After the last heel strike every oscillation comes to rest within one step period
    // along a quintic that continues its value, slope and curvature: fading the waves out
    // instead would leave a second low point, which reads as one more step.
    const double u = X.v - n;
    for (ScalarJet* c : {&o.vertical_m, &o.lateral_m, &o.yaw_rad, &o.pitch_rad, &o.roll_rad})
      *c = settle_to_rest(*c, u);
    o.s_m = {o.s_m.v, 0.0, 0.0};
  }
  for (auto [out, in] : {std::pair{&m.s_m, &o.s_m},
                         {&m.vertical_m, &o.vertical_m},
                         {&m.lateral_m, &o.lateral_m},
                         {&m.yaw_rad, &o.yaw_rad},
                         {&m.pitch_rad, &o.pitch_rad},
                         {&m.roll_rad, &o.roll_rad}})
    *out = compose(*in, X);
  return m;
}

}  // namespace spinpdr::sim
