#pragma once
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "spinpdr/eval/run_metrics.h"
#include "spinpdr/io/text_files.h"
#include "spinpdr/pdr/step_detector.h"
#include "spinpdr/pipeline/run_config.h"

namespace spinpdr::pipeline {

struct RunOutcome {
  std::string out_dir;                    ///< OUT/<run name>
  eval::RunMetrics metrics;               ///< what metrics.json holds
  std::vector<std::string> warnings;      ///< one line each, naming the file where there is one
  std::vector<pdr::StepEvent> steps;      ///< the walking steps, for step-length fitting
  std::vector<core::Waypoint> waypoints;  ///< the run's surveyed points, if it has them
};

/// Runs every configured algorithm over the rawlog in one streaming pass (plus a short first
/// pass over the spin for the calibration) and writes into `out_root`/<run name>/:
/// track_<algo>.txt and .tum (a pose per step), heading_<algo>.txt (t psi per IMU sample),
/// steps.csv and metrics.json, each through a temporary name. An algorithm that cannot run on
/// this recording is recorded with status "error"; the run throws (core::IoError,
/// config::ConfigError) only when its input cannot be read.
RunOutcome run(const RunConfig& config, const std::string& out_root);

}  // namespace spinpdr::pipeline
