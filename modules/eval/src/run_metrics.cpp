#include "spinpdr/eval/run_metrics.h"

#include <sstream>

#include "spinpdr/core/errors.h"

namespace spinpdr::eval {
namespace {

using Json = nlohmann::ordered_json;

template <typename T>
Json or_null(const std::optional<T>& v) {
  return v ? Json(*v) : Json(nullptr);
}

// Where in a metrics file a key is: the file, and the entry inside it ("" at the top).
struct Where {
  const std::string& file;
  std::string inside;
};

[[noreturn]] void fail(const Where& w, const std::string& key, const std::string& why) {
  throw core::IoError(w.file, w.inside + "\"" + key + "\" " + why);
}

// A key that must be there, of type T or (for optionals) null.
template <typename T>
T required(const nlohmann::json& j, const char* key, const Where& w) {
  if (!j.is_object() || !j.contains(key)) fail(w, key, "is missing");
  try {
    return j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    fail(w, key, "has the wrong type");
  }
}

template <typename T>
std::optional<T> nullable(const nlohmann::json& j, const char* key, const Where& w) {
  if (!j.is_object() || !j.contains(key) || j.at(key).is_null()) return std::nullopt;
  return required<T>(j, key, w);
}

}  // namespace

const std::vector<SchemaRow>& algorithm_schema() {
  static const std::vector<SchemaRow> rows = {
      {"status", "-", "`ok`, or `error` when the algorithm could not run (then `error` says why)"},
      {"causal", "-",
       "`true` when its heading at a sample needs only the samples up to it (it could run live)"},
      {"delay_s", "s",
       "causal ones: how long after a sample its heading is final (null: not causal)"},
      {"calibration", "-",
       "the field calibration it used (`spin`, `motion`, `factory`, `fallback: ...`; null: none)"},
      {"steps", "-", "steps in its track (batch methods: those kept)"},
      {"distance_m", "m", "distance its track walked"},
      {"closure_error_m", "m",
       "distance from its first pose to its last; null unless the walk is `closed`"},
      {"closure_pct", "%", "closure over the distance walked (`distance_source`); loops only"},
      {"distance_error_pct", "%",
       "its distance minus the walked one, over the walked one (null when that is unknown)"},
      {"distance_source", "-",
       "`ground_truth`, `waypoints`, `true_distance_m` ([input]) or `estimated` (its own)"},
      {"ate_rmse_m", "m", "position RMSE against the ground truth after SE(2) alignment"},
      {"final_error_m", "m", "last-pose error, the track started on the truth"},
      {"heading_vs_reference_rad", "rad",
       "mean heading minus `[heading] reference`'s while walking (the paper's Table 2)"},
      {"heading_rmse_rad", "rad", "heading RMSE against the ground truth's while walking"},
      {"waypoint_mean_m", "m", "mean distance from each surveyed waypoint"},
      {"waypoint_p75_m", "m", "75th percentile of those distances"},
      {"waypoint_max_m", "m", "largest of them"},
      {"waypoint_aligned_mean_m", "m", "the same after SE(2) alignment to the waypoints"},
      {"waypoint_aligned_p75_m", "m", "75th percentile after alignment"},
      {"waypoint_aligned_max_m", "m", "largest after alignment"},
      {"error", "-", "why it could not run (only with status `error`)"},
      {"aligned_to", "-", "gyro-only methods: whose frame they start in (null: none)"},
      {"standing_steps_dropped", "-", "batch methods: steps found while standing, left out"},
      {"diagnostics", "-",
       "the estimator's own counts (e.g. fused's gate decisions); for spincal, magnetic and "
       "spincal3d also `walk_field_samples` and `walk_field_turn_ok_pct`: the walk's share of "
       "fields that turned with the gyro"},
      {"wall_crossings", "-", "with a particle filter: the track's steps through walls"},
      {"reseeds", "-", "particle-filter tracks: times the cloud died and was re-seeded"},
      {"converged_step", "-",
       "particle-filter tracks: the step from which the filter itself, without the truth, "
       "judges it converged to the end (at least 20 steps): its main mode holds "
       "`converged_weight` of the weight, the cloud's spread is at most `converged_spread_m` "
       "([particle_filter]), and the PDR's errors it learnt are within twice its priors' spreads "
       "(`scale_spread`, `bias_spread_deg`); null: never"},
      {"pdr_step_scale", "-",
       "particle-filter tracks: the PDR's step lengths over those the map allows, as the cloud "
       "at the last step sees them (compare [perturb] step_scale); null unless converged there"},
      {"pdr_step_scale_sd", "-", "the cloud's standard deviation of it"},
      {"pdr_heading_bias_deg", "deg",
       "particle-filter tracks: the PDR heading minus the map's, the same way (compare [perturb] "
       "heading_bias_deg; `heading_offset_deg` left out); null unless converged there"},
      {"pdr_heading_bias_sd_deg", "deg", "the cloud's standard deviation of it"},
  };
  return rows;
}

const std::vector<SchemaRow>& floors_schema() {
  static const std::vector<SchemaRow> rows = {
      {"pressure", "-", "the pressure file read (`[input] pressure`, or `<rawlog>_pressure.txt`)"},
      {"samples", "-", "pressure samples in it"},
      {"storey_height_m", "m", "`[floors] storey_height_m`: a change of one floor"},
      {"change_count", "-", "floor changes the barometer sees"},
      {"changes", "-",
       "each change: `t_s` (halfway through it, UNIX s), `from`, `to` (floors relative to the "
       "start floor), `altitude_change_m`"},
      {"waypoints_agree", "-",
       "whether its floors match the waypoints' at every waypoint (relative to the first); "
       "null without waypoints"},
  };
  return rows;
}

namespace {

void table(std::ostringstream& o, const std::vector<SchemaRow>& rows) {
  o << "| key | unit | meaning |\n|---|---|---|\n";
  for (const auto& r : rows)
    o << "| `" << r.key << "` | " << r.unit << " | " << r.meaning << " |\n";
}

}  // namespace

std::string schema_markdown() {
  std::ostringstream o;
  table(o, algorithm_schema());
  o << "\nmetrics.json's `floors` (null without a pressure file) holds:\n\n";
  table(o, floors_schema());
  return o.str();
}

Json to_json(const FloorMetrics& f) {
  Json changes = Json::array();
  for (const auto& c : f.changes)
    changes.push_back({{"t_s", c.t_s},
                       {"from", c.from},
                       {"to", c.to},
                       {"altitude_change_m", c.altitude_change_m}});
  return {{"pressure", f.pressure},
          {"samples", f.samples},
          {"storey_height_m", f.storey_height_m},
          {"change_count", f.changes.size()},
          {"changes", changes},
          {"waypoints_agree", or_null(f.waypoints_agree)}};
}

FloorMetrics floor_metrics_from_json(const nlohmann::json& j, const std::string& file) {
  const Where where{file, "floors: "};
  FloorMetrics f;
  f.pressure = required<std::string>(j, "pressure", where);
  f.samples = required<std::size_t>(j, "samples", where);
  f.storey_height_m = required<double>(j, "storey_height_m", where);
  const auto count = required<std::size_t>(j, "change_count", where);
  const auto changes = required<nlohmann::json>(j, "changes", where);
  if (!changes.is_array()) fail(where, "changes", "is not a list");
  for (const auto& c : changes) {
    const Where in_change{file, "floors: changes: "};
    f.changes.push_back({required<double>(c, "t_s", in_change), required<int>(c, "from", in_change),
                         required<int>(c, "to", in_change),
                         required<double>(c, "altitude_change_m", in_change)});
  }
  if (count != f.changes.size()) fail(where, "change_count", "is not the number of changes");
  f.waypoints_agree = nullable<bool>(j, "waypoints_agree", where);
  return f;
}

Json to_json(const AlgorithmMetrics& m) {
  Json j = {{"status", m.ok ? "ok" : "error"},
            {"causal", m.causal},
            {"delay_s", or_null(m.delay_s)},
            {"calibration", or_null(m.calibration)},
            {"steps", m.steps},
            {"distance_m", or_null(m.distance_m)},
            {"closure_error_m", or_null(m.closure_error_m)},
            {"closure_pct", or_null(m.closure_pct)},
            {"distance_error_pct", or_null(m.distance_error_pct)},
            {"distance_source", or_null(m.distance_source)},
            {"ate_rmse_m", or_null(m.ate_rmse_m)},
            {"final_error_m", or_null(m.final_error_m)},
            {"heading_vs_reference_rad", or_null(m.heading_vs_reference_rad)},
            {"heading_rmse_rad", or_null(m.heading_rmse_rad)},
            {"waypoint_mean_m", or_null(m.waypoint_mean_m)},
            {"waypoint_p75_m", or_null(m.waypoint_p75_m)},
            {"waypoint_max_m", or_null(m.waypoint_max_m)},
            {"waypoint_aligned_mean_m", or_null(m.waypoint_aligned_mean_m)},
            {"waypoint_aligned_p75_m", or_null(m.waypoint_aligned_p75_m)},
            {"waypoint_aligned_max_m", or_null(m.waypoint_aligned_max_m)}};
  if (m.error) j["error"] = *m.error;
  if (m.relative) j["aligned_to"] = or_null(m.aligned_to);
  if (m.standing_steps_dropped) j["standing_steps_dropped"] = *m.standing_steps_dropped;
  for (const auto& [key, value] : m.diagnostics) j["diagnostics"][key] = value;
  if (m.wall_crossings) j["wall_crossings"] = *m.wall_crossings;
  if (m.reseeds) j["reseeds"] = *m.reseeds;
  if (m.reseeds) {
    j["converged_step"] = or_null(m.converged_step);
    j["pdr_step_scale"] = or_null(m.pdr_step_scale);
    j["pdr_step_scale_sd"] = or_null(m.pdr_step_scale_sd);
    j["pdr_heading_bias_deg"] = or_null(m.pdr_heading_bias_deg);
    j["pdr_heading_bias_sd_deg"] = or_null(m.pdr_heading_bias_sd_deg);
  }
  return j;
}

AlgorithmMetrics algorithm_metrics_from_json(const nlohmann::json& j, const std::string& file,
                                             const std::string& algorithm) {
  const Where where{file, algorithm + ": "};
  AlgorithmMetrics m;
  const auto status = required<std::string>(j, "status", where);
  if (status != "ok" && status != "error") fail(where, "status", "is neither ok nor error");
  m.ok = status == "ok";
  m.causal = required<bool>(j, "causal", where);
  m.delay_s = nullable<double>(j, "delay_s", where);
  m.error = nullable<std::string>(j, "error", where);
  m.calibration = nullable<std::string>(j, "calibration", where);
  m.steps = required<std::size_t>(j, "steps", where);
  m.distance_m = nullable<double>(j, "distance_m", where);
  m.closure_error_m = nullable<double>(j, "closure_error_m", where);
  m.closure_pct = nullable<double>(j, "closure_pct", where);
  m.distance_error_pct = nullable<double>(j, "distance_error_pct", where);
  m.distance_source = nullable<std::string>(j, "distance_source", where);
  m.ate_rmse_m = nullable<double>(j, "ate_rmse_m", where);
  m.final_error_m = nullable<double>(j, "final_error_m", where);
  m.heading_vs_reference_rad = nullable<double>(j, "heading_vs_reference_rad", where);
  m.heading_rmse_rad = nullable<double>(j, "heading_rmse_rad", where);
  m.waypoint_mean_m = nullable<double>(j, "waypoint_mean_m", where);
  m.waypoint_p75_m = nullable<double>(j, "waypoint_p75_m", where);
  m.waypoint_max_m = nullable<double>(j, "waypoint_max_m", where);
  m.waypoint_aligned_mean_m = nullable<double>(j, "waypoint_aligned_mean_m", where);
  m.waypoint_aligned_p75_m = nullable<double>(j, "waypoint_aligned_p75_m", where);
  m.waypoint_aligned_max_m = nullable<double>(j, "waypoint_aligned_max_m", where);
  m.relative = j.contains("aligned_to");
  m.aligned_to = nullable<std::string>(j, "aligned_to", where);
  m.standing_steps_dropped = nullable<std::size_t>(j, "standing_steps_dropped", where);
  if (j.contains("diagnostics")) {
    const auto diagnostics = required<nlohmann::json>(j, "diagnostics", where);
    for (const auto& [key, value] : diagnostics.items()) {
      if (!value.is_number()) fail(where, "diagnostics", "holds a value that is no number");
      m.diagnostics.emplace_back(key, value.get<double>());
    }
  }
  m.wall_crossings = nullable<std::size_t>(j, "wall_crossings", where);
  m.reseeds = nullable<std::size_t>(j, "reseeds", where);
  m.converged_step = nullable<std::size_t>(j, "converged_step", where);
  m.pdr_step_scale = nullable<double>(j, "pdr_step_scale", where);
  m.pdr_step_scale_sd = nullable<double>(j, "pdr_step_scale_sd", where);
  m.pdr_heading_bias_deg = nullable<double>(j, "pdr_heading_bias_deg", where);
  m.pdr_heading_bias_sd_deg = nullable<double>(j, "pdr_heading_bias_sd_deg", where);
  return m;
}

void set_waypoint_errors(AlgorithmMetrics& m, const WaypointErrors& w) {
  m.waypoint_mean_m = w.mean_m;
  m.waypoint_p75_m = w.p75_m;
  m.waypoint_max_m = w.max_m;
  m.waypoint_aligned_mean_m = w.aligned_mean_m;
  m.waypoint_aligned_p75_m = w.aligned_p75_m;
  m.waypoint_aligned_max_m = w.aligned_max_m;
}

const AlgorithmMetrics* find(const AlgorithmList& all, const std::string& algorithm) {
  for (const auto& [name, m] : all)
    if (name == algorithm) return &m;
  return nullptr;
}

AlgorithmMetrics* find(AlgorithmList& all, const std::string& algorithm) {
  for (auto& [name, m] : all)
    if (name == algorithm) return &m;
  return nullptr;
}

Json to_json(const RunMetrics& m) {
  Json steps = {{"detected", m.steps.detected},
                {"during_spin_ignored", m.steps.during_spin_ignored},
                {"true", or_null(m.steps.true_steps)},
                {"error", or_null(m.steps.error)}};
  Json algorithms = Json::object();
  for (const auto& [name, a] : m.algorithms) algorithms[name] = to_json(a);
  Json j = {{"run", m.run},
            {"rawlog", m.rawlog},
            {"samples", m.samples},
            {"t0_s", m.t0_s},
            {"duration_s", m.duration_s},
            {"heading_reference", or_null(m.heading_reference)},
            {"walk_start_s", m.walk_start_s},
            {"walk_start_source", m.walk_start_source},
            {"ground_truth", or_null(m.ground_truth)},
            {"waypoints", or_null(m.waypoints)},
            {"walked_distance_m", or_null(m.walked_distance_m)},
            {"walked_distance_source", or_null(m.walked_distance_source)},
            {"closed", m.closed},
            {"closed_why", m.closed_why},
            {"calibration", m.calibration},
            {"calibration_3d", m.calibration_3d},
            {"steps", steps},
            {"floors", m.floors ? to_json(*m.floors) : Json(nullptr)},
            {"algorithms", algorithms},
            {"warnings", m.warnings},
            {"diagnostics", m.diagnostics}};
  for (const auto& [key, value] : m.particle.items()) j[key] = value;
  return j;
}

RunMetrics run_metrics_from_json(const Json& j, const std::string& file) {
  const Where where{file, ""}, in_steps{file, "steps: "};
  RunMetrics m;
  m.run = required<std::string>(j, "run", where);
  m.rawlog = required<std::string>(j, "rawlog", where);
  m.samples = required<std::uint64_t>(j, "samples", where);
  m.t0_s = required<double>(j, "t0_s", where);
  m.duration_s = required<double>(j, "duration_s", where);
  m.heading_reference = nullable<std::string>(j, "heading_reference", where);
  m.walk_start_s = required<double>(j, "walk_start_s", where);
  m.walk_start_source = required<std::string>(j, "walk_start_source", where);
  m.ground_truth = nullable<std::string>(j, "ground_truth", where);
  m.waypoints = nullable<std::string>(j, "waypoints", where);
  m.walked_distance_m = nullable<double>(j, "walked_distance_m", where);
  m.walked_distance_source = nullable<std::string>(j, "walked_distance_source", where);
  m.closed = required<bool>(j, "closed", where);
  m.closed_why = required<std::string>(j, "closed_why", where);
  m.calibration = j.value("calibration", Json(nullptr));
  m.calibration_3d = j.value("calibration_3d", Json(nullptr));
  const auto steps = required<nlohmann::json>(j, "steps", where);
  m.steps.detected = required<std::size_t>(steps, "detected", in_steps);
  m.steps.during_spin_ignored = required<std::size_t>(steps, "during_spin_ignored", in_steps);
  m.steps.true_steps = nullable<std::size_t>(steps, "true", in_steps);
  m.steps.error = nullable<long long>(steps, "error", in_steps);
  // Absent in the metrics of runs before the barometer was read: null.
  if (j.contains("floors") && !j.at("floors").is_null())
    m.floors = floor_metrics_from_json(j.at("floors"), file);
  const auto& algorithms = j.contains("algorithms") ? j.at("algorithms") : Json();
  if (!algorithms.is_object()) fail(where, "algorithms", "is not an object");
  for (const auto& [name, a] : algorithms.items())
    m.algorithms.emplace_back(name, algorithm_metrics_from_json(a, file, name));
  m.warnings = required<std::vector<std::string>>(j, "warnings", where);
  m.diagnostics = j.value("diagnostics", Json(nullptr));
  for (const char* key : {"perturb", "map", "map_start"})
    if (j.contains(key)) m.particle[key] = j.at(key);
  return m;
}

}  // namespace spinpdr::eval
