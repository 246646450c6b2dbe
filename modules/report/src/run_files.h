#pragma once
// Reading one run's output folder into the render module's figure data.
#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

#include "spinpdr/core/track.h"
#include "spinpdr/eval/run_metrics.h"
#include "spinpdr/render/figures.h"

namespace spinpdr::report::detail {

/// Columns of a whitespace-separated numeric text file, '#' comments and blank lines skipped;
/// every row must have at least `columns` numbers (core::IoError "file:line: ..." otherwise).
std::vector<std::vector<double>> read_columns(const std::string& path, std::size_t columns);
/// read_columns keeping every k-th row (and the last), k chosen so that at most max_rows
/// remain: a figure of a 10-hour walk does not need its 360,000 heading rows in memory.
std::vector<std::vector<double>> read_columns_thinned(const std::string& path, std::size_t columns,
                                                      std::size_t max_rows);
/// io::read_track thinned the same way.
core::Track read_track_thinned(const std::string& path, std::size_t max_poses);
/// The same for a CSV file with one header line.
std::vector<std::vector<double>> read_csv_columns(const std::string& path, std::size_t columns);

/// particles_<algo>.txt: `t x y phi weight` a line, one snapshot per distinct t, in order.
std::vector<render::ParticleSnapshot> read_particles(const std::string& path);

/// A run's algorithms in metrics order, with their status.
struct AlgorithmStatus {
  std::string name;
  bool ok = false;
};
std::vector<AlgorithmStatus> algorithms_of(const eval::RunMetrics& metrics);

/// What the map figure of a walk is fitted to (render::MapFigure::focus).
struct MapFocus {
  std::vector<std::string> algorithms;  ///< empty: every track
  std::string best;                     ///< by `metric`: the one whose waypoint errors show
  std::string metric;                   ///< "waypoint p75" or "ATE"; empty when none ranks
};
/// `configured` ([render] map_algorithms) when given, and the best among them; else the
/// reference and the two best of the algorithms that gave a track and `drawn` accepts, by waypoint
/// p75 when the run has waypoints, else by ATE when it has a ground truth; every track for a walk
/// with neither.
MapFocus map_focus(const eval::RunMetrics& metrics, const std::vector<std::string>& configured,
                   const std::function<bool(const std::string&)>& drawn);

/// The run's `[heading] reference` (metrics.json `heading_reference`) when it gave a track;
/// "" when it did not run or failed.
std::string reference_algorithm(const eval::RunMetrics& metrics);

/// An algorithm's track as the map figure draws it: a PDR track begins at its own origin, so
/// it is placed where the particle stage placed it for its wall count (metrics.json
/// "map_start": x_m, y_m, heading_offset_deg); the filter's own tracks (`*_pf`,
/// `*_pf_smooth`), already in the map's frame, and runs without "map_start" stay as they are.
core::Track placed_for_map(const eval::RunMetrics& metrics, const std::string& algorithm,
                           core::Track track);

}  // namespace spinpdr::report::detail
