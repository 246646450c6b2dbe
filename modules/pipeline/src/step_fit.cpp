#include "spinpdr/pipeline/step_fit.h"

#include <algorithm>
#include <cmath>

namespace spinpdr::pipeline {

std::optional<StepFit> fit_step_length(const RunOutcome& run, std::string& why) {
  const auto& m = run.metrics;
  StepFit f;
  f.run = m["run"].get<std::string>();
  if (!m["walked_distance_m"].is_number()) {
    why = f.run + ": the distance walked is unknown (no ground truth or waypoints)";
    return std::nullopt;
  }
  f.distance_m = m["walked_distance_m"].get<double>();
  f.distance_source = m["walked_distance_source"].get<std::string>();
  for (const auto& s : run.steps) {
    const double range = std::max(0.0, s.peak_mps2 - s.valley_mps2);
    f.sum_range_mps2 += range;
    f.sum_quarter_range += std::pow(range, 0.25);
  }
  f.steps = run.steps.size();
  if (f.steps == 0 || f.sum_range_mps2 <= 0.0) {
    why = f.run + ": no steps detected";
    return std::nullopt;
  }
  f.k = f.distance_m / f.sum_range_mps2;
  f.weinberg_k = f.distance_m / f.sum_quarter_range;
  return f;
}

StepFit pool(const std::vector<StepFit>& fits) {
  StepFit p;
  p.run = "pooled";
  for (const auto& f : fits) {
    p.steps += f.steps;
    p.distance_m += f.distance_m;
    p.sum_range_mps2 += f.sum_range_mps2;
    p.sum_quarter_range += f.sum_quarter_range;
  }
  p.distance_source = fits.empty() ? "" : "sum";
  if (p.sum_range_mps2 > 0.0) p.k = p.distance_m / p.sum_range_mps2;
  if (p.sum_quarter_range > 0.0) p.weinberg_k = p.distance_m / p.sum_quarter_range;
  return p;
}

}  // namespace spinpdr::pipeline
