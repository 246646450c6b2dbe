#include "spinpdr/pdr/heuristic.h"

#include <cmath>

#include "spinpdr/config/section.h"
#include "spinpdr/core/angles.h"
#include "spinpdr/pdr/grid.h"

namespace spinpdr::pdr {

HeuristicParams HeuristicParams::load(const config::Ini& ini) {
  HeuristicParams p;
  config::Section s(ini, "heuristic");
  get_directions(s, p.directions);
  if (s.get("grid_deg", p.grid_deg) && p.grid_deg != "auto") {
    double deg = 0.0;
    s.get("grid_deg", deg, -360.0, 360.0);  // a number when not "auto"
  }
  s.get("block_s", p.block_s, 0.05, 60.0);
  s.get("straight_threshold_deg", p.straight_threshold_deg, 0.0, 90.0);
  s.get("max_error_deg", p.max_error_deg, 0.0, 45.0);
  s.get("gain", p.gain, 0.0, 1.0);
  s.get("rate_gain", p.rate_gain, 0.0, 1.0);
  s.finish();
  return p;
}

HeuristicHeading::HeuristicHeading(const HeuristicParams& params) : params_(params) {
  reset();
}

void HeuristicHeading::reset() {
  state_ = State{};
  if (params_.grid_deg != "auto") state_.grid_rad = std::stod(params_.grid_deg) * core::kDegToRad;
}

void HeuristicHeading::update(const BodySample& s) {
  State& st = state_;
  st.gyro.update(s);
  st.gyro_heading_rad = st.gyro.heading_rad();
  if (st.have_t) st.correction_rad += st.drift_rate_radps * (s.t_s - st.last_t_s);
  st.last_t_s = s.t_s;
  if (!st.have_t) st.block_start_s = s.t_s;
  st.have_t = true;
  if (const auto psi = heading_rad()) st.block.add(*psi);
  if (s.t_s - st.block_start_s >= params_.block_s) end_block(s.t_s);
}

void HeuristicHeading::end_block(double t_s) {
  State& st = state_;
  const bool have_block = !st.block.empty();
  const double mean = st.block.mean_rad();
  st.block.clear();
  st.block_start_s = t_s;
  if (!have_block) return;
  const auto previous = st.previous_block_rad;
  st.previous_block_rad = mean;
  if (!previous ||
      std::abs(core::wrap_pi(mean - *previous)) > params_.straight_threshold_deg * core::kDegToRad)
    return;  // turning, or the first block: no correction
  if (!st.grid_rad) st.grid_rad = mean;
  const double error = off_grid_rad(mean, *st.grid_rad, params_.directions);
  if (std::abs(error) > params_.max_error_deg * core::kDegToRad) return;
  st.correction_rad += params_.gain * error;
  st.drift_rate_radps += params_.rate_gain * error / params_.block_s;
  st.previous_block_rad = mean - params_.gain * error;
}

std::optional<double> HeuristicHeading::heading_rad() const {
  const auto& g = state_.gyro_heading_rad;
  if (!g) return std::nullopt;
  return core::wrap_pi(*g - state_.correction_rad);
}

void HeuristicHeading::align_heading(double psi_rad) {
  state_.gyro.align_heading(psi_rad + state_.correction_rad);
  state_.gyro_heading_rad = state_.gyro.heading_rad();
  state_.previous_block_rad.reset();
  state_.block.clear();
}

}  // namespace spinpdr::pdr
