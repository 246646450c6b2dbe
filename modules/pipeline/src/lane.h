#pragma once
#include <mrpt/poses/CPose2D.h>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "spinpdr/eval/run_metrics.h"
#include "spinpdr/io/text_files.h"
#include "spinpdr/pdr/dead_reckoning.h"
#include "spinpdr/pdr/heading.h"
#include "spinpdr/pdr/step_detector.h"
#include "spinpdr/pipeline/algorithms.h"
#include "spinpdr/pipeline/particle_stage.h"
#include "spinpdr/pipeline/track_output.h"

namespace spinpdr::pipeline {

/// What a lane sees of one sample besides its own estimator's heading.
struct SampleView {
  double t_s = 0.0;
  bool walking = false;  ///< at or after the walk's start
  bool row = false;      ///< a heading-file row ([output] sample_rate_hz)
  /// While walking: [heading] reference's heading and the ground truth, where known.
  std::optional<double> reference_rad;
  std::optional<mrpt::poses::CPose2D> truth;
};

/// One step of the walk as dead reckoning takes it.
struct StepView {
  std::size_t index = 0;  ///< among the walk's steps
  double t_s = 0.0;
  double length_m = 0.0;  ///< [perturb] step_scale applied
  std::optional<mrpt::poses::CPose2D> truth;
};

/// Where a lane writes.
struct LaneSetup {
  std::string out_dir;
  std::string track_comment;  ///< heads track_<algo>.txt
  std::string rows_note;      ///< heads the per-sample files: how they are thinned
  bool attitude = false;      ///< also attitude_<algo>.txt (the filter's own quaternion)
  bool keep_track = false;    ///< the particle stage needs the whole track
  const std::vector<core::Waypoint>* waypoints = nullptr;
  double heading_bias_rad = 0.0;  ///< [perturb] heading_bias_deg
};

/// What a lane is judged by at the end of the run.
struct LaneContext {
  const TrackReference& reference;
  const std::vector<pdr::StepEvent>& walk_steps;  ///< every walking step detected
  double walk_start_s = 0.0;
  bool truth_known = false;
  std::string aligned_to;  ///< the heading the relative estimators were aligned to, or empty
};

/// One algorithm's way from samples to its heading file, its track and its metrics. The run
/// loop treats every lane alike: a streaming lane writes as the samples come, a batch lane
/// (an estimator that needs the whole walk, pdr::BatchHeadingEstimator) keeps what it needs
/// and writes it corrected at finish().
class Lane {
 public:
  Lane(std::string name, std::unique_ptr<pdr::HeadingEstimator> estimator, const LaneSetup& setup);
  virtual ~Lane();
  Lane(const Lane&) = delete;
  Lane& operator=(const Lane&) = delete;

  const std::string& name() const { return name_; }
  pdr::HeadingEstimator& estimator() { return *estimator_; }
  /// Takes the estimator's heading of this sample, after every lane's update.
  void take_heading() { psi_rad_ = estimator_->heading_rad(); }
  const std::optional<double>& heading_rad() const { return psi_rad_; }
  /// Rows, heading comparisons and dead reckoning of one sample.
  void on_sample(const SampleView& v);
  /// A walking step at its own time: takes its heading (the mean since the previous step), as
  /// its length may become final only some steps later (step_delay.h).
  void begin_step(std::size_t index);
  /// That step, its length now final: moves the track along the heading begin_step took.
  /// Steps before the track started are skipped.
  void on_step(const StepView& s);
  bool started() const { return dr_.started(); }
  /// Commits the lane's files and returns its metrics; throws core::IoError when a file cannot
  /// be written. Call once, and only when started().
  eval::AlgorithmMetrics finish(const LaneContext& c);
  /// The whole track, when LaneSetup::keep_track (after finish()), else null.
  const core::Track* kept_track() const { return track_.kept(); }

 protected:
  /// Running sums of the paper's Table 2 (heading minus the reference's) and of the heading
  /// error against the truth, over the walking part.
  struct HeadingStats {
    double reference_diff_sum_rad = 0.0;
    std::uint64_t reference_diff_n = 0;
    double truth_sq_sum_rad2 = 0.0;
    std::uint64_t truth_n = 0;
    void add(std::optional<double> reference_diff_rad, std::optional<double> truth_diff_rad);
  };

  // Where streaming and batch lanes differ.
  virtual void heading_row(double t_s, double psi_rad) = 0;
  virtual void compare(const SampleView& v, double psi_rad) = 0;
  virtual void start_pose(const core::TimedPose& p,
                          const std::optional<mrpt::poses::CPose2D>& truth) = 0;
  virtual void step_pose(const StepView& s, const core::TimedPose& p) = 0;
  /// Before the metrics: a batch lane finishes its estimator and writes what it kept.
  virtual void resolve(const LaneContext&) {}
  /// The distance its track walked, and what it adds to the metrics (steps it left out).
  virtual double distance_m() const { return dr_.distance_m(); }
  virtual void add_metrics(eval::AlgorithmMetrics& /*m*/) const {}

  void write_heading_row(double t_s, double psi_rad);
  TrackOutput& track() { return track_; }
  HeadingStats& stats() { return stats_; }

 private:
  std::string name_;
  std::unique_ptr<pdr::HeadingEstimator> estimator_;
  double heading_bias_rad_;
  io::AtomicTextFile heading_file_;
  std::unique_ptr<io::AtomicTextFile> attitude_file_;
  TrackOutput track_;
  pdr::DeadReckoning dr_;
  HeadingStats stats_;
  std::optional<double> psi_rad_;  ///< this sample's heading
  /// (step index, heading) of the steps begun and not yet moved along, oldest first.
  std::deque<std::pair<std::size_t, double>> step_headings_;
};

/// The lane for what make_estimator built (which must be something): a streaming lane for
/// an estimator that knows its heading as each sample comes, a batch lane for one that knows
/// it only at the end of the walk.
std::unique_ptr<Lane> make_lane(std::string name, BuiltEstimator built, const LaneSetup& setup);

/// A batch lane (batch_lane.cpp).
std::unique_ptr<Lane> make_batch_lane(std::string name,
                                      std::unique_ptr<pdr::BatchHeadingEstimator> estimator,
                                      const LaneSetup& setup);

}  // namespace spinpdr::pipeline
