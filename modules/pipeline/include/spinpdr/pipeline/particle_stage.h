#pragma once
#include <nlohmann/json.hpp>

#include <string>
#include <utility>
#include <vector>

#include "spinpdr/eval/run_metrics.h"
#include "spinpdr/io/text_files.h"
#include "spinpdr/pipeline/run_config.h"

namespace spinpdr::pipeline {

/// What tracks are judged against (the run's ground truth and waypoints, when there are).
struct TrackReference {
  const core::Track* truth = nullptr;
  const std::vector<core::Waypoint>* waypoints = nullptr;
  double length_m = 0.0;      ///< the distance walked when known, else 0
  std::string length_source;  ///< "ground_truth", "waypoints" or "true_distance_m"
  bool closed = false;        ///< a loop: closure is judged (closed_walk.h)
  std::string closed_why;     ///< what says it is or is not one
};

/// Rejects `[particle_filter] algorithms` and `mag_algorithm` that `[heading]` does not run,
/// naming the line in `ini`, the file `config` was loaded from.
void check_particle_filter(const RunConfig& config, const config::Ini& ini);

/// The map-constrained particle filter stage of a run, after dead reckoning. With
/// `[particle_filter] enabled` it loads the map, runs the filter on the step sequence of each
/// algorithm in `[particle_filter] algorithms` (default: the heading reference), writes
/// `track_<algo>_pf.txt` (weighted mean), `track_<algo>_pf_smooth.txt` (ancestry smoother)
/// `particles_<algo>.txt` (`snapshot t_s x_m y_m phi_rad weight`) and
/// `track_<algo>_pf.confidence.txt` (the filter's own confidence per step), adds the algorithms
/// `<algo>_pf` and `<algo>_pf_smooth` to `algorithms` with the usual metric keys plus
/// `wall_crossings`, `reseeds` and `converged_step`, and `wall_crossings` to every unconstrained
/// track (placed in the map at the start pose, or at the first smoothed pose when the start is
/// unknown). Returns the top-level metrics to add (`map`, `perturb`, `map_start`), empty when there
/// is none. `tracks` are the unconstrained tracks by algorithm, `[perturb]` already applied.
nlohmann::ordered_json run_particle_stage(
    const RunConfig& config, const std::string& out_dir,
    const std::vector<std::pair<std::string, const core::Track*>>& tracks,
    const TrackReference& reference, eval::AlgorithmList& algorithms,
    std::vector<std::string>& warnings);

/// The usual metrics of a track (closure, ATE and final error against the truth, waypoint
/// errors; heading comparisons null).
eval::AlgorithmMetrics track_metrics(const core::Track& track, const TrackReference& reference);

}  // namespace spinpdr::pipeline
