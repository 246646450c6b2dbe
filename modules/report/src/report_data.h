#pragma once
// What the report pages show, gathered before any page is written.
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "spinpdr/eval/run_metrics.h"

namespace spinpdr::report::detail {

struct FigureFile {
  std::string file;  ///< relative to OUT, forward slashes
  std::string caption;
  std::string alt;
  std::string png;  ///< the bytes, for embedding
  int width_px = 0, height_px = 0;
};

struct RunEntry {
  std::string name;
  std::string dir;                          ///< relative to OUT
  std::string status;                       ///< "ok" | "error"
  std::string error;                        ///< the run's error, when status is "error"
  std::optional<eval::RunMetrics> metrics;  ///< empty when not read
  std::vector<FigureFile> figures;
  std::vector<std::string> notes;  ///< this run's warnings (missing or malformed files)
};

struct Batch {
  std::string title;
  nlohmann::ordered_json info;  ///< summary.json "batch", or null
  std::vector<RunEntry> runs;
  std::vector<std::string> algorithms;  ///< every algorithm of any run, in first-seen order
};

struct Table {
  std::string caption;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> notes;  ///< below the table: why cells are empty
};

/// The tables of the report, in page order.
struct Tables {
  Table overview, heading, closure;
  std::vector<Table> runs;  ///< run_table() of each run, in batch order
  /// The batch's tables, in page order: Table 1, 2, 3.
  std::vector<const Table*> batch() const { return {&overview, &heading, &closure}; }
};

/// Table 1: the runs, what they recorded and what they are judged against.
Table overview_table(const Batch& batch);

/// The paper's Table 2: mean heading difference from the reference [deg], a row per run and a
/// mean row over the runs that have a value; a note per run whose reference gave none.
Table heading_table(const Batch& batch);
/// The paper's Table 3: closure error [m] and as a share of the distance [%].
Table closure_table(const Batch& batch);
/// One run: a row per algorithm with its status, steps, distance, closure (or final error),
/// ATE and waypoint error; columns that no algorithm of the run has are left out.
Table run_table(const RunEntry& run);
/// Every table of the report, each built once for both pages.
Tables report_tables(const Batch& batch);

std::string markdown_page(const Batch& batch, const Tables& tables);
std::string html_page(const Batch& batch, const Tables& tables);
/// Text with &, <, >, " and ' escaped.
std::string html_escape(const std::string& s);

}  // namespace spinpdr::report::detail
