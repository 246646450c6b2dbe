#include "spinpdr/pipeline/outputs.h"

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "spinpdr/core/angles.h"
#include "spinpdr/eval/metrics.h"
#include "spinpdr/pdr/step_length.h"
#include "spinpdr/pipeline/algorithms.h"
#include "spinpdr/pipeline/particle_stage.h"

namespace spinpdr::pipeline {
namespace {

nlohmann::ordered_json or_null(const std::optional<double>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

// The part of a ground-truth track from t_s on.
core::Track truth_from(const core::Track& truth, double t_s) {
  core::Track out;
  for (const auto& p : truth)
    if (p.t_s >= t_s) out.push_back(p);
  return out;
}

}  // namespace

RunWriter::RunWriter(const RunConfig& config, std::string out_dir, const Calibrations& calibrations,
                     double rate_hz)
    : config_(config),
      out_dir_(std::move(out_dir)),
      calibrations_(calibrations),
      detector_(config.step_detection, rate_hz),
      diagnostics_(out_dir_, calibrations, config.step_detection, config.output.step_signal_walk_s),
      walk_start_s_(calibrations.walk.walk_start_s) {
  if (!config.input.ground_truth.empty()) truth_.emplace(config.input.ground_truth, walk_start_s_);
  if (!config.input.waypoints.empty()) waypoints_ = io::read_waypoints(config.input.waypoints);
  const double row_hz = config.output.sample_rate_hz;
  if (row_hz > 0.0 && rate_hz > row_hz)
    row_stride_ = static_cast<std::uint64_t>(std::llround(rate_hz / row_hz));
  const std::string rows =
      row_stride_ == 1 ? "" : " (every " + std::to_string(row_stride_) + "th IMU sample)";
  for (const auto& name : config.heading.algorithms) {
    auto built = make_estimator(name, config, calibrations);
    Algorithm a;
    a.name = name;
    a.estimator = std::move(built.estimator);
    a.error = built.error;
    if (name == config.heading.reference) reference_ = static_cast<int>(algorithms_.size());
    if (!a.estimator) {
      algorithms_.push_back(std::move(a));
      continue;
    }
    a.heading_file = std::make_unique<io::AtomicTextFile>(out_dir_ + "/heading_" + name + ".txt");
    a.heading_file->stream() << "# t psi" << rows << "\n";
    if (name == "madgwick" || name == "mahony") {
      a.attitude_file =
          std::make_unique<io::AtomicTextFile>(out_dir_ + "/attitude_" + name + ".txt");
      a.attitude_file->stream() << "# t qw qx qy qz (sensor axes to magnetic north-west-up)" << rows
                                << "\n";
    }
    // The particle stage needs the whole tracks; everything else is judged as they grow.
    a.track = std::make_unique<TrackOutput>(
        out_dir_, name, "spinpdr " + name + " track of run " + config_.name,
        config.particle_filter.enabled, waypoints_ ? &*waypoints_ : nullptr);
    algorithms_.push_back(std::move(a));
  }
}

std::optional<mrpt::poses::CPose2D> RunWriter::truth_at(double t_s) {
  return truth_ ? truth_->at(t_s) : std::nullopt;
}

void RunWriter::add(const pdr::BodySample& s) {
  ++samples_;
  std::optional<pdr::StepEvent> step;
  if (s.has_acc) {
    ++acc_samples_;
    step = detector_.update(s.t_s, s.acc_mps2.norm());
  }
  diagnostics_.add(s, detector_);
  for (auto& a : algorithms_)
    if (a.estimator) a.estimator->update(s);
  const bool walking = s.t_s >= walk_start_s_;
  if (walking && !aligned_) align_relative_estimators();
  for (auto& a : algorithms_) a.psi_rad = a.estimator ? a.estimator->heading_rad() : std::nullopt;
  const bool row = (samples_ - 1) % row_stride_ == 0;  // [output] sample_rate_hz
  if (walking) compare_headings(s.t_s, row);
  for (auto& a : algorithms_) {
    if (!a.estimator) continue;
    if (a.attitude_file && row) {
      if (const auto q = a.estimator->attitude())
        io::write_numbers(a.attitude_file->stream(), {s.t_s, q->w(), q->x(), q->y(), q->z()}, 17);
    }
    const auto& psi = a.psi_rad;
    if (!psi) continue;
    if (row && a.estimator->batch())
      a.deferred_rows.emplace_back(s.t_s, *psi);
    else if (row)
      io::write_numbers(a.heading_file->stream(), {s.t_s, *psi}, 15);
    if (!walking) continue;
    const double bias = config_.perturb.heading_bias_deg * core::kDegToRad;  // [perturb]
    if (!a.dr.started()) {
      add_pose(a, a.dr.start(s.t_s, *psi + bias), truth_at(s.t_s));
    } else {
      a.dr.add_heading(*psi + bias);
    }
  }
  if (step) on_step(*step);
}

void RunWriter::compare_headings(double t_s, bool row) {
  // Plain values: GCC 12 warns falsely about a maybe-uninitialised std::optional here.
  const bool have_ref =
      reference_ >= 0 && algorithms_[static_cast<std::size_t>(reference_)].psi_rad.has_value();
  const double ref = have_ref ? *algorithms_[static_cast<std::size_t>(reference_)].psi_rad : 0.0;
  const auto truth = truth_at(t_s);
  for (auto& a : algorithms_) {
    if (!a.psi_rad) continue;
    if (a.estimator->batch()) {
      if (row)
        a.deferred_diffs.push_back({t_s, have_ref ? core::wrap_pi(*a.psi_rad - ref) : NAN,
                                    truth ? core::wrap_pi(*a.psi_rad - truth->phi()) : NAN});
      continue;
    }
    if (have_ref) {
      a.reference_diff_sum_rad += core::wrap_pi(*a.psi_rad - ref);
      ++a.reference_diff_n;
    }
    if (truth) {
      const double e = core::wrap_pi(*a.psi_rad - truth->phi());
      a.truth_sq_sum_rad2 += e * e;
      ++a.truth_n;
    }
  }
}

void RunWriter::align_relative_estimators() {
  // Gyro-only methods start in the magnetic frame, so that every track shares one frame: the
  // calibrated heading where the spin fit succeeded, else the raw magnetic one.
  aligned_ = true;
  std::optional<double> reference;
  for (const char* source : {"spincal", "magnetic"}) {
    for (auto& a : algorithms_)
      if (!reference && a.name == source && a.estimator) {
        reference = a.estimator->heading_rad();
        if (reference) aligned_to_ = source;
      }
  }
  if (!reference) return;
  for (auto& a : algorithms_)
    if (a.estimator && a.estimator->relative()) a.estimator->align_heading(*reference);
}

void RunWriter::on_step(const pdr::StepEvent& e) {
  if (e.t_s < walk_start_s_) {
    ++spin_steps_;  // turning in place: no displacement
    return;
  }
  const double length = pdr::step_length_m(config_.step_length, e);
  steps_.push_back({e, length});
  const auto truth = truth_at(e.t_s);
  for (auto& a : algorithms_)
    if (a.dr.started())
      add_pose(a, a.dr.step(e.t_s, length * config_.perturb.step_scale), truth);  // [perturb]
}

void RunWriter::add_pose(Algorithm& a, const core::TimedPose& pose,
                         const std::optional<mrpt::poses::CPose2D>& truth) {
  if (a.estimator->batch())
    a.deferred_poses.emplace_back(pose, truth);
  else
    a.track->add(pose, truth);
}

void RunWriter::resolve_batch(Algorithm& a) {
  pdr::HeadingEstimator& e = *a.estimator;
  e.finish(walk_start_s_);
  // The steps found while standing are left out (only the end of the walk can tell them); the
  // poses after the first are the last steps (the track can start after the first step).
  const auto standing = e.steps_left_out(step_events());
  const std::size_t first_step = steps_.size() + 1 - a.deferred_poses.size();
  const auto kept = [&](std::size_t k) { return k > 0 && !standing[first_step + k - 1]; };
  // Each provisional pose carries its step's heading, and the step's length is its distance
  // from the pose before.
  const auto length_m = [&](std::size_t k) {
    const auto& p = a.deferred_poses[k].first.pose;
    const auto& q = a.deferred_poses[k - 1].first.pose;
    return std::hypot(p.x() - q.x(), p.y() - q.y());
  };
  std::vector<pdr::StepHeading> kept_steps;
  for (std::size_t k = 0; k < a.deferred_poses.size(); ++k) {
    if (!kept(k)) continue;
    const auto& p = a.deferred_poses[k].first;
    kept_steps.push_back(
        {p.t_s, core::wrap_pi(p.pose.phi() + e.correction_rad(p.t_s)), length_m(k)});
  }
  e.refine(kept_steps);
  for (const auto& [t, psi] : a.deferred_rows)
    io::write_numbers(a.heading_file->stream(), {t, core::wrap_pi(psi + e.correction_rad(t))}, 15);
  for (const auto& [t, ref_diff, truth_diff] : a.deferred_diffs) {
    const double c = e.correction_rad(t);
    if (!std::isnan(ref_diff)) {
      a.reference_diff_sum_rad += core::wrap_pi(ref_diff + c);
      ++a.reference_diff_n;
    }
    if (!std::isnan(truth_diff)) {
      const double err = core::wrap_pi(truth_diff + c);
      a.truth_sq_sum_rad2 += err * err;
      ++a.truth_n;
    }
  }
  core::TimedPose out;
  for (std::size_t k = 0; k < a.deferred_poses.size(); ++k) {
    const auto& [p, truth] = a.deferred_poses[k];
    const double psi = core::wrap_pi(p.pose.phi() + e.correction_rad(p.t_s));
    if (k == 0) {
      out = {p.t_s, mrpt::poses::CPose2D(p.pose.x(), p.pose.y(), psi)};
    } else if (!kept(k)) {
      ++a.standing_steps_dropped;
      continue;
    } else {
      const double length = length_m(k);
      out = {p.t_s, pdr::advance(out.pose, length, psi)};
      a.rebuilt_distance_m += length;
    }
    a.track->add(out, truth);
  }
  a.deferred_rows = {};
  a.deferred_poses = {};
  a.deferred_diffs = {};
}

nlohmann::ordered_json RunWriter::steps_metrics() const {
  nlohmann::ordered_json j = {{"detected", steps_.size()}, {"during_spin_ignored", spin_steps_}};
  j["true"] = nullptr;
  j["error"] = nullptr;
  if (!config_.input.true_steps.empty()) {
    std::size_t n = 0;
    for (const auto& s : io::read_steps(config_.input.true_steps)) n += s.t_s >= walk_start_s_;
    j["true"] = n;
    j["error"] = static_cast<long long>(steps_.size()) - static_cast<long long>(n);
  }
  return j;
}

nlohmann::ordered_json RunWriter::algorithm_metrics(Algorithm& a, const Reference& ref) {
  nlohmann::ordered_json m = {{"status", "ok"},
                              {"steps", steps_.size()},
                              {"distance_m", nullptr},
                              {"closure_error_m", nullptr},
                              {"closure_pct", nullptr},
                              {"distance_source", nullptr},
                              {"ate_rmse_m", nullptr},
                              {"final_error_m", nullptr},
                              {"heading_vs_reference_rad", nullptr},
                              {"heading_rmse_rad", nullptr}};
  for (const char* k :
       {"waypoint_mean_m", "waypoint_p75_m", "waypoint_max_m", "waypoint_aligned_mean_m",
        "waypoint_aligned_p75_m", "waypoint_aligned_max_m"})
    m[k] = nullptr;
  if (a.error.empty() && !a.dr.started())
    a.error = "no heading estimate during the walk (no magnetometer samples?)";
  if (!a.error.empty()) {
    m["status"] = "error";
    m["error"] = a.error;
    return m;
  }
  TrackOutput& track = *a.track;
  track.commit();
  a.heading_file->commit();
  if (a.attitude_file) a.attitude_file->commit();
  if (a.estimator->relative())
    m["aligned_to"] = aligned_to_.empty() ? nullptr : nlohmann::ordered_json(aligned_to_);
  const double closure = track.closure_error_m();
  const bool known = ref.length_m > 0.0;
  const bool rebuilt = a.estimator->batch();
  if (rebuilt) {
    m["steps"] = steps_.size() - a.standing_steps_dropped;
    m["standing_steps_dropped"] = a.standing_steps_dropped;
  }
  const double estimated = rebuilt ? a.rebuilt_distance_m : a.dr.distance_m();
  const double distance = known ? ref.length_m : estimated;
  m["distance_m"] = estimated;
  m["closure_error_m"] = closure;
  m["distance_source"] = known ? ref.length_source : "estimated";
  m["closure_pct"] = distance > 0.0 ? nlohmann::ordered_json(100.0 * closure / distance) : nullptr;
  if (truth_) {
    const auto e = track.truth_errors();
    m["ate_rmse_m"] = or_null(e.ate_rmse_m);
    m["final_error_m"] = or_null(e.final_error_m);
  }
  if (ref.waypoints) {
    const auto w = track.waypoint_errors();
    m["waypoint_mean_m"] = or_null(w.mean_m);
    m["waypoint_p75_m"] = or_null(w.p75_m);
    m["waypoint_max_m"] = or_null(w.max_m);
    m["waypoint_aligned_mean_m"] = or_null(w.aligned_mean_m);
    m["waypoint_aligned_p75_m"] = or_null(w.aligned_p75_m);
    m["waypoint_aligned_max_m"] = or_null(w.aligned_max_m);
  }
  m["heading_vs_reference_rad"] =
      a.reference_diff_n > 0 ? nlohmann::ordered_json(a.reference_diff_sum_rad /
                                                      static_cast<double>(a.reference_diff_n))
                             : nullptr;
  m["heading_rmse_rad"] =
      a.truth_n > 0
          ? nlohmann::ordered_json(std::sqrt(a.truth_sq_sum_rad2 / static_cast<double>(a.truth_n)))
          : nullptr;
  const auto diagnostics = a.estimator->diagnostics();
  for (const auto& [key, value] : diagnostics) m["diagnostics"][key] = value;
  return m;
}

RunWriter::Reference RunWriter::make_reference() {
  Reference ref;
  if (truth_) {
    ref.length_m = truth_->walking_length_m();
    ref.length_source = "ground_truth";
    if (config_.particle_filter.enabled) {  // the particle stage judges whole tracks
      walking_truth_ = truth_from(io::read_track(config_.input.ground_truth), walk_start_s_);
      ref.truth = &*walking_truth_;
    }
  }
  if (waypoints_) {
    ref.waypoints = &*waypoints_;
    if (!truth_) {
      // The polyline through the surveyed points: a lower bound of the distance walked.
      core::Track path;
      for (const auto& w : *waypoints_) path.push_back({w.t_s, {w.x_m, w.y_m, 0.0}});
      ref.length_m = eval::path_length_m(path);
      ref.length_source = "waypoints";
    }
  }
  return ref;
}

void RunWriter::write_steps_csv() const {
  std::ostringstream csv;
  csv << "t_s,length_m,peak_mps2,valley_mps2\n" << std::setprecision(15);
  for (const auto& s : steps_)
    csv << s.event.t_s << ',' << s.length_m << ',' << s.event.peak_mps2 << ','
        << s.event.valley_mps2 << '\n';
  io::write_file_atomically(out_dir_ + "/steps.csv", csv.str());
}

std::vector<pdr::StepEvent> RunWriter::step_events() const {
  std::vector<pdr::StepEvent> v;
  for (const auto& s : steps_) v.push_back(s.event);
  return v;
}

nlohmann::ordered_json RunWriter::finish(double t0_s, std::vector<std::string>& warnings) {
  const Reference ref = make_reference();
  nlohmann::ordered_json algos = nlohmann::ordered_json::object();
  for (auto& a : algorithms_) {
    if (a.estimator && a.estimator->batch()) resolve_batch(a);
    algos[a.name] = algorithm_metrics(a, ref);
    if (!a.error.empty())
      warnings.push_back(config_.name + ": " + a.name + " cannot run: " + a.error);
  }
  std::vector<std::pair<std::string, const core::Track*>> tracks;
  for (const auto& a : algorithms_)
    if (a.error.empty() && a.dr.started() && a.track->kept())
      tracks.emplace_back(a.name, a.track->kept());
  const auto particle_metrics = run_particle_stage(
      config_, out_dir_, tracks, {ref.truth, ref.waypoints, ref.length_m, ref.length_source}, algos,
      warnings);
  if (acc_samples_ == 0)
    warnings.push_back(config_.input.rawlog + ": no accelerometer samples: no steps detected");
  write_steps_csv();
  const auto path_or_null = [](const std::string& p) {
    return p.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(p);
  };
  nlohmann::ordered_json m = {
      {"run", config_.name},
      {"rawlog", config_.input.rawlog},
      {"samples", samples_},
      {"t0_s", t0_s},
      {"walk_start_s", walk_start_s_},
      {"walk_start_source", calibrations_.walk.walk_start_source},
      {"ground_truth", path_or_null(config_.input.ground_truth)},
      {"waypoints", path_or_null(config_.input.waypoints)},
      {"walked_distance_m", ref.length_m > 0.0 ? nlohmann::ordered_json(ref.length_m) : nullptr},
      {"walked_distance_source", path_or_null(ref.length_source)},
      {"calibration", calibrations_.spin.report},
      {"calibration_3d", calibrations_.field.report},
      {"steps", steps_metrics()},
      {"algorithms", algos},
      {"warnings", warnings}};
  diagnostics_.finish(m);
  for (const auto& [key, value] : particle_metrics.items()) m[key] = value;
  io::write_file_atomically(out_dir_ + "/metrics.json", m.dump(2) + "\n");
  return m;
}

}  // namespace spinpdr::pipeline
