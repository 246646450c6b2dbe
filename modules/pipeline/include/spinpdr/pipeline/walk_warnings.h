#pragma once
// Warnings about a run's steps that a user needs before trusting any track of it.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "spinpdr/core/track.h"
#include "spinpdr/pdr/floor_detector.h"

namespace spinpdr::pipeline {

/// What a run knows of its steps when it ends.
struct StepFacts {
  std::size_t acc_samples = 0;  ///< samples with an accelerometer
  std::size_t detected = 0;     ///< steps while walking
  std::optional<std::size_t> true_steps;
  double estimated_distance_m = 0.0;        ///< the step lengths' sum [m]
  std::optional<double> walked_distance_m;  ///< from the truth, waypoints or the INI [m]
  std::string walked_distance_source;       ///< "ground_truth", "waypoints", "true_distance_m"
  std::size_t long_steps = 0;               ///< steps longer than kLongestStep_m
  double longest_step_m = 0.0;              ///< [m]
  double longest_step_after_s = 0.0;        ///< when, after the run's first sample [s]
};

/// The longest step a walker makes is about 1 m; this leaves room for a brisk one. A longer
/// step is the step-length model failing on an acceleration spike (a knock, a bump, a sharp
/// turn at speed): both models read the length from the step's |a| range. The particle
/// filter's [particle_filter] max_step_m has the same default, for the same reason.
constexpr double kLongestStep_m = 1.5;

/// Off by more than this share of the truth, a step count or a distance is a setup problem
/// (a threshold, a step constant for another person or phone), not the noise of a good one:
/// the step detector and a fitted step length are within a few per cent on real walks.
constexpr double kStepWarning_pct = 20.0;

/// One line each: no steps at all; a step count or a distance more than kStepWarning_pct off
/// its truth, with what to change; steps longer than kLongestStep_m. Without accelerometer samples,
/// nothing (the run says so).
std::vector<std::string> step_warnings(const StepFacts& facts);

/// When the waypoints lie on more than one floor, or the barometer sees the walk change floor:
/// which floors, how often, whether the barometer agrees with the waypoints (floors_agree),
/// and what that does to the 2-D figures and metrics. Times of changes are said in seconds
/// after t0_s (the run's first sample). nullopt for a walk on one floor.
std::optional<std::string> floor_warning(const std::vector<core::Waypoint>& waypoints,
                                         const pdr::FloorDetection* barometer = nullptr,
                                         double t0_s = 0.0);

}  // namespace spinpdr::pipeline
