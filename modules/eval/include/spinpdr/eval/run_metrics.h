#pragma once
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "spinpdr/eval/metrics.h"

namespace spinpdr::eval {

/// One algorithm's track as metrics.json "algorithms" holds it. Distances in metres, headings
/// in radians; null (nullopt) where nothing can be measured.
struct AlgorithmMetrics {
  bool ok = true;  ///< "status": "ok", or "error" (then `error` says why)
  std::optional<std::string> error;
  /// The field calibration it used: "spin", a 3-D source ("motion", "factory", ...), a
  /// "fallback: ..." after a failed fit, or "none (the raw field)"; null: no magnetometer.
  std::optional<std::string> calibration;
  std::size_t steps = 0;                           ///< the steps its track has
  std::optional<double> distance_m;                ///< the distance its track walked [m]
  std::optional<double> closure_error_m;           ///< from its start to its end, loops only [m]
  std::optional<double> closure_pct;               ///< closure over the distance walked [%]
  std::optional<double> distance_error_pct;        ///< its distance against the walked one [%]
  std::optional<std::string> distance_source;      ///< "ground_truth" | "waypoints" | "estimated"
  std::optional<double> ate_rmse_m;                ///< after SE(2) alignment to the truth [m]
  std::optional<double> final_error_m;             ///< last pose, track started on the truth [m]
  std::optional<double> heading_vs_reference_rad;  ///< the paper's Table 2 [rad]
  std::optional<double> heading_rmse_rad;          ///< against the truth's heading [rad]
  std::optional<double> waypoint_mean_m, waypoint_p75_m, waypoint_max_m;  ///< [m]
  std::optional<double> waypoint_aligned_mean_m, waypoint_aligned_p75_m,
      waypoint_aligned_max_m;  ///< after SE(2) alignment to the waypoints [m]
  /// Gyro-only methods: "aligned_to", the algorithm whose frame they start in (null: none).
  bool relative = false;
  std::optional<std::string> aligned_to;
  std::optional<std::size_t> standing_steps_dropped;        ///< batch methods' left-out steps
  std::vector<std::pair<std::string, double>> diagnostics;  ///< the estimator's own counts
  std::optional<std::size_t> wall_crossings;                ///< with the particle filter's map
  std::optional<std::size_t> reseeds;                       ///< the particle filter's own tracks
  /// Particle-filter tracks (written with reseeds): the step from which the filter itself
  /// judges it converged; null: never.
  std::optional<std::size_t> converged_step;
  /// Particle-filter tracks: the PDR's errors as the converged cloud sees them (null unless
  /// the filter judges itself converged at the last step): its step lengths over the map's, and
  /// its heading minus the map's [deg] (as [perturb] step_scale and heading_bias_deg), each
  /// with the cloud's standard deviation.
  std::optional<double> pdr_step_scale, pdr_step_scale_sd;
  std::optional<double> pdr_heading_bias_deg, pdr_heading_bias_sd_deg;
  /// Whether its heading at a sample depends only on the samples up to it (it could run live);
  /// false for the batch methods, which need the whole walk, and the particle stage's tracks.
  bool causal = false;
  /// Causal ones: how long after a sample its heading is final [s] (0: at that sample).
  std::optional<double> delay_s;
};

/// One figure of an algorithm's metrics, for tables and studies that pick one:
/// `&AlgorithmMetrics::closure_pct`.
using Figure = std::optional<double> AlgorithmMetrics::*;

/// A run's algorithms by name, in run order.
using AlgorithmList = std::vector<std::pair<std::string, AlgorithmMetrics>>;
/// The entry of `algorithm`, or null.
const AlgorithmMetrics* find(const AlgorithmList& all, const std::string& algorithm);
AlgorithmMetrics* find(AlgorithmList& all, const std::string& algorithm);

/// Copies the six waypoint errors.
void set_waypoint_errors(AlgorithmMetrics& m, const WaypointErrors& w);

/// metrics.json "steps".
struct StepMetrics {
  std::size_t detected = 0;               ///< walking steps
  std::size_t during_spin_ignored = 0;    ///< steps before the walk's start, in place
  std::optional<std::size_t> true_steps;  ///< "true": from the true steps file
  std::optional<long long> error;         ///< detected minus true
};

/// One floor change the barometer saw (metrics.json "floors" "changes").
struct FloorChangeMetrics {
  double t_s = 0.0;                ///< halfway through the change [s, UNIX]
  int from = 0, to = 0;            ///< floors relative to the start floor
  double altitude_change_m = 0.0;  ///< [m]
};

/// metrics.json "floors": what the barometer says of the walk (null without a pressure file).
struct FloorMetrics {
  std::string pressure;  ///< the pressure file read
  std::size_t samples = 0;
  double storey_height_m = 0.0;  ///< [floors] storey_height_m [m]
  std::vector<FloorChangeMetrics> changes;
  /// Whether the barometer's floors (relative to the first waypoint's) are the waypoints'
  /// floors at every waypoint; null without waypoints.
  std::optional<bool> waypoints_agree;
};

/// Everything metrics.json holds: one run.
struct RunMetrics {
  std::string run;
  std::string rawlog;
  std::uint64_t samples = 0;
  double t0_s = 0.0;        ///< the first sample [s, UNIX]
  double duration_s = 0.0;  ///< from the first sample to the last [s]
  /// `[heading] reference`, the algorithm Table 2 is against; null when it did not run.
  std::optional<std::string> heading_reference;
  double walk_start_s = 0.0;  ///< [s, UNIX]
  std::string walk_start_source;
  std::optional<std::string> ground_truth, waypoints;  ///< the files, when there are
  std::optional<double> walked_distance_m;             ///< from the truth or waypoints [m]
  std::optional<std::string> walked_distance_source;
  bool closed = false;     ///< a loop, whose closure error is judged
  std::string closed_why;  ///< what says so, e.g. "the ground truth ends 0.4 m from its start"
  /// The fits' own reports (their keys depend on how the fit went; see the README).
  nlohmann::ordered_json calibration, calibration_3d;
  StepMetrics steps;
  std::optional<FloorMetrics> floors;  ///< with a pressure file
  AlgorithmList algorithms;
  std::vector<std::string> warnings;
  nlohmann::ordered_json diagnostics;  ///< the report's side files
  /// The particle stage's: [perturb] when active, the map, where tracks were placed on it.
  nlohmann::ordered_json particle;
};

nlohmann::ordered_json to_json(const AlgorithmMetrics& m);
nlohmann::ordered_json to_json(const RunMetrics& m);
nlohmann::ordered_json to_json(const FloorMetrics& m);
/// Throws core::IoError "FILE: floors: \"key\" ..." when `j` does not have the schema.
FloorMetrics floor_metrics_from_json(const nlohmann::json& j, const std::string& file);
/// Throws core::IoError "FILE: ALGORITHM: \"key\" is missing" (or "has the wrong type") when
/// `j`, read from `file`, does not have the schema.
AlgorithmMetrics algorithm_metrics_from_json(const nlohmann::json& j, const std::string& file,
                                             const std::string& algorithm);
/// The same for a whole metrics.json: "FILE: \"key\" ...", "FILE: steps: ...".
RunMetrics run_metrics_from_json(const nlohmann::ordered_json& j, const std::string& file);

/// One row of the schema table (README "metrics.json"): key, unit, meaning.
struct SchemaRow {
  std::string key, unit, meaning;
};
/// The keys of an "algorithms" entry, in the order metrics.json writes them.
const std::vector<SchemaRow>& algorithm_schema();
/// The keys of "floors", in the order metrics.json writes them.
const std::vector<SchemaRow>& floors_schema();
/// algorithm_schema() and floors_schema() as Markdown tables.
std::string schema_markdown();

}  // namespace spinpdr::eval
