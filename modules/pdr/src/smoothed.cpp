#include "spinpdr/pdr/smoothed.h"

#include <algorithm>
#include <cmath>

#include "spinpdr/config/section.h"
#include "spinpdr/core/angles.h"
#include "spinpdr/pdr/angles.h"

namespace spinpdr::pdr {

SmoothedParams SmoothedParams::load(const config::Ini& ini) {
  SmoothedParams p;
  config::Section s(ini, "smoothed");
  s.get("huber_deg", p.huber_deg, 0.01, 180.0);
  s.get("drift", p.drift);
  s.get("max_rate_hz", p.max_rate_hz, 0.01, 1e6);
  s.get("standing_ratio", p.standing_ratio, 0.0, 1.0);
  s.get("standing_window_s", p.standing_window_s, 0.01, 60.0);
  s.get("learn_bias_while_walking", p.learn_bias_while_walking);
  s.finish();
  return p;
}

std::optional<OffsetLine> fit_offset_line(const OffsetSample* first, const OffsetSample* last,
                                          double huber_rad, bool drift) {
  if (first == last) return std::nullopt;
  OffsetLine line;
  CircularMean start;
  double t_sum = 0.0, t_min = HUGE_VAL, t_max = -HUGE_VAL;
  for (const OffsetSample* p = first; p != last; ++p) {
    const OffsetSample& s = *p;
    start.add(s.offset_rad);
    t_sum += s.t_s;
    t_min = std::min(t_min, s.t_s);
    t_max = std::max(t_max, s.t_s);
  }
  line.offset_rad = start.mean_rad();
  // Times about their mean: the normal equations stay well conditioned on UNIX clocks.
  line.t_ref_s = t_sum / static_cast<double>(last - first);
  // Each pass solves for a correction to the line from the wrapped residuals, so that offsets
  // on either side of +-pi are one cluster. At most 30 passes: Huber's IRLS settles within a
  // few, and stops once a pass moves the line by under 1e-9 rad anywhere in the span (live
  // refits once a second over the whole walk so far, so the passes are most of its cost).
  const double reach_s = std::max(t_max - line.t_ref_s, line.t_ref_s - t_min);
  for (int pass = 0; pass < 30; ++pass) {
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, y0 = 0.0, y1 = 0.0;
    for (const OffsetSample* p = first; p != last; ++p) {
      const OffsetSample& s = *p;
      const double r = core::wrap_pi(s.offset_rad - line.at(s.t_s));
      const double w = std::abs(r) <= huber_rad ? 1.0 : huber_rad / std::abs(r);
      const double dt = s.t_s - line.t_ref_s;
      s0 += w;
      s1 += w * dt;
      s2 += w * dt * dt;
      y0 += w * r;
      y1 += w * dt * r;
    }
    const double det = s0 * s2 - s1 * s1;
    double d_offset = 0.0, d_drift = 0.0;
    if (drift && det > 1e-12 * s0 * s2) {
      d_offset = (s2 * y0 - s1 * y1) / det;
      d_drift = (s0 * y1 - s1 * y0) / det;
    } else {
      d_offset = y0 / s0;
    }
    line.offset_rad += d_offset;
    line.drift_radps += d_drift;
    if (std::abs(d_offset) + std::abs(d_drift) * reach_s < 1e-9) break;
  }
  line.offset_rad = core::wrap_pi(line.offset_rad);
  return line;
}

SmoothedHeading::SmoothedHeading(const SmoothedParams& params, const FusedParams& gyro,
                                 const FieldCalibration& calibration,
                                 const FieldReference& reference, double declination_rad,
                                 double walk_start_s, std::optional<GridParams> grid)
    : params_(params),
      grid_(grid),
      prototype_(FusedHeading(gyro, calibration, reference, declination_rad),
                 FieldOffsets::hold_from_s(params, walk_start_s)),
      state_(prototype_) {}

void SmoothedHeading::reset() {
  state_ = State(prototype_);
}

void FieldOffsets::update(const BodySample& sample, double max_rate_hz) {
  if (sample.t_s >= hold_bias_from_s) fused.hold_bias();
  fused.update(sample);
  if (fused.magnetic_samples() == fused_mag_samples) return;
  fused_mag_samples = fused.magnetic_samples();
  const double psi = fused.last_magnetic_rad();
  if (!start_rad) start_rad = psi;
  // 0.999: samples a period apart are often a rounding under it.
  if (sample.t_s - last_kept_t_s < 0.999 / max_rate_hz) return;
  last_kept_t_s = sample.t_s;
  offsets.push_back({sample.t_s, core::wrap_pi(psi - *gyro_heading_rad())});
}

const OffsetSample* FieldOffsets::first_fitted(double walk_start_s,
                                               double before_walk_from_s) const {
  const auto from = [this](double t) {
    return std::lower_bound(offsets.begin(), offsets.end(), t,
                            [](const OffsetSample& s, double t_s) { return s.t_s < t_s; });
  };
  auto it = from(walk_start_s);
  if (it == offsets.end()) it = from(before_walk_from_s);
  return offsets.data() + (it == offsets.end() ? 0 : it - offsets.begin());
}

std::optional<double> FieldOffsets::gyro_heading_rad() const {
  if (!start_rad) return std::nullopt;
  return *start_rad + fused.gyro_psi_rad();
}

void SmoothedHeading::update(const BodySample& sample) {
  state_.field.update(sample, params_.max_rate_hz);
}

std::optional<double> SmoothedHeading::heading_rad() const {
  return state_.field.gyro_heading_rad();
}

void SmoothedHeading::finish(double walk_start_s) {
  const auto& offsets = state_.field.offsets;
  state_.line =
      fit_offset_line(state_.field.first_fitted(walk_start_s), offsets.data() + offsets.size(),
                      params_.huber_deg * core::kDegToRad, params_.drift);
}

double SmoothedHeading::correction_rad(double t_s) const {
  return (state_.line ? state_.line->at(t_s) : 0.0) + state_.snap.at(t_s);
}

void SmoothedHeading::refine(const std::vector<StepHeading>& steps) {
  if (grid_) state_.snap = snap_to_grid(steps, *grid_);
}

std::vector<bool> SmoothedHeading::steps_left_out(const std::vector<StepEvent>& steps) const {
  return standing_steps(steps, params_.standing_window_s, params_.standing_ratio);
}

std::vector<std::pair<std::string, double>> SmoothedHeading::diagnostics() const {
  std::vector<std::pair<std::string, double>> d = {
      {"magnetic_samples", static_cast<double>(state_.field.offsets.size())}};
  if (state_.line) {
    d.emplace_back("offset_deg", state_.line->offset_rad / core::kDegToRad);
    d.emplace_back("drift_dps", state_.line->drift_radps / core::kDegToRad);
  }
  if (grid_) {
    if (state_.snap.grid_rad) d.emplace_back("grid_deg", *state_.snap.grid_rad / core::kDegToRad);
    d.emplace_back("straight_steps", static_cast<double>(state_.snap.straight_steps));
    d.emplace_back("snapped_steps", static_cast<double>(state_.snap.t_s.size()));
  }
  for (const auto& kv : state_.field.fused.diagnostics())
    if (kv.first == "still_s" || kv.first == "gyro_bias_dps") d.push_back(kv);
  return d;
}

}  // namespace spinpdr::pdr
