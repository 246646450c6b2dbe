#pragma once
#include <nlohmann/json.hpp>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "spinpdr/eval/run_metrics.h"
#include "spinpdr/io/text_files.h"
#include "spinpdr/pdr/heading.h"
#include "spinpdr/pdr/step_detector.h"
#include "spinpdr/pipeline/algorithm.h"
#include "spinpdr/pipeline/calibration.h"
#include "spinpdr/pipeline/diagnostics.h"
#include "spinpdr/pipeline/field_check.h"
#include "spinpdr/pipeline/particle_stage.h"
#include "spinpdr/pipeline/run_config.h"
#include "spinpdr/pipeline/truth_stream.h"

namespace spinpdr::pipeline {

class Lane;
struct LaneContext;
struct StepView;
class StepDelay;

/// The second pass: feeds every sample to the step detector and to one lane per algorithm
/// (see lane.h: each streams or keeps its heading file and track, and judges it), and at the
/// end writes steps.csv and metrics.json. Its memory does not grow with the walk unless the
/// particle stage runs (it needs whole tracks and the whole ground truth) or a batch
/// algorithm does (`smoothed`, `gridded`: their heading rows and steps wait for the end).
class RunWriter {
 public:
  RunWriter(const RunConfig& config, std::string out_dir, const Calibrations& calibrations,
            double rate_hz);
  ~RunWriter();
  void add(const pdr::BodySample& sample);
  /// Writes every output and returns the metrics (also in metrics.json). Appends to
  /// `warnings` a line for every algorithm that could not run and for a missing accelerometer.
  eval::RunMetrics finish(double t0_s, std::vector<std::string>& warnings);
  /// The walking steps detected so far.
  const std::vector<pdr::StepEvent>& step_events() const { return step_events_; }
  const std::optional<std::vector<core::Waypoint>>& waypoints() const { return waypoints_; }

 private:
  /// One algorithm of [heading] algorithms: its lane, or why it cannot run.
  struct Slot {
    Algorithm id;
    std::unique_ptr<Lane> lane;
    std::string error;
    std::string warning;      ///< built on a fallback (BuiltEstimator::warning)
    std::string calibration;  ///< BuiltEstimator::calibration
  };
  void on_step(const pdr::StepEvent& event);
  /// Steps whose lengths are final: to steps.csv's lengths and to every lane.
  void release(const std::vector<StepView>& steps);
  std::optional<mrpt::poses::CPose2D> truth_at(double t_s);
  TrackReference make_reference();
  void write_steps_csv() const;
  void align_relative_lanes();
  eval::AlgorithmMetrics slot_metrics(Slot& s, const LaneContext& context);
  eval::StepMetrics steps_metrics() const;
  /// With an algorithm that follows the field: the walk's share of fields that turned with the
  /// gyro in its diagnostics (walk_field_samples, walk_field_turn_ok_pct), and
  /// field_turn_warning's line.
  void check_field(eval::RunMetrics& m, std::vector<std::string>& warnings) const;

  const RunConfig& config_;
  std::string out_dir_;
  const Calibrations& calibrations_;
  pdr::StepDetector detector_;
  RunDiagnostics diagnostics_;                   ///< step_signal.txt, spin_field.txt for the report
  std::unique_ptr<FieldTurnCheck> field_check_;  ///< when an algorithm follows the field
  std::vector<Slot> slots_;
  std::vector<Lane*> lanes_;   ///< the slots' lanes, in order
  Lane* reference_ = nullptr;  ///< [heading] reference's lane, when it runs
  std::vector<pdr::StepEvent> step_events_;
  std::vector<double> step_lengths_m_;     ///< final (edge steps bounded), as released
  std::unique_ptr<StepDelay> step_delay_;  ///< walking steps until their lengths are final
  std::uint64_t samples_ = 0, spin_steps_ = 0, acc_samples_ = 0;
  double last_t_s_ = 0.0;         ///< the last sample's time [s]
  std::uint64_t row_stride_ = 1;  ///< heading and attitude rows every this many samples
  double walk_start_s_ = 0.0;     ///< UNIX time, from the first pass
  bool aligned_ = false;
  std::optional<TruthStream> truth_;          ///< the ground truth, when there is one
  std::optional<core::Track> walking_truth_;  ///< its part from the start of walking, whole
  std::optional<std::vector<core::Waypoint>> waypoints_;
  std::optional<core::PressureSeries> pressure_;  ///< [input] pressure, for the floors
  std::string aligned_to_;  ///< the algorithm the gyro-only ones were aligned to
};

}  // namespace spinpdr::pipeline
