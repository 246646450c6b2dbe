#pragma once
#include "spinpdr/sim/jet.h"

namespace spinpdr::sim {

/// The in-place spin before walking ([spin] of a scenario).
struct SpinParams {
  int turns = 3;  ///< full turns; 0: no spin
  bool counter_clockwise = true;
  double turn_period_s = 1.8;    ///< time per turn at the sustained rate
  double ramp_s = 1.0;           ///< time to reach (and to leave) the sustained rate
  double rate_wobble = 0.08;     ///< rate irregularity, fraction of the sustained rate
  double tilt_wobble_deg = 2.0;  ///< torso tilt wandering while turning (conical)
  double tilt_wobble_hz = 0.8;
  double bob_m = 0.003;  ///< vertical bobbing from shuffling the feet
  double bob_hz = 1.7;
};

/// Body yaw, tilt and vertical offset of the spin, all zero (with zero derivatives) outside
/// [start_s, end_s] apart from the yaw, which holds the total turn afterwards.
struct SpinMotion {
  ScalarJet yaw_rad{0, 0, 0}, pitch_rad{0, 0, 0}, roll_rad{0, 0, 0}, vertical_m{0, 0, 0};
};

/// The spin's yaw rate rises with a smootherstep over ramp_s, holds 2 pi / turn_period_s, and
/// falls with a smootherstep; the sustained time is chosen so that the rate profile integrates
/// to exactly turns x 2 pi. The rate irregularity and the wobble are windowed by the same
/// profile, so they leave the total turn unchanged and end at rest.
class Spin {
 public:
  Spin() = default;
  /// Throws std::invalid_argument when the turns take less time than the two ramps.
  Spin(const SpinParams& params, double start_s);

  SpinMotion at(double t_s) const;
  double start_s() const { return start_s_; }
  double end_s() const { return start_s_ + duration_s_; }
  /// Signed total yaw change [rad]: +-turns x 2 pi.
  double total_turn_rad() const;

 private:
  ScalarJet nominal_angle(double tau) const;  // unsigned, jet in time
  ScalarJet window(double tau) const;         // 0..1, rate profile / sustained rate

  SpinParams p_;
  double start_s_ = 0.0, duration_s_ = 0.0, sustain_s_ = 0.0, rate_radps_ = 0.0;
};

}  // namespace spinpdr::sim
