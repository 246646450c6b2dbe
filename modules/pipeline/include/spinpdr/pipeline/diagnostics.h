#pragma once
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>

#include "spinpdr/io/text_files.h"
#include "spinpdr/pdr/heading.h"
#include "spinpdr/pdr/step_detector.h"
#include "spinpdr/pipeline/calibration.h"

namespace spinpdr::pipeline {

/// What the report's figures need beyond the tracks and headings, written beside them:
/// step_signal.txt (`t_s acc_lp_mps2 threshold_mps2`: the low-passed |a| as the step
/// detector sees it and the threshold its peak test used, up to `step_signal_walk_s` into
/// the walk) and spin_field.txt (`t_s mx_uT
/// my_uT`: the body-frame horizontal field, forward and left, of the samples the spin's ellipse
/// was fitted to), and a "diagnostics" object in metrics.json naming them.
class RunDiagnostics {
 public:
  RunDiagnostics(const std::string& out_dir, const Calibrations& calibrations,
                 const pdr::StepDetectionParams& step_detection, double step_signal_walk_s);
  /// Every sample the run's second pass sees, after the step detector has taken it.
  void add(const pdr::BodySample& sample, const pdr::StepDetector& detector);
  /// Commits both files and returns metrics.json's "diagnostics".
  nlohmann::ordered_json finish();

 private:
  const Calibrations& calibrations_;
  pdr::StepDetectionParams step_detection_;
  double step_signal_end_s_;  ///< UNIX time of the last step_signal.txt row
  io::AtomicTextFile step_signal_, spin_field_;
  std::optional<double> t0_s_;  ///< the first sample: the clock of the spin window
  std::uint64_t step_signal_rows_ = 0, spin_field_rows_ = 0;
};

}  // namespace spinpdr::pipeline
