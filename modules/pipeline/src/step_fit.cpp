#include "spinpdr/pipeline/step_fit.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace spinpdr::pipeline {

std::vector<bool> on_waypoint_path(const std::vector<pdr::StepEvent>& steps,
                                   std::vector<core::Waypoint> waypoints) {
  std::stable_sort(waypoints.begin(), waypoints.end(),
                   [](const core::Waypoint& a, const core::Waypoint& b) { return a.t_s < b.t_s; });
  // Surveyed points are repeated exactly at a stand; 1 cm only absorbs a round trip through
  // text.
  constexpr double kSamePlace_m = 0.01;
  std::vector<bool> on(steps.size(), false);
  std::size_t w = 0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const double t = steps[i].t_s;
    while (w + 1 < waypoints.size() && waypoints[w + 1].t_s <= t) ++w;
    if (w + 1 >= waypoints.size() || t < waypoints[w].t_s) continue;
    const auto& a = waypoints[w];
    const auto& b = waypoints[w + 1];
    on[i] = std::hypot(b.x_m - a.x_m, b.y_m - a.y_m) >= kSamePlace_m;
  }
  return on;
}

std::optional<StepFit> fit_step_length(const RunOutcome& run, std::string& why) {
  const auto& m = run.metrics;
  StepFit f;
  f.run = m.run;
  if (!m.walked_distance_m) {
    why = f.run + ": the distance walked is unknown (no ground truth or waypoints)";
    return std::nullopt;
  }
  f.distance_m = *m.walked_distance_m;
  f.distance_source = m.walked_distance_source.value_or("");
  const bool by_waypoints = f.distance_source == "waypoints";
  const auto on_path =
      by_waypoints ? on_waypoint_path(run.steps, run.waypoints) : std::vector<bool>();
  for (std::size_t i = 0; i < run.steps.size(); ++i) {
    if (by_waypoints && !on_path[i]) {
      ++f.steps_off_path;
      continue;
    }
    const auto& s = run.steps[i];
    const double range = std::max(0.0, s.peak_mps2 - s.valley_mps2);
    f.sum_range_mps2 += range;
    f.sum_quarter_range += std::pow(range, 0.25);
    ++f.steps;
  }
  if (f.steps == 0 && f.steps_off_path > 0) {
    why = f.run + ": none of its " + std::to_string(f.steps_off_path) +
          " steps lies between two waypoints at different places";
    return std::nullopt;
  }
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
    p.steps_off_path += f.steps_off_path;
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
