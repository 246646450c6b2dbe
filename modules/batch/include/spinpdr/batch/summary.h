#pragma once
#include <nlohmann/json.hpp>
#include "spinpdr/render/options.h"

#include <optional>
#include <string>
#include <vector>

#include "spinpdr/batch/batch_config.h"
#include "spinpdr/batch/batch_run.h"

namespace spinpdr::batch {

/// One run as OUT/summary.json lists it.
struct SummaryRun {
  std::string name;
  bool ok = false;
  bool skipped = false;  ///< not run: its input is missing ([batch] skip_missing)
  std::string error;     ///< when !ok: why it failed or was skipped
  std::string dir;       ///< the run's folder, relative to OUT (its name)
};

/// OUT/summary.json:
///   {"batch": {"config": PATH, "runs_total": N, "runs_done": n, "runs_failed": f,
///              "runs_skipped": s, "interrupted": bool, "shard": null | "K/N"},
///    "runs": [{"name": ..., "status": "ok" | "error" | "skipped", "error": null | MESSAGE,
///              "dir": NAME}]}
/// runs_total counts the runs selected (the shard's, with --shard); runs_done those that
/// finished, failed and skipped ones included; runs_failed those that failed; runs_skipped
/// those skipped for a missing input ([batch] skip_missing; their "error" names the file,
/// and they have no folder). A summary without runs_skipped reads as 0. `runs` lists the finished
/// runs in batch order; an interrupted batch lists fewer than runs_total.
struct Summary {
  std::string config;
  std::size_t runs_total = 0;
  std::size_t runs_done = 0;
  std::size_t runs_failed = 0;
  std::size_t runs_skipped = 0;
  bool interrupted = false;
  std::optional<Shard> shard;
  std::vector<SummaryRun> runs;
};

Summary make_summary(const std::string& config_path, const BatchResult& result,
                     const std::optional<Shard>& shard);

nlohmann::ordered_json to_json(const Summary& s);
/// Throws core::IoError naming `where` when `j` does not have the schema above.
Summary summary_from_json(const nlohmann::json& j, const std::string& where);
Summary read_summary(const std::string& out_dir);

/// OUT/summary.csv: `run,algorithm,steps,distance_m,distance_error_pct,closed,closure_error_m,
/// closure_pct,ate_rmse_m,final_error_m,waypoint_p75_m,status`, a row per run and algorithm from
/// OUT/<dir>/metrics.json, in the order of the summary and of the algorithms in metrics.json; empty
/// cells for null metrics; a failed run is one row with an empty algorithm and status `error`, a
/// skipped one the same with status `skipped`.
std::string summary_csv(const Summary& s, const std::string& out_dir);

/// Writes OUT/summary.json and OUT/summary.csv, each atomically.
void write_summary(const std::string& out_dir, const Summary& s);

/// The run folders in `out_dir` (sub-folders with a metrics.json) that are none of
/// `run_names`, sorted: what an earlier batch left there. They are kept (nothing is deleted),
/// but summary.csv, summary.json and the report list only this batch's runs.
std::vector<std::string> earlier_run_folders(const std::string& out_dir,
                                             const std::vector<std::string>& run_names);
/// The warning for them: "OUT holds 2 run folders of an earlier batch (a, b): ...", or empty.
std::string earlier_runs_warning(const std::string& out_dir,
                                 const std::vector<std::string>& folders);

/// Everything a finished batch (or a merge) does once OUT/summary.json and summary.csv are
/// written: `spinpdr run` and `spinpdr merge` both end here. Writes the figures and
/// OUT/report.md and report.html (report::write_report), loading the floor plan of runs
/// whose particle filter ran; returns the report's warnings, one line each.
std::vector<std::string> finish_batch(const std::string& out_dir,
                                      const render::RenderOptions& render);

}  // namespace spinpdr::batch
