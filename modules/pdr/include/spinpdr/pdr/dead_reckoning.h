#pragma once
#include <mrpt/poses/CPose2D.h>

#include "spinpdr/core/track.h"
#include "spinpdr/pdr/angles.h"
#include "spinpdr/pdr/heading.h"

namespace spinpdr::pdr {

/// x += L cos psi, y += L sin psi; the pose takes the step's heading.
mrpt::poses::CPose2D advance(const mrpt::poses::CPose2D& pose, double length_m, double psi_rad);

/// A finished walk's track rebuilt from its start and the steps it keeps (a batch estimator's,
/// with their corrected headings): each step moves by its length along its heading, and the
/// first pose is `start`.
core::Track rebuild_track(const core::TimedPose& start, const std::vector<StepHeading>& steps);

/// Builds one algorithm's track pose by pose: headings are averaged (circularly) over each
/// step's samples, and each step returns the pose it reaches. The track itself is the caller's
/// to keep or to stream, so that memory does not grow with the length of the walk.
class DeadReckoning {
 public:
  /// Every sample's heading, between steps.
  void add_heading(double psi_rad) { state_.step_heading.add(psi_rad); }
  /// Starts the track at the origin at time t_s (the start of walking), facing psi_rad, and
  /// returns that first pose.
  core::TimedPose start(double t_s, double psi_rad);
  bool started() const { return state_.started; }
  /// Ends a step at t_s: moves by length_m along the mean heading since the last step (or the
  /// latest heading when no sample came in between) and returns the new pose.
  core::TimedPose step(double t_s, double length_m) { return move(t_s, length_m, end_step()); }
  /// step() in two halves, for a step whose length is known only later: end_step() at the
  /// step's time returns its heading (and starts the next step's mean), move() then takes the
  /// step, in the same order as the end_step() calls.
  double end_step();
  core::TimedPose move(double t_s, double length_m, double psi_rad);
  const core::TimedPose& pose() const { return state_.pose; }  ///< the latest pose
  double distance_m() const { return state_.distance_m; }

 private:
  struct State {
    bool started = false;
    core::TimedPose pose;
    CircularMean step_heading;
    double last_heading_rad = 0.0;
    double distance_m = 0.0;
  };
  State state_;
};

}  // namespace spinpdr::pdr
