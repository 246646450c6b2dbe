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
  std::size_t steps = 0;
  double distance_m = 0.0;  ///< walked, from the ground truth or the waypoint path
  std::string distance_source;
  double sum_range_mps2 = 0.0;     ///< sum of max - min over the steps
  double sum_quarter_range = 0.0;  ///< sum of (max - min)^(1/4)
  double k = 0.0;                  ///< linear [m per m/s^2]
  double weinberg_k = 0.0;         ///< [m / (m/s^2)^(1/4)]
};

/// The fit of one run, or nullopt (with `why`) when its walked distance is unknown or it has
/// no steps.
std::optional<StepFit> fit_step_length(const RunOutcome& run, std::string& why);

/// All runs as one walk: their distances and step sums added.
StepFit pool(const std::vector<StepFit>& fits);

}  // namespace spinpdr::pipeline
