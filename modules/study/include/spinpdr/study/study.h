#pragma once
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "spinpdr/io/import.h"

namespace spinpdr::study {

/// A recording taken from its original format through `spinpdr import` and `spinpdr run`, in
/// a scratch folder: the figures of that run.
struct RecordingRun {
  std::string name;                ///< the input's file name without extension
  nlohmann::ordered_json metrics;  ///< the run's metrics.json
};

/// Imports `input` as `format` into `work_dir`, writes a run INI there from `run_ini_body`
/// (the sections after [input]; the rawlog is filled in), runs it and returns its metrics.
/// Throws what import and run throw.
RecordingRun import_and_run(io::ImportFormat format, const std::string& input,
                            const std::string& run_ini_body, const std::string& work_dir,
                            const io::ImportOptions& import_options = {});

/// Files in `dir` whose names end with `suffix`, sorted.
std::vector<std::string> files_in(const std::string& dir, const std::string& suffix);

/// A Markdown table of detected against true step counts, one row per run, with the error in
/// steps and percent ("-" where the truth is unknown).
std::string step_count_table(const std::vector<RecordingRun>& runs);

}  // namespace spinpdr::study
