#pragma once
#include <nlohmann/json.hpp>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "spinpdr/io/text_files.h"
#include "spinpdr/pdr/dead_reckoning.h"
#include "spinpdr/pdr/heading.h"
#include "spinpdr/pdr/step_detector.h"
#include "spinpdr/pipeline/calibration.h"
#include "spinpdr/pipeline/diagnostics.h"
#include "spinpdr/pipeline/run_config.h"
#include "spinpdr/pipeline/track_output.h"
#include "spinpdr/pipeline/truth_stream.h"

namespace spinpdr::pipeline {

/// The second pass: feeds every sample to the step detector and to every algorithm, streams
/// the heading files and the tracks, and at the end writes steps.csv and metrics.json. Its
/// memory does not grow with the walk unless the particle stage runs (it needs whole tracks
/// and the whole ground truth) or a batch algorithm (`smoothed`) does: its heading rows and
/// track wait for the end of the walk.
class RunWriter {
 public:
  RunWriter(const RunConfig& config, std::string out_dir, const Calibrations& calibrations,
            double rate_hz);
  void add(const pdr::BodySample& sample);
  /// Writes every output and returns the metrics (also in metrics.json). Appends to
  /// `warnings` a line for every algorithm that could not run and for a missing accelerometer.
  nlohmann::ordered_json finish(double t0_s, std::vector<std::string>& warnings);
  /// The walking steps detected so far.
  std::vector<pdr::StepEvent> step_events() const;
  const std::optional<std::vector<core::Waypoint>>& waypoints() const { return waypoints_; }

 private:
  struct Algorithm {
    std::string name;
    std::unique_ptr<pdr::HeadingEstimator> estimator;
    std::string error;
    pdr::DeadReckoning dr;
    std::unique_ptr<TrackOutput> track;  ///< created with the estimator
    std::unique_ptr<io::AtomicTextFile> heading_file;
    std::unique_ptr<io::AtomicTextFile> attitude_file;  ///< MARG filters only
    std::optional<double> psi_rad;                      ///< this sample's heading
    // The paper's Table 2 (mean heading difference from the reference) and, with ground
    // truth, the heading RMSE, both over the walking part.
    double reference_diff_sum_rad = 0.0;
    std::uint64_t reference_diff_n = 0;
    double truth_sq_sum_rad2 = 0.0;
    std::uint64_t truth_n = 0;
    /// Batch estimators (HeadingEstimator::batch): what waits for finish() to know the
    /// heading correction. The heading rows (t, provisional psi), the track's poses with the
    /// ground truth at each, and at every heading row while walking the provisional heading's
    /// difference from the reference and from the truth (NaN where there is none).
    std::vector<std::pair<double, double>> deferred_rows;
    std::vector<std::pair<core::TimedPose, std::optional<mrpt::poses::CPose2D>>> deferred_poses;
    std::vector<std::array<double, 3>> deferred_diffs;
    /// What the batch estimator's rebuilt track left out (HeadingEstimator::steps_left_out),
    /// and the length of the steps it kept.
    std::size_t standing_steps_dropped = 0;
    double rebuilt_distance_m = 0.0;
  };
  struct Step {
    pdr::StepEvent event;
    double length_m = 0.0;
  };
  /// What the tracks are judged against.
  struct Reference {
    const core::Track* truth = nullptr;  ///< ground truth from the start of walking, loaded
                                         ///< only for the particle stage
    const std::vector<core::Waypoint>* waypoints = nullptr;
    double length_m = 0.0;      ///< the distance walked, when known (else 0)
    std::string length_source;  ///< "ground_truth" or "waypoints"
  };
  void on_step(const pdr::StepEvent& event);
  void add_pose(Algorithm& a, const core::TimedPose& pose,
                const std::optional<mrpt::poses::CPose2D>& truth);
  void resolve_batch(Algorithm& a);
  std::optional<mrpt::poses::CPose2D> truth_at(double t_s);
  Reference make_reference();
  void write_steps_csv() const;
  void align_relative_estimators();
  void compare_headings(double t_s, bool row);
  nlohmann::ordered_json algorithm_metrics(Algorithm& a, const Reference& ref);
  nlohmann::ordered_json steps_metrics() const;

  const RunConfig& config_;
  std::string out_dir_;
  const Calibrations& calibrations_;
  pdr::StepDetector detector_;
  RunDiagnostics diagnostics_;  ///< step_signal.txt, spin_field.txt for the report
  std::vector<Algorithm> algorithms_;
  std::vector<Step> steps_;
  std::uint64_t samples_ = 0, spin_steps_ = 0, acc_samples_ = 0;
  std::uint64_t row_stride_ = 1;  ///< heading and attitude rows every this many samples
  double walk_start_s_ = 0.0;     ///< UNIX time, from the first pass
  bool aligned_ = false;
  std::optional<TruthStream> truth_;          ///< the ground truth, when there is one
  std::optional<core::Track> walking_truth_;  ///< its part from the start of walking, whole
  std::optional<std::vector<core::Waypoint>> waypoints_;
  int reference_ = -1;      ///< index of [heading] reference in algorithms_
  std::string aligned_to_;  ///< the algorithm the gyro-only ones were aligned to
};

}  // namespace spinpdr::pipeline
