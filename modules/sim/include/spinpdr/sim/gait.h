#pragma once
#include <functional>
#include <vector>

#include "spinpdr/sim/jet.h"
#include "spinpdr/sim/random.h"
#include "spinpdr/sim/spline.h"

namespace spinpdr::sim {

/// How the walker walks ([walker] of a scenario). Amplitudes are those of a full step; they
/// fade in over the first step and out after the last.
struct WalkerParams {
  double step_length_m = 0.70;     ///< mean step length
  double step_length_sd_m = 0.04;  ///< step-to-step standard deviation
  double step_period_s = 0.58;     ///< mean time from one heel strike to the next
  double step_period_sd_s = 0.02;
  /// Vertical acceleration amplitude per metre of step length [m/s^2 per m]: the torso's
  /// vertical acceleration swings by about +-(this x step length) around g each step, so the
  /// peak-to-valley of |a| grows in proportion to the step length (the paper's linear model).
  double bounce_mps2_per_m = 4.4;
  /// Second harmonic of the vertical displacement relative to the first: sharpens the
  /// acceleration peak at heel strike and flattens the valley at mid-stance.
  double bounce_harmonic2 = 0.1;
  /// Forward speed oscillation within a step, as a fraction of the mean speed: fastest at heel
  /// strike, slowest at mid-stance (inverted pendulum); the fore-aft acceleration it gives
  /// grows with the step length.
  double speed_swing = 0.1;
  double lateral_sway_m = 0.025;  ///< side-to-side torso sway, once per stride (two steps)
  double yaw_sway_deg = 4.0;      ///< torso counter-rotation, once per stride (mean step)
  double pitch_sway_deg = 2.0;    ///< forward-back rocking, once per step (mean step)
  double roll_sway_deg = 2.0;     ///< side-to-side rocking, once per stride
  double lean_deg = 8.0;          ///< constant forward lean of the torso (also standing)
  /// The fastest the torso turns while walking [deg/s]: where the path curves too sharply for
  /// this at the walking pace, the walker takes shorter steps, down to turning on the spot.
  /// 0: no bound (every step as long as drawn, whatever the curve).
  double max_turn_rate_dps = 180.0;
};

/// The longest torso step that may start at a distance along the walk [m -> m]; empty: any.
/// s + bound(s) must not decrease with s (a Gait bisects on the steps' total).
using StepBound = std::function<double(double s_m)>;

/// One step of the simulated walk.
struct GaitStep {
  double t_s = 0.0;       ///< heel strike: the torso's lowest point and vertical acc. peak
  double length_m = 0.0;  ///< torso travel along the path since the previous heel strike
  double period_s = 0.0;  ///< time since the previous heel strike (or since walking began)
};

/// The torso motion of a walk of a given distance, relative to the nominal path point:
/// distance along the path, vertical and lateral displacement, and the sway angles.
struct GaitMotion {
  ScalarJet s_m{0, 0, 0};
  ScalarJet vertical_m{0, 0, 0};
  ScalarJet lateral_m{0, 0, 0};  ///< to the left of the path
  ScalarJet yaw_rad{0, 0, 0}, pitch_rad{0, 0, 0}, roll_rad{0, 0, 0};
};

/// A walk as step cycles. A continuous step index x(t) (0 at the start, k at the k-th heel
/// strike) is a C2 spline through the step times; distance, amplitudes and envelopes are
/// smooth functions of x, so every output is C2 in time and at rest before and after the walk.
/// Steps: n = round(distance / mean length) full foot steps between a starting and a closing
/// step (n + 1 heel strikes). While the first foot goes out from standing the torso moves half
/// a foot step, and half a step while the trailing foot closes up at the end, so the first and
/// the last step lengths (torso travel, what the steps file holds) are halves; their |a|
/// peaks are those of the full foot step. All lengths are scaled so that the torso's steps add
/// up to the distance exactly. With a StepBound, a step that would be longer than the bound
/// where it starts is cut to the bound, the others are scaled alike to add up to the distance
/// and steps are added while that brings the scale nearer 1; the pace into and out of a cut
/// step is the shorter step's (std::runtime_error if over 20 times the steps are needed). The torso
/// starts moving at x = 0 and stops at the last heel strike; the bounce and sway fade in over the
/// first step (full at the first heel strike) and come to rest within one period after the last.
class Gait {
 public:
  Gait() = default;
  Gait(const WalkerParams& params, double t_start_s, double distance_m, Rng& rng,
       const StepBound& bound = {});

  GaitMotion at(double t_s) const;
  const std::vector<GaitStep>& steps() const { return steps_; }
  double start_s() const { return t_start_s_; }
  /// When the torso is at rest again (settling done).
  double end_s() const { return t_end_s_; }
  double distance_m() const { return distance_m_; }

 private:
  double draw_foot_m(Rng& rng) const;
  double draw_period_s(Rng& rng) const;
  void fit_to_bound(const StepBound& bound, double unit, Rng& rng, std::vector<double>& foot,
                    std::vector<double>& period, std::vector<double>& torso,
                    std::vector<bool>& cut) const;
  void build(const std::vector<double>& torso, const std::vector<double>& foot,
             const std::vector<double>& period, const std::vector<bool>& cut);
  ScalarJet forward_envelope(double x) const;
  GaitMotion oscillation(double x) const;  // jets in x, up to the last heel strike

  WalkerParams p_;
  std::vector<GaitStep> steps_;
  double t_start_s_ = 0.0, t_end_s_ = 0.0, distance_m_ = 0.0;
  QuinticSpline index_of_time_;      // x(t)
  QuinticSpline distance_of_index_;  // S(x), without the within-step speed swing
  QuinticSpline length_of_index_;    // step length around x
  QuinticSpline period_of_index_;    // step period around x
};

}  // namespace spinpdr::sim
