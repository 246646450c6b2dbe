#include "spinpdr/pipeline/walk_warnings.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "spinpdr/pipeline/floors.h"

namespace spinpdr::pipeline {
namespace {

std::string signed_pct(double pct) {
  std::ostringstream o;
  o << std::showpos << std::fixed << std::setprecision(0) << pct << " %";
  return o.str();
}

// "2 floor changes at 75.3, 131.0 s into the recording (to floors -2, 0 from the start)".
std::string changes_text(const std::vector<pdr::FloorChange>& changes, double t0_s) {
  std::ostringstream o;
  o << changes.size() << (changes.size() == 1 ? " floor change at " : " floor changes at ")
    << std::fixed << std::setprecision(1);
  for (std::size_t i = 0; i < changes.size(); ++i) o << (i ? ", " : "") << changes[i].t_s - t0_s;
  o << " s into the recording (to floors ";
  for (std::size_t i = 0; i < changes.size(); ++i)
    o << (i ? ", " : "") << (changes[i].to > 0 ? "+" : "") << changes[i].to;
  o << " from the start)";
  return o.str();
}

}  // namespace

std::vector<std::string> step_warnings(const StepFacts& f) {
  std::vector<std::string> out;
  if (f.acc_samples == 0) return out;
  if (f.detected == 0) {
    out.push_back(
        "no steps detected while walking: every track is empty; check [sensor] up_axis (spinpdr "
        "info shows the gravity axis) and [step_detection] min_peak_mps2 against the recording's "
        "step_signal.txt");
    return out;
  }
  if (f.true_steps && *f.true_steps > 0) {
    const double truth = static_cast<double>(*f.true_steps);
    const double pct = 100.0 * (static_cast<double>(f.detected) - truth) / truth;
    if (std::abs(pct) > kStepWarning_pct)
      out.push_back(std::to_string(f.detected) + " steps detected against " +
                    std::to_string(*f.true_steps) + " true steps (" + signed_pct(pct) +
                    "): check [step_detection] min_peak_mps2 and min_interval_s");
  }
  if (f.walked_distance_m && *f.walked_distance_m > 0.0) {
    const double pct =
        100.0 * (f.estimated_distance_m - *f.walked_distance_m) / *f.walked_distance_m;
    std::ostringstream o;
    o << std::fixed << std::setprecision(1) << "the steps add up to " << f.estimated_distance_m
      << " m against " << *f.walked_distance_m << " m walked (" << f.walked_distance_source << ", "
      << signed_pct(pct) << "): fit [step_length] to this walker with `spinpdr fit-steps`";
    if (std::abs(pct) > kStepWarning_pct) out.push_back(o.str());
  }
  if (f.long_steps > 0) {
    std::ostringstream o;
    o << std::fixed << std::setprecision(1) << f.long_steps << " of " << f.detected
      << " steps are longer than " << kLongestStep_m << " m, more than a walker's (the longest "
      << f.longest_step_m << " m at " << f.longest_step_after_s
      << " s): an acceleration spike (a knock, a bump, a sharp turn at speed) passed for a "
         "step; the tracks keep them as the step-length model gave them (see steps.csv)";
    out.push_back(o.str());
  }
  return out;
}

std::optional<std::string> floor_warning(const std::vector<core::Waypoint>& waypoints,
                                         const pdr::FloorDetection* barometer, double t0_s) {
  std::vector<int> floors;
  std::size_t changes = 0;
  for (std::size_t i = 0; i < waypoints.size(); ++i) {
    const int f = waypoints[i].floor;
    if (i > 0 && f != waypoints[i - 1].floor) ++changes;
    if (std::find(floors.begin(), floors.end(), f) == floors.end()) floors.push_back(f);
  }
  const bool seen = barometer && !barometer->changes.empty();
  if (changes == 0 && !seen) return std::nullopt;
  std::string w;
  if (changes > 0) {
    std::sort(floors.begin(), floors.end());
    std::string list;
    for (const int f : floors) list += (list.empty() ? "" : ", ") + std::to_string(f);
    w = "the waypoints lie on floors " + list + " and the walk changes floor " +
        std::to_string(changes) + " times";
    if (barometer)
      w += floors_agree(barometer->changes, waypoints).value_or(false)
               ? "; the barometer agrees: it sees " + changes_text(barometer->changes, t0_s)
               : "; the barometer does not agree: it sees " +
                     (seen ? changes_text(barometer->changes, t0_s) : "no floor change");
  } else {
    w = "the barometer sees " + changes_text(barometer->changes, t0_s) +
        (waypoints.empty() ? "" : ", though the waypoints lie on one floor");
  }
  // The step length model gives a walking step's length; on stairs a step covers one tread.
  return w +
         ": every track, the closure, the waypoint errors and the map figure treat it as one "
         "flat floor (steps on stairs are shorter on the plan than walked: a step on stairs "
         "covers a tread, about 0.3 m, but counts as a walking step, so tracks and distances run "
         "long on every flight; distances and errors are measured on the plan)";
}

}  // namespace spinpdr::pipeline
