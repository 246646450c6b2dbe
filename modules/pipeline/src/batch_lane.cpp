#include <array>
#include <cmath>
#include <utility>

#include "lane.h"
#include "spinpdr/core/angles.h"

namespace spinpdr::pipeline {
namespace {

// Keeps what a batch estimator's corrections apply to (the heading rows, the comparisons at
// those rows, the track's start and steps) until the end of the walk, then writes them
// corrected. Its memory grows with the walk; only batch methods pay for that.
class BatchLane : public Lane {
 public:
  BatchLane(std::string name, std::unique_ptr<pdr::BatchHeadingEstimator> estimator,
            const LaneSetup& setup)
      : Lane(std::move(name), std::move(estimator), setup) {}

 private:
  // The constructor takes nothing but a batch estimator.
  pdr::BatchHeadingEstimator& batch() {
    return static_cast<pdr::BatchHeadingEstimator&>(estimator());
  }

  struct KeptStep {
    StepView step;
    double provisional_rad = 0.0;  ///< the step's heading before the correction
  };

  void heading_row(double t_s, double psi_rad) override { rows_.emplace_back(t_s, psi_rad); }
  void compare(const SampleView& v, double psi_rad) override {
    // Only at the rows, as the correction is applied at the end to what was kept.
    if (!v.row) return;
    diffs_.push_back({v.t_s, v.reference_rad ? core::wrap_pi(psi_rad - *v.reference_rad) : NAN,
                      v.truth ? core::wrap_pi(psi_rad - v.truth->phi()) : NAN});
  }
  void start_pose(const core::TimedPose& p,
                  const std::optional<mrpt::poses::CPose2D>& truth) override {
    start_ = p;
    start_truth_ = truth;
  }
  void step_pose(const StepView& s, const core::TimedPose& p) override {
    steps_.push_back({s, p.pose.phi()});
  }
  void resolve(const LaneContext& c) override;
  double distance_m() const override { return distance_m_; }
  void add_metrics(eval::AlgorithmMetrics& m) const override {
    m.steps = walk_steps_ - dropped_;
    m.standing_steps_dropped = dropped_;
  }

  double corrected_rad(double t_s, double provisional_rad) {
    return core::wrap_pi(provisional_rad + batch().correction_rad(t_s));
  }
  std::vector<pdr::StepHeading> kept_steps(const std::vector<bool>& left_out);

  std::vector<std::pair<double, double>> rows_;  ///< t, provisional psi
  std::vector<std::array<double, 3>> diffs_;     ///< t, from the reference, from the truth
  core::TimedPose start_;
  std::optional<mrpt::poses::CPose2D> start_truth_;
  std::vector<KeptStep> steps_;
  std::vector<std::optional<mrpt::poses::CPose2D>> kept_truth_;
  std::size_t walk_steps_ = 0, dropped_ = 0;
  double distance_m_ = 0.0;
};

std::vector<pdr::StepHeading> BatchLane::kept_steps(const std::vector<bool>& left_out) {
  std::vector<pdr::StepHeading> kept;
  for (const auto& k : steps_)
    if (!left_out[k.step.index])
      kept.push_back({k.step.t_s, corrected_rad(k.step.t_s, k.provisional_rad), k.step.length_m});
  return kept;
}

void BatchLane::resolve(const LaneContext& c) {
  auto& e = batch();
  e.finish(c.walk_start_s);
  // Only the end of the walk tells the steps found while standing; they are left out.
  const auto left_out = e.steps_left_out(c.walk_steps);
  walk_steps_ = c.walk_steps.size();
  e.refine(kept_steps(left_out));
  for (const auto& [t, psi] : rows_) write_heading_row(t, corrected_rad(t, psi));
  for (const auto& [t, ref_diff, truth_diff] : diffs_) {
    const double corr = e.correction_rad(t);
    stats().add(
        std::isnan(ref_diff) ? std::nullopt : std::optional(core::wrap_pi(ref_diff + corr)),
        std::isnan(truth_diff) ? std::nullopt : std::optional(core::wrap_pi(truth_diff + corr)));
  }
  const core::TimedPose start = {
      start_.t_s, {start_.pose.x(), start_.pose.y(), corrected_rad(start_.t_s, start_.pose.phi())}};
  // After refine(), which may have corrected the headings further.
  const auto rebuilt = pdr::rebuild_track(start, kept_steps(left_out));
  track().add(rebuilt.front(), start_truth_);
  std::size_t k = 0;
  for (const auto& s : steps_) {
    if (left_out[s.step.index]) {
      ++dropped_;
      continue;
    }
    track().add(rebuilt[++k], s.step.truth);
    distance_m_ += s.step.length_m;
  }
  rows_ = {};
  diffs_ = {};
  steps_ = {};
}

}  // namespace

std::unique_ptr<Lane> make_batch_lane(std::string name,
                                      std::unique_ptr<pdr::BatchHeadingEstimator> estimator,
                                      const LaneSetup& setup) {
  return std::make_unique<BatchLane>(std::move(name), std::move(estimator), setup);
}

}  // namespace spinpdr::pipeline
