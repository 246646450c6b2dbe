#pragma once
#include <optional>
#include <string>
#include <vector>

#include "spinpdr/pipeline/run.h"

namespace spinpdr::pipeline {

/// The step-length constants that make a run's steps add up to the distance it walked:
/// linear k = D / sum(max - min), Weinberg K = D / sum((max - min)^(1/4)).
struct StepFit {
  std::string run;
  std::size_t steps = 0;           ///< those fitted
  std::size_t steps_off_path = 0;  ///< detected off the waypoint path, so not fitted
  double distance_m = 0.0;         ///< walked, from the ground truth or the waypoint path
  std::string distance_source;
  double sum_range_mps2 = 0.0;     ///< sum of max - min over the steps
  double sum_quarter_range = 0.0;  ///< sum of (max - min)^(1/4)
  double k = 0.0;                  ///< linear [m per m/s^2]
  double weinberg_k = 0.0;         ///< [m / (m/s^2)^(1/4)]
};

/// Per step: whether it lies on the walk that the waypoint path measures, that is between two
/// successive waypoints (in time) at different places. Steps before the first waypoint, after
/// the last, or between two at the same place (the person stood there) are not. `steps` in
/// time order, as the detector reports them.
std::vector<bool> on_waypoint_path(const std::vector<pdr::StepEvent>& steps,
                                   std::vector<core::Waypoint> waypoints);

/// The fit of one run, or nullopt (with `why`) when its walked distance is unknown or it has
/// no steps. A distance from the waypoint path is fitted by the steps on that path only
/// (on_waypoint_path): the path does not count the stands and the ends where a detector still
/// finds steps; a ground-truth length is fitted by every walking step.
std::optional<StepFit> fit_step_length(const RunOutcome& run, std::string& why);

/// All runs as one walk: their distances and step sums added.
StepFit pool(const std::vector<StepFit>& fits);

}  // namespace spinpdr::pipeline
