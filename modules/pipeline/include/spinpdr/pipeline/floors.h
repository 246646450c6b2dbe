#pragma once
// A run's floors: the barometer's pressure file read as floor changes (pdr/floor_detector.h),
// written to floors.txt and metrics.json, and held against the waypoints' floors.
#include <optional>
#include <string>
#include <vector>

#include "spinpdr/core/track.h"
#include "spinpdr/eval/run_metrics.h"
#include "spinpdr/pdr/floor_detector.h"
#include "spinpdr/pipeline/run_config.h"

namespace spinpdr::pipeline {

/// What the barometer said of one run.
struct RunFloors {
  pdr::FloorDetection detection;
  eval::FloorMetrics metrics;
};

/// Whether the barometer's floors match the waypoints': at every waypoint its floor relative
/// to the one at the first waypoint is the waypoint's floor relative to the first waypoint's,
/// and it changes floor as often between the first and the last waypoint as they do. nullopt
/// without waypoints.
std::optional<bool> floors_agree(const std::vector<pdr::FloorChange>& changes,
                                 const std::vector<core::Waypoint>& waypoints);

/// Detects the floors of `pressure` (read from `[input] pressure`) with `[floors]`, writes
/// `out_dir/floors.txt` (`t_s floor altitude_m` per pressure sample) and fills the metrics.
RunFloors detect_run_floors(const RunConfig& config, const core::PressureSeries& pressure,
                            const std::string& out_dir,
                            const std::vector<core::Waypoint>* waypoints);

}  // namespace spinpdr::pipeline
