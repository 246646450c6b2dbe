#pragma once
#include <mrpt/poses/CPose2D.h>

#include <deque>
#include <optional>
#include <string>

#include "spinpdr/core/track.h"
#include "spinpdr/pipeline/prefetch.h"

namespace spinpdr::pipeline {

/// A ground-truth track read as the run's clock advances, so that a 100 Hz truth of a long
/// walk is never in memory whole: eval::interpolate's pose at a time, for times that go
/// forward, or back by at most `history_s` from the latest one asked for (a step is reported
/// a sample after its peak).
class TruthStream {
 public:
  TruthStream(const std::string& path, double walk_start_s, double history_s = 5.0);
  /// The truth at t_s (linear, heading along the shorter arc); nullopt outside its time span.
  /// Throws IoError for a malformed line, std::logic_error for a time further back than
  /// history_s.
  std::optional<mrpt::poses::CPose2D> at(double t_s);
  /// Reads the rest of the file and returns the path length from walk_start_s on [m] (what
  /// eval::path_length_m gives for the truth's poses from the start of walking).
  double walking_length_m();
  /// Reads the rest of the file and returns how far its last pose is from its first pose at
  /// or after walk_start_s [m]; nullopt when no pose is that late.
  std::optional<double> walking_closure_m();

 private:
  bool read_one();  // appends the next pose; false at the end of the file
  struct State {
    std::deque<core::TimedPose> window;  ///< poses from history_s before the latest query on
    bool at_end = false;
    bool dropped = false;  ///< poses were dropped from the window's front
    std::optional<core::TimedPose> last_read;
    std::optional<core::TimedPose> first_walking;  ///< the first pose at or after walk_start_s
    double walking_length_m = 0.0;
  };
  double walk_start_s_, history_s_;
  State state_;
  /// The file's poses, parsed on a thread of its own (a tenth of a run with a 100 Hz truth).
  Prefetch<core::TimedPose> poses_;
};

}  // namespace spinpdr::pipeline
