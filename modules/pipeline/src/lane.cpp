#include "lane.h"

#include <cmath>

#include "spinpdr/core/angles.h"

namespace spinpdr::pipeline {
namespace {

std::optional<double> mean_of(double sum, std::uint64_t n) {
  return n > 0 ? std::optional(sum / static_cast<double>(n)) : std::nullopt;
}

std::unique_ptr<io::AtomicTextFile> attitude_file(const std::string& name, const LaneSetup& setup) {
  if (!setup.attitude) return nullptr;
  auto f = std::make_unique<io::AtomicTextFile>(setup.out_dir + "/attitude_" + name + ".txt");
  f->stream() << "# t qw qx qy qz (sensor axes to magnetic north-west-up)" << setup.rows_note
              << "\n";
  return f;
}

// Writes as the samples come: rows, comparisons and poses are final when made.
class StreamingLane : public Lane {
 public:
  using Lane::Lane;

 private:
  void heading_row(double t_s, double psi_rad) override { write_heading_row(t_s, psi_rad); }
  void compare(const SampleView& v, double psi_rad) override {
    std::optional<double> ref_diff, truth_diff;
    if (v.reference_rad) ref_diff = core::wrap_pi(psi_rad - *v.reference_rad);
    if (v.truth) truth_diff = core::wrap_pi(psi_rad - v.truth->phi());
    stats().add(ref_diff, truth_diff);
  }
  void start_pose(const core::TimedPose& p,
                  const std::optional<mrpt::poses::CPose2D>& truth) override {
    track().add(p, truth);
  }
  void step_pose(const StepView& s, const core::TimedPose& p) override { track().add(p, s.truth); }
};

}  // namespace

void Lane::HeadingStats::add(std::optional<double> reference_diff_rad,
                             std::optional<double> truth_diff_rad) {
  if (reference_diff_rad) {
    reference_diff_sum_rad += *reference_diff_rad;
    ++reference_diff_n;
  }
  if (truth_diff_rad) {
    truth_sq_sum_rad2 += *truth_diff_rad * *truth_diff_rad;
    ++truth_n;
  }
}

Lane::Lane(std::string name, std::unique_ptr<pdr::HeadingEstimator> estimator,
           const LaneSetup& setup)
    : name_(std::move(name)),
      estimator_(std::move(estimator)),
      heading_bias_rad_(setup.heading_bias_rad),
      heading_file_(setup.out_dir + "/heading_" + name_ + ".txt"),
      attitude_file_(attitude_file(name_, setup)),
      track_(setup.out_dir, name_, setup.track_comment, setup.keep_track, setup.waypoints) {
  heading_file_.stream() << "# t psi" << setup.rows_note << "\n";
}

Lane::~Lane() = default;

void Lane::write_heading_row(double t_s, double psi_rad) {
  io::write_numbers(heading_file_.stream(), {t_s, psi_rad}, 15);
}

void Lane::on_sample(const SampleView& v) {
  if (attitude_file_ && v.row) {
    if (const auto q = estimator_->attitude())
      io::write_numbers(attitude_file_->stream(), {v.t_s, q->w(), q->x(), q->y(), q->z()}, 17);
  }
  if (!psi_rad_) return;
  const double psi = *psi_rad_;
  if (v.walking) compare(v, psi);
  if (v.row) heading_row(v.t_s, psi);
  if (!v.walking) return;
  if (!dr_.started()) {
    start_pose(dr_.start(v.t_s, psi + heading_bias_rad_), v.truth);
  } else {
    dr_.add_heading(psi + heading_bias_rad_);
  }
}

void Lane::begin_step(std::size_t index) {
  if (dr_.started()) step_headings_.emplace_back(index, dr_.end_step());
}

void Lane::on_step(const StepView& s) {
  if (step_headings_.empty() || step_headings_.front().first != s.index) return;
  const double psi = step_headings_.front().second;
  step_headings_.pop_front();
  step_pose(s, dr_.move(s.t_s, s.length_m, psi));
}

eval::AlgorithmMetrics Lane::finish(const LaneContext& c) {
  resolve(c);
  eval::AlgorithmMetrics m;
  m.steps = c.walk_steps.size();
  track_.commit();
  heading_file_.commit();
  if (attitude_file_) attitude_file_->commit();
  if (estimator_->relative()) {
    m.relative = true;
    if (!c.aligned_to.empty()) m.aligned_to = c.aligned_to;
  }
  add_metrics(m);
  const auto& ref = c.reference;
  const bool known = ref.length_m > 0.0;
  const double estimated = distance_m();
  const double distance = known ? ref.length_m : estimated;
  m.distance_m = estimated;
  m.distance_source = known ? ref.length_source : "estimated";
  if (known) m.distance_error_pct = 100.0 * (estimated - ref.length_m) / ref.length_m;
  if (ref.closed) {
    m.closure_error_m = track_.closure_error_m();
    if (distance > 0.0) m.closure_pct = 100.0 * *m.closure_error_m / distance;
  }
  if (c.truth_known) {
    const auto e = track_.truth_errors();
    m.ate_rmse_m = e.ate_rmse_m;
    m.final_error_m = e.final_error_m;
  }
  if (ref.waypoints) set_waypoint_errors(m, track_.waypoint_errors());
  m.heading_vs_reference_rad = mean_of(stats_.reference_diff_sum_rad, stats_.reference_diff_n);
  if (const auto mse = mean_of(stats_.truth_sq_sum_rad2, stats_.truth_n))
    m.heading_rmse_rad = std::sqrt(*mse);
  m.diagnostics = estimator_->diagnostics();
  return m;
}

std::unique_ptr<Lane> make_lane(std::string name, BuiltEstimator built, const LaneSetup& setup) {
  if (built.batch_estimator)
    return make_batch_lane(std::move(name), std::move(built.batch_estimator), setup);
  return std::make_unique<StreamingLane>(std::move(name), std::move(built.estimator), setup);
}

}  // namespace spinpdr::pipeline
