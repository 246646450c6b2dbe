#include "spinpdr/pdr/live.h"

#include <cmath>

#include "spinpdr/config/section.h"
#include "spinpdr/core/angles.h"

namespace spinpdr::pdr {

LiveParams LiveParams::load(const config::Ini& ini) {
  LiveParams p;
  config::Section s(ini, "live");
  s.get("snap", p.snap);
  s.get("refit_s", p.refit_s, 0.01, 3600.0);
  s.get("drift_after_s", p.drift_after_s, 0.0, 1e6);
  s.finish();
  return p;
}

bool straight_so_far(const std::deque<StepHeading>& recent, const GridParams& p) {
  const auto w = static_cast<std::size_t>(p.straight_steps);
  if (recent.size() < w + 1) return false;
  const double limit = p.straight_deg * core::kDegToRad, newest = recent.back().psi_rad;
  for (std::size_t j = recent.size() - w - 1; j + 1 < recent.size(); ++j)
    if (std::abs(core::wrap_pi(recent[j].psi_rad - newest)) >= limit) return false;
  return true;
}

LiveHeading::LiveHeading(const LiveParams& params, const SmoothedParams& line,
                         const FusedParams& gyro, const FieldCalibration& calibration,
                         const FieldReference& reference, double declination_rad,
                         double walk_start_s, double calibration_end_s,
                         std::optional<GridParams> grid)
    : params_(params),
      line_params_(line),
      grid_(params.snap ? grid : std::nullopt),
      walk_start_s_(walk_start_s),
      calibration_end_s_(calibration_end_s),
      prototype_(FusedHeading(gyro, calibration, reference, declination_rad),
                 FieldOffsets::hold_from_s(line, walk_start_s)),
      state_(prototype_) {}

void LiveHeading::reset() {
  state_ = State(prototype_);
}

void LiveHeading::update(const BodySample& sample) {
  State& st = state_;
  st.t_s = sample.t_s;
  st.field.update(sample, line_params_.max_rate_hz);
  if (grid_) {  // only the snap needs each step's heading
    st.gyro_sum_rad += st.field.fused.gyro_psi_rad();
    ++st.gyro_n;
  }
  if (!st.field.offsets.empty() && sample.t_s - st.last_fit_t_s >= params_.refit_s)
    fit_line(sample.t_s);
}

void LiveHeading::fit_line(double t_s) {
  State& st = state_;
  st.last_fit_t_s = t_s;
  const OffsetSample* first = st.field.first_fitted(walk_start_s_, calibration_end_s_);
  const OffsetSample* last = st.field.offsets.data() + st.field.offsets.size();
  const bool drift = line_params_.drift && (last - 1)->t_s - first->t_s >= params_.drift_after_s;
  if (const auto line =
          fit_offset_line(first, last, line_params_.huber_deg * core::kDegToRad, drift)) {
    st.line = *line;
    ++st.line_fits;
  }
}

std::optional<double> LiveHeading::base_rad(double gyro_psi_rad, double t_s) const {
  if (!state_.field.start_rad) return std::nullopt;
  return *state_.field.start_rad + gyro_psi_rad + state_.line.at(t_s);
}

std::optional<double> LiveHeading::heading_rad() const {
  const auto base = base_rad(state_.field.fused.gyro_psi_rad(), state_.t_s);
  if (!base) return base;
  return *base + state_.snap_rad;
}

void LiveHeading::on_step(double t_s, double length_m) {
  State& st = state_;
  if (!grid_ || st.gyro_n == 0) return;
  const double gyro = st.gyro_sum_rad / static_cast<double>(st.gyro_n);
  st.gyro_sum_rad = 0.0;
  st.gyro_n = 0;
  const auto base = base_rad(gyro, t_s);
  if (!base) return;
  st.recent.push_back({t_s, gyro, length_m});
  while (st.recent.size() > static_cast<std::size_t>(grid_->straight_steps) + 1)
    st.recent.pop_front();
  if (!straight_so_far(st.recent, *grid_)) return;
  st.straight.push_back({t_s, gyro, length_m});
  // The past straight steps vote with the line as it is now, not as it was when they were
  // walked: the grid learns from every refit, though their headings, once given, stay.
  std::vector<StepHeading> votes = st.straight;
  for (auto& v : votes) v.psi_rad = *base_rad(v.psi_rad, v.t_s);
  st.grid_rad = fit_grid(votes, std::vector<bool>(votes.size(), true), *grid_);
  if (!st.grid_rad) return;
  const double off = off_grid_rad(*base, *st.grid_rad, grid_->directions);
  if (std::abs(off) > grid_->max_error_deg * core::kDegToRad) return;
  st.snap_rad = -off;
  ++st.snapped;
}

std::vector<std::pair<std::string, double>> LiveHeading::diagnostics() const {
  const State& st = state_;
  std::vector<std::pair<std::string, double>> d = {
      {"magnetic_samples", static_cast<double>(st.field.offsets.size())},
      {"line_fits", static_cast<double>(st.line_fits)}};
  if (st.line_fits > 0) {
    d.emplace_back("offset_deg", st.line.offset_rad / core::kDegToRad);
    d.emplace_back("drift_dps", st.line.drift_radps / core::kDegToRad);
  }
  if (grid_) {
    if (st.grid_rad) d.emplace_back("grid_deg", *st.grid_rad / core::kDegToRad);
    d.emplace_back("straight_steps", static_cast<double>(st.straight.size()));
    d.emplace_back("snapped_steps", static_cast<double>(st.snapped));
  }
  for (const auto& kv : st.field.fused.diagnostics())
    if (kv.first == "still_s" || kv.first == "gyro_bias_dps") d.push_back(kv);
  return d;
}

}  // namespace spinpdr::pdr
