#pragma once
#include <mrpt/poses/CPose2D.h>

#include <optional>
#include <string>
#include <vector>

#include "spinpdr/eval/metrics.h"
#include "spinpdr/io/text_files.h"

namespace spinpdr::pipeline {

/// One algorithm's unconstrained track as dead reckoning makes it: streamed to
/// `track_<algo>.txt` and `.tum`, judged pose by pose against the ground truth and the
/// waypoints, and kept in memory only when asked (the particle stage needs whole tracks), so
/// that a run's memory does not grow with the length of the walk.
class TrackOutput {
 public:
  /// `waypoints` may be null; `comment` heads track_<algo>.txt.
  TrackOutput(const std::string& out_dir, const std::string& algo, const std::string& comment,
              bool keep, const std::vector<core::Waypoint>* waypoints);
  /// The next pose (times increasing) and the ground truth at its time, when known.
  void add(const core::TimedPose& pose, const std::optional<mrpt::poses::CPose2D>& truth);
  /// Moves both track files into place; without it they are never written.
  void commit();

  std::size_t poses() const { return state_.poses; }
  double closure_error_m() const;
  eval::TrackErrors truth_errors() const { return state_.truth.result(); }
  eval::WaypointErrors waypoint_errors() const;
  /// The whole track when kept, else null.
  const core::Track* kept() const { return keep_ ? &state_.track : nullptr; }

 private:
  struct State {
    std::size_t poses = 0;
    core::TimedPose first, last;
    eval::TrackErrorAccumulator truth;
    std::optional<eval::WaypointAccumulator> waypoints;
    core::Track track;  ///< only when kept
  };
  bool keep_;
  io::TrackWriter txt_, tum_;
  State state_;
};

}  // namespace spinpdr::pipeline
