#pragma once
#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

#include "spinpdr/io/text_files.h"
#include "spinpdr/pdr/dead_reckoning.h"
#include "spinpdr/pdr/heading.h"
#include "spinpdr/pdr/step_detector.h"
#include "spinpdr/pipeline/calibration.h"
#include "spinpdr/pipeline/run_config.h"

namespace spinpdr::pipeline {

/// The second pass: feeds every sample to the step detector and to every algorithm, streams
/// the heading files, builds the tracks, and at the end writes the tracks, steps.csv and
/// metrics.json.
class RunWriter {
 public:
  RunWriter(const RunConfig& config, std::string out_dir, const Calibrations& calibrations,
            double rate_hz);
  void add(const pdr::BodySample& sample);
  /// Writes every output and returns the metrics (also in metrics.json). Appends to
  /// `warnings` a line for every algorithm that could not run and for a missing accelerometer.
  nlohmann::ordered_json finish(double t0_s, std::vector<std::string>& warnings);

 private:
  struct Algorithm {
    std::string name;
    std::unique_ptr<pdr::HeadingEstimator> estimator;
    std::string error;
    pdr::DeadReckoning dr;
    std::unique_ptr<io::AtomicTextFile> heading_file;
    std::unique_ptr<io::AtomicTextFile> attitude_file;  ///< MARG filters only
  };
  struct Step {
    pdr::StepEvent event;
    double length_m = 0.0;
  };
  void on_step(const pdr::StepEvent& event);
  void align_relative_estimators();
  nlohmann::ordered_json algorithm_metrics(Algorithm& a, const io::Track* truth,
                                           double truth_length_m);
  nlohmann::ordered_json steps_metrics() const;

  const RunConfig& config_;
  std::string out_dir_;
  const Calibrations& calibrations_;
  pdr::StepDetector detector_;
  std::vector<Algorithm> algorithms_;
  std::vector<Step> steps_;
  std::uint64_t samples_ = 0, spin_steps_ = 0, acc_samples_ = 0;
  double walk_start_s_ = 0.0;  ///< UNIX time, from the first pass
  bool aligned_ = false;
  std::string aligned_to_;  ///< the algorithm the gyro-only ones were aligned to
};

}  // namespace spinpdr::pipeline
