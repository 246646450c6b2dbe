#include "spinpdr/pipeline/outputs.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "lane.h"
#include "spinpdr/core/angles.h"
#include "spinpdr/eval/metrics.h"
#include "spinpdr/pdr/step_length.h"
#include "spinpdr/pipeline/algorithms.h"
#include "spinpdr/pipeline/closed_walk.h"
#include "spinpdr/pipeline/floors.h"
#include "spinpdr/pipeline/walk_warnings.h"
#include "step_delay.h"

namespace spinpdr::pipeline {
namespace {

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
  step_delay_ = std::make_unique<StepDelay>(config.step_length.bound_edge_steps);
  if (!config.input.ground_truth.empty()) truth_.emplace(config.input.ground_truth, walk_start_s_);
  if (!config.input.waypoints.empty()) waypoints_ = io::read_waypoints(config.input.waypoints);
  // Read before the second pass, so that a bad file stops the run before it writes anything.
  if (!config.input.pressure.empty()) pressure_ = io::read_pressure(config.input.pressure);
  const double row_hz = config.output.sample_rate_hz;
  if (row_hz > 0.0 && rate_hz > row_hz)
    row_stride_ = static_cast<std::uint64_t>(std::llround(rate_hz / row_hz));
  LaneSetup setup;
  setup.out_dir = out_dir_;
  setup.rows_note =
      row_stride_ == 1 ? "" : " (every " + std::to_string(row_stride_) + "th IMU sample)";
  // The particle stage needs the whole tracks; everything else is judged as they grow.
  setup.keep_track = config.particle_filter.enabled;
  setup.waypoints = waypoints_ ? &*waypoints_ : nullptr;
  setup.heading_bias_rad = config.perturb.heading_bias_deg * core::kDegToRad;  // [perturb]
  for (const Algorithm id : config.heading.algorithms) {
    Slot slot{id, nullptr, "", "", ""};
    auto built = make_estimator(id, config, calibrations);
    slot.warning = built.warning;
    slot.calibration = built.calibration;
    if (built.estimator || built.batch_estimator) {
      setup.track_comment = "spinpdr " + name(id) + " track of run " + config_.name;
      setup.attitude = info(id).attitude;
      slot.lane = make_lane(name(id), std::move(built), setup);
      lanes_.push_back(slot.lane.get());
      if (id == config.heading.reference) reference_ = slot.lane.get();
    } else {
      slot.error = built.error;
    }
    slots_.push_back(std::move(slot));
  }
  const pdr::FusedHeading* fused = nullptr;
  bool follows_field = false;
  for (auto& s : slots_) {
    if (!s.lane) continue;
    follows_field = follows_field || info(s.id).follows_field;
    if (s.id == Algorithm::fused)
      fused = dynamic_cast<const pdr::FusedHeading*>(&s.lane->estimator());
  }
  if (follows_field) {
    // fused's turn gate, from its own lane when it runs.
    std::unique_ptr<pdr::FusedHeading> own;
    if (!fused) {
      auto built = make_estimator(Algorithm::fused, config, calibrations).estimator;
      if (auto* f = dynamic_cast<pdr::FusedHeading*>(built.get())) {
        built.release();
        own.reset(f);
      }
    }
    if (fused || own)
      field_check_ = std::make_unique<FieldTurnCheck>(fused, std::move(own), walk_start_s_);
  }
}

RunWriter::~RunWriter() = default;

std::optional<mrpt::poses::CPose2D> RunWriter::truth_at(double t_s) {
  return truth_ ? truth_->at(t_s) : std::nullopt;
}

void RunWriter::add(const pdr::BodySample& s) {
  ++samples_;
  last_t_s_ = s.t_s;
  std::optional<pdr::StepEvent> step;
  if (s.has_acc) {
    ++acc_samples_;
    step = detector_.update(s.t_s, s.acc_mps2.norm());
  }
  diagnostics_.add(s, detector_);
  if (field_check_) field_check_->add(s);
  for (Lane* l : lanes_) l->estimator().update(s);
  SampleView v;
  v.t_s = s.t_s;
  v.walking = s.t_s >= walk_start_s_;
  v.row = (samples_ - 1) % row_stride_ == 0;  // [output] sample_rate_hz
  if (v.walking && !aligned_) align_relative_lanes();
  for (Lane* l : lanes_) l->take_heading();
  if (v.walking) {
    if (reference_) v.reference_rad = reference_->heading_rad();
    v.truth = truth_at(s.t_s);
  }
  for (Lane* l : lanes_) l->on_sample(v);
  release(step_delay_->advance(s.t_s));
  if (step) on_step(*step);
}

void RunWriter::align_relative_lanes() {
  // Gyro-only methods start in a magnetic frame (AlgorithmInfo::frame_rank), so that every
  // track shares one frame.
  aligned_ = true;
  std::vector<const Slot*> sources;
  for (const auto& s : slots_)
    if (s.lane && info(s.id).frame_rank > 0) sources.push_back(&s);
  std::stable_sort(sources.begin(), sources.end(), [](const Slot* a, const Slot* b) {
    return info(a->id).frame_rank < info(b->id).frame_rank;
  });
  for (const Slot* source : sources) {
    const auto psi = source->lane->estimator().heading_rad();
    if (!psi) continue;
    aligned_to_ = name(source->id);
    for (Lane* l : lanes_)
      if (l->estimator().relative()) l->estimator().align_heading(*psi);
    return;
  }
}

void RunWriter::on_step(const pdr::StepEvent& e) {
  if (e.t_s < walk_start_s_) {
    ++spin_steps_;  // turning in place: no displacement
    return;
  }
  for (Lane* l : lanes_) l->begin_step(step_events_.size());
  step_events_.push_back(e);
  const double length_m = pdr::step_length_m(config_.step_length, e);
  for (Lane* l : lanes_) l->estimator().on_step(e.t_s, length_m);
  release(step_delay_->add(e.t_s, length_m, truth_at(e.t_s)));
}

void RunWriter::release(const std::vector<StepView>& steps) {
  for (StepView v : steps) {
    step_lengths_m_.push_back(v.length_m);
    v.length_m *= config_.perturb.step_scale;  // [perturb]
    for (Lane* l : lanes_) l->on_step(v);
  }
}

eval::StepMetrics RunWriter::steps_metrics() const {
  eval::StepMetrics m;
  m.detected = step_events_.size();
  m.during_spin_ignored = spin_steps_;
  if (!config_.input.true_steps.empty()) {
    std::size_t n = 0;
    for (const auto& s : io::read_steps(config_.input.true_steps)) n += s.t_s >= walk_start_s_;
    m.true_steps = n;
    m.error = static_cast<long long>(step_events_.size()) - static_cast<long long>(n);
  }
  return m;
}

eval::AlgorithmMetrics RunWriter::slot_metrics(Slot& s, const LaneContext& context) {
  if (s.error.empty() && !s.lane->started())
    s.error = "no heading estimate during the walk (no magnetometer samples?)";
  eval::AlgorithmMetrics m;
  if (s.error.empty()) {
    m = s.lane->finish(context);
  } else {
    m.steps = step_events_.size();
    m.ok = false;
    m.error = s.error;
  }
  // The estimators update on every sample: a heading is final the moment it is computed.
  m.causal = info(s.id).causal;
  if (m.causal) m.delay_s = 0.0;
  return m;
}

TrackReference RunWriter::make_reference() {
  TrackReference ref;
  WalkEnds ends;
  if (truth_) ends.ground_truth_m = truth_->walking_closure_m();
  if (waypoints_ && !waypoints_->empty())
    ends.waypoints_m = std::hypot(waypoints_->back().x_m - waypoints_->front().x_m,
                                  waypoints_->back().y_m - waypoints_->front().y_m);
  const auto verdict = judge_closed(config_.evaluation.closed, ends);
  ref.closed = verdict.closed;
  ref.closed_why = verdict.why;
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
  // The user's measured route wins over what the truth's or waypoints' path adds up to.
  if (config_.input.true_distance_m > 0.0) {
    ref.length_m = config_.input.true_distance_m;
    ref.length_source = "true_distance_m";
  }
  return ref;
}

void RunWriter::write_steps_csv() const {
  std::ostringstream csv;
  csv << "t_s,length_m,peak_mps2,valley_mps2\n" << std::setprecision(15);
  for (std::size_t i = 0; i < step_events_.size(); ++i) {
    const auto& e = step_events_[i];
    csv << e.t_s << ',' << step_lengths_m_[i] << ',' << e.peak_mps2 << ',' << e.valley_mps2 << '\n';
  }
  io::write_file_atomically(out_dir_ + "/steps.csv", csv.str());
}

void RunWriter::check_field(eval::RunMetrics& m, std::vector<std::string>& warnings) const {
  const auto share = field_check_ ? field_check_->walk_share() : std::nullopt;
  if (!share) return;
  std::vector<std::string> follows, filtered;
  for (auto& [algorithm, metrics] : m.algorithms) {
    const auto id = std::find_if(slots_.begin(), slots_.end(),
                                 [&](const Slot& s) { return name(s.id) == algorithm; });
    if (id == slots_.end() || !info(id->id).follows_field || !metrics.ok) continue;
    follows.push_back(algorithm);
    metrics.diagnostics.emplace_back("walk_field_samples", static_cast<double>(share->samples));
    metrics.diagnostics.emplace_back("walk_field_turn_ok_pct", share->turn_ok_pct);
  }
  if (config_.particle_filter.enabled)
    filtered = config_.particle_filter.algorithms.empty()
                   ? std::vector<std::string>{name(config_.heading.reference)}
                   : config_.particle_filter.algorithms;
  if (const auto w = field_turn_warning(*share, follows, filtered))
    warnings.push_back(config_.name + ": " + *w);
}

eval::RunMetrics RunWriter::finish(double t0_s, std::vector<std::string>& warnings) {
  release(step_delay_->flush());  // the recording ends the last bout
  const TrackReference ref = make_reference();
  const LaneContext context{ref, step_events_, walk_start_s_, truth_.has_value(), aligned_to_};
  eval::RunMetrics m;
  std::vector<std::pair<std::string, const core::Track*>> tracks;
  for (auto& s : slots_) {
    m.algorithms.emplace_back(name(s.id), slot_metrics(s, context));
    if (s.error.empty() && !s.calibration.empty())
      m.algorithms.back().second.calibration = s.calibration;
    if (!s.warning.empty() && s.error.empty()) warnings.push_back(config_.name + ": " + s.warning);
    if (!s.error.empty())
      warnings.push_back(config_.name + ": " + name(s.id) + " cannot run: " + s.error);
    else if (s.lane->kept_track())
      tracks.emplace_back(name(s.id), s.lane->kept_track());
  }
  check_field(m, warnings);
  m.particle = run_particle_stage(config_, out_dir_, tracks, ref, m.algorithms, warnings);
  if (acc_samples_ == 0)
    warnings.push_back(config_.input.rawlog + ": no accelerometer samples: no steps detected");
  write_steps_csv();
  const auto path_or_null = [](const std::string& p) {
    return p.empty() ? std::nullopt : std::optional(p);
  };
  m.run = config_.name;
  m.rawlog = config_.input.rawlog;
  m.samples = samples_;
  m.t0_s = t0_s;
  m.duration_s = samples_ > 0 ? last_t_s_ - t0_s : 0.0;
  if (reference_) m.heading_reference = name(config_.heading.reference);
  m.walk_start_s = walk_start_s_;
  m.walk_start_source = calibrations_.walk.walk_start_source;
  m.ground_truth = path_or_null(config_.input.ground_truth);
  m.waypoints = path_or_null(config_.input.waypoints);
  if (ref.length_m > 0.0) m.walked_distance_m = ref.length_m;
  m.walked_distance_source = path_or_null(ref.length_source);
  m.closed = ref.closed;
  m.closed_why = ref.closed_why;
  m.calibration = calibrations_.spin.report;
  m.calibration_3d = calibrations_.field.report;
  m.steps = steps_metrics();
  StepFacts facts;
  facts.acc_samples = acc_samples_;
  facts.detected = step_events_.size();
  facts.true_steps = m.steps.true_steps;
  for (std::size_t i = 0; i < step_lengths_m_.size(); ++i) {
    const double l = step_lengths_m_[i];
    facts.estimated_distance_m += l;
    if (l <= kLongestStep_m) continue;
    ++facts.long_steps;
    if (l > facts.longest_step_m) {
      facts.longest_step_m = l;
      facts.longest_step_after_s = step_events_[i].t_s - t0_s;
    }
  }
  if (ref.length_m > 0.0) facts.walked_distance_m = ref.length_m;
  facts.walked_distance_source = ref.length_source;
  for (const auto& w : step_warnings(facts)) warnings.push_back(config_.name + ": " + w);
  std::optional<RunFloors> floors;
  if (pressure_)
    floors = detect_run_floors(config_, *pressure_, out_dir_, waypoints_ ? &*waypoints_ : nullptr);
  if (floors) m.floors = floors->metrics;
  if (const auto w = floor_warning(waypoints_.value_or(std::vector<core::Waypoint>{}),
                                   floors ? &floors->detection : nullptr, t0_s))
    warnings.push_back(config_.name + ": " + *w);
  m.warnings = warnings;
  m.diagnostics = diagnostics_.finish();
  io::write_file_atomically(out_dir_ + "/metrics.json", eval::to_json(m).dump(2) + "\n");
  return m;
}

}  // namespace spinpdr::pipeline
