#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <mrpt/maps/COccupancyGridMap2D.h>

#include "spinpdr/render/options.h"

namespace spinpdr::report {

/// Loads the occupancy grid a run's metrics.json names as "map" (an absolute path); nullopt
/// when it cannot.
using MapLoader =
    std::function<std::optional<mrpt::maps::COccupancyGridMap2D>(const std::string& path)>;

struct ReportOptions {
  render::RenderOptions render;
  /// Empty: a run's "map" is not loaded and its tracks are drawn on a metric grid.
  MapLoader map_loader;
};

struct ReportResult {
  std::vector<std::string> figures;   ///< every PNG written, absolute or as given
  std::vector<std::string> warnings;  ///< one line each, naming the file (and line) concerned
  int runs_ok = 0, runs_failed = 0;
};

/// Reads OUT/summary.json (or, without one, every OUT/<dir>/metrics.json), renders each good
/// run's figures into OUT/<run>/fig_*.png, and writes OUT/report.md and a self-contained
/// OUT/report.html (figures embedded) with the paper's Table 2 (mean heading difference from
/// the reference, degrees) and Table 3 (closure error, m and %), one column per algorithm. A
/// run with status "error" is listed with its error. A run whose files are missing or
/// malformed is reported as a warning and drawn with what is left. Throws core::IoError when
/// OUT or its summary.json cannot be read.
ReportResult write_report(const std::string& batch_out_dir, const ReportOptions& options);
ReportResult write_report(const std::string& batch_out_dir, const render::RenderOptions& options);

}  // namespace spinpdr::report
