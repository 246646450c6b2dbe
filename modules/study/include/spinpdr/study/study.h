#pragma once
#include <optional>
#include <string>
#include <vector>

#include "spinpdr/eval/run_metrics.h"
#include "spinpdr/io/import.h"
#include "spinpdr/pdr/step_detector.h"
#include "spinpdr/pipeline/step_fit.h"

namespace spinpdr::study {

/// A recording taken from its original format through `spinpdr import` and `spinpdr run`, in
/// a scratch folder: the figures of that run.
struct RecordingRun {
  std::string name;                        ///< the input's file name without extension
  eval::RunMetrics metrics;                ///< the run's metrics.json
  std::vector<pdr::StepEvent> steps = {};  ///< every step detected while walking (steps.csv)
  /// fit-steps' constants for this run; nullopt where fit_step_length gives none (walked
  /// distance unknown, or no step to fit)
  std::optional<pipeline::StepFit> step_fit = std::nullopt;
};

/// Imports `input` as `format` into `work_dir`, writes a run INI there from `run_ini_body`
/// (the sections after [input]; the rawlog is filled in), runs it and returns its metrics,
/// steps and step-length fit.
/// Throws what import and run throw.
RecordingRun import_and_run(io::ImportFormat format, const std::string& input,
                            const std::string& run_ini_body, const std::string& work_dir,
                            const io::ImportOptions& import_options = {});

/// Files in `dir` whose names end with `suffix`, sorted.
std::vector<std::string> files_in(const std::string& dir, const std::string& suffix);

/// A Markdown table of detected against true step counts, one row per run, with the error in
/// steps and percent ("-" where the truth is unknown).
std::string step_count_table(const std::vector<RecordingRun>& runs);

/// A Markdown table of what fused's disturbance gates let through, one row per run, from
/// metrics.json's fused diagnostics: the share of magnetometer samples whose norm and dip
/// passed, whose turn agreed with the gyro's, and that corrected the heading ("-" where fused
/// did not run).
std::string fused_gate_table(const std::vector<RecordingRun>& runs);

/// Per run and algorithm, closure % / waypoint p75 m / aligned waypoint p75 m (metrics.json
/// closure_pct, waypoint_p75_m, waypoint_aligned_p75_m) as a Markdown table headed
/// `run_column`, '-' where an algorithm could not run; with `median_row`, a last row of the
/// medians over the runs ('-' unless every run has the figure).
std::string waypoint_table(const std::vector<RecordingRun>& runs, const std::string& run_column,
                           bool median_row);

/// The run INI body (the sections after [input]) that the runs of `batch_ini` share: every
/// section but [batch], [input] and [run.*], as written there. So that the studies of the IPIN
/// trials (config_ini/real/ipin2023.ini) run them exactly as `spinpdr run` does. Relative
/// paths in those sections would move to the new INI's folder; ipin2023.ini has none.
std::string shared_run_sections(const std::string& batch_ini);

/// closure_pct per run and algorithm (null where an algorithm could not run).
struct ClosureTable {
  std::vector<std::string> algorithms;  ///< in the runs' order
  std::vector<std::string> runs;
  std::vector<std::vector<std::optional<double>>> closure_pct;  ///< [run][algorithm]
  /// The algorithm with the smallest closure per run (empty when none ran).
  std::vector<std::string> best;
  /// Runs on which one of `names` has the best closure of all.
  int best_count(const std::vector<std::string>& names) const;
};
/// `except`: algorithms left out of the table (as if they had not run).
ClosureTable closure_table(const std::vector<RecordingRun>& runs,
                           const std::vector<std::string>& except = {});
/// The table in Markdown, best per row in bold, with a last column naming it.
std::string to_markdown(const ClosureTable& table);

}  // namespace spinpdr::study
