#include "run_files.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "spinpdr/core/angles.h"
#include "spinpdr/core/errors.h"
#include "spinpdr/eval/metrics.h"
#include "spinpdr/io/text_files.h"

namespace spinpdr::report::detail {
namespace {

// Parses the numbers of one line; false when any field is not a number.
bool parse_numbers(const std::string& line, char separator, std::vector<double>& out) {
  out.clear();
  const char* p = line.c_str();
  while (true) {
    while (*p == ' ' || *p == '\t' || *p == '\r' || (separator != ' ' && *p == separator)) ++p;
    if (*p == '\0') return true;
    // from_chars (several times faster) where it reads the whole word; strtod, as before, for
    // whatever it does not take (a leading '+', hexadecimal, out of range): both round
    // correctly, so the numbers are the same.
    double v = 0.0;
    const char* end = p;
    while (*end != '\0' && *end != ' ' && *end != '\t' && *end != '\r' && *end != separator) ++end;
    const auto r = std::from_chars(p, end, v);
    if (r.ec != std::errc() || r.ptr != end) {
      char* e = nullptr;
      v = std::strtod(p, &e);
      if (e == p) return false;
      end = e;
    }
    out.push_back(v);
    p = end;
  }
}

bool is_data(const std::string& line) {
  const auto first = line.find_first_not_of(" \t\r");
  return first != std::string::npos && line[first] != '#';
}

// Every `stride`-th data row and the last one.
std::vector<std::vector<double>> read_table(const std::string& path, std::size_t columns,
                                            char separator, bool header, std::size_t stride = 1) {
  std::ifstream in(path);
  if (!in) throw core::IoError(path, "cannot be opened");
  std::vector<std::vector<double>> cols(columns);
  std::string line;
  std::vector<double> row;
  int n = 0;
  std::size_t data = 0;
  bool last_kept = true;
  while (std::getline(in, line)) {
    ++n;
    if ((header && n == 1) || !is_data(line)) continue;
    if (!parse_numbers(line, separator, row) || row.size() < columns)
      throw core::IoError(path + ":" + std::to_string(n),
                          "expected " + std::to_string(columns) + " numbers, got '" + line + "'");
    last_kept = data++ % stride == 0;
    if (last_kept)
      for (std::size_t c = 0; c < columns; ++c) cols[c].push_back(row[c]);
  }
  if (!last_kept)
    for (std::size_t c = 0; c < columns; ++c) cols[c].push_back(row[c]);
  return cols;
}

// How many data lines a file has (a cheap first pass).
std::size_t data_rows(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw core::IoError(path, "cannot be opened");
  std::size_t rows = 0;
  for (std::string line; std::getline(in, line);) rows += is_data(line);
  return rows;
}

// The stride that leaves at most max_rows of `rows` data lines.
std::size_t stride_of(std::size_t rows, std::size_t max_rows) {
  return std::max<std::size_t>(1, (rows + max_rows - 1) / std::max<std::size_t>(1, max_rows));
}

std::size_t stride_for(const std::string& path, std::size_t max_rows) {
  return stride_of(data_rows(path), max_rows);
}

}  // namespace

std::vector<std::vector<double>> read_columns(const std::string& path, std::size_t columns) {
  return read_table(path, columns, ' ', false);
}

std::vector<std::vector<double>> read_columns_thinned(const std::string& path, std::size_t columns,
                                                      std::size_t max_rows) {
  return read_table(path, columns, ' ', false, stride_for(path, max_rows));
}

core::Track read_track_thinned(const std::string& path, std::size_t max_poses) {
  const std::size_t rows = data_rows(path), stride = stride_of(rows, max_poses);
  core::Track out;
  out.reserve(rows / stride + 2);  // no doubling of a large vector while it fills
  io::TrackReader reader(path);
  std::size_t n = 0;
  bool last_kept = true;
  core::TimedPose p;
  for (; reader.next(p); ++n)
    if ((last_kept = n % stride == 0)) out.push_back(p);
  if (!last_kept) out.push_back(p);
  return out;
}

std::vector<std::vector<double>> read_csv_columns(const std::string& path, std::size_t columns) {
  return read_table(path, columns, ',', true);
}

// The particle filter's `snapshot t_s x_m y_m phi_rad weight` lines, grouped by snapshot.
std::vector<render::ParticleSnapshot> read_particles(const std::string& path) {
  const auto c = read_columns(path, 6);
  std::vector<render::ParticleSnapshot> out;
  for (std::size_t i = 0; i < c[0].size(); ++i) {
    if (i == 0 || c[0][i] != c[0][i - 1]) out.push_back({c[1][i], {}});
    out.back().particles.push_back({c[2][i], c[3][i], c[4][i], c[5][i]});
  }
  return out;
}

std::vector<AlgorithmStatus> algorithms_of(const eval::RunMetrics& metrics) {
  std::vector<AlgorithmStatus> out;
  for (const auto& [name, a] : metrics.algorithms) out.push_back({name, a.ok});
  return out;
}

MapFocus map_focus(const eval::RunMetrics& metrics, const std::vector<std::string>& configured,
                   const std::function<bool(const std::string&)>& drawn) {
  MapFocus focus;
  const bool waypoints = metrics.waypoints.has_value();
  const eval::Figure figure =
      waypoints ? &eval::AlgorithmMetrics::waypoint_p75_m : &eval::AlgorithmMetrics::ate_rmse_m;
  // With map_algorithms the best is one of them: the figure draws only those, and its caption
  // and waypoint errors name the best.
  const auto listed = [&](const std::string& n) {
    return configured.empty() ||
           std::find(configured.begin(), configured.end(), n) != configured.end();
  };
  std::vector<std::pair<double, std::string>> ranked;
  for (const auto& [name, a] : metrics.algorithms)
    if (a.ok && name != "truth" && drawn(name) && listed(name) && a.*figure)
      ranked.emplace_back(*(a.*figure), name);
  std::sort(ranked.begin(), ranked.end());
  if (!ranked.empty() && (waypoints || metrics.ground_truth)) {
    focus.metric = waypoints ? "waypoint p75" : "ATE";
    focus.best = ranked.front().second;
  }
  if (!configured.empty()) {
    focus.algorithms = configured;
    return focus;
  }
  if (focus.metric.empty()) return focus;
  const std::string reference = reference_algorithm(metrics);
  if (!reference.empty() && drawn(reference)) focus.algorithms.push_back(reference);
  for (const auto& [value, name] : ranked)
    if (focus.algorithms.size() < (reference.empty() ? 2u : 3u) && name != reference)
      focus.algorithms.push_back(name);
  return focus;
}

std::string reference_algorithm(const eval::RunMetrics& metrics) {
  if (!metrics.heading_reference) return "";
  const auto* a = eval::find(metrics.algorithms, *metrics.heading_reference);
  return a && a->ok ? *metrics.heading_reference : "";
}

core::Track placed_for_map(const eval::RunMetrics& metrics, const std::string& algorithm,
                           core::Track track) {
  const auto it = metrics.particle.find("map_start");
  if (it == metrics.particle.end() || !it->is_object() || eval::is_map_filtered(algorithm))
    return track;
  return eval::place_track(track, it->value("x_m", 0.0), it->value("y_m", 0.0),
                           it->value("heading_offset_deg", 0.0) * core::kDegToRad);
}

}  // namespace spinpdr::report::detail
