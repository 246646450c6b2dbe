#include "spinpdr/pdr/step_detector.h"

#include <algorithm>

#include "spinpdr/config/section.h"

namespace spinpdr::pdr {

namespace {
// A valley older than this belongs to standing still, not to the step that follows.
constexpr double kValleyMemory_s = 1.5;
}  // namespace

StepDetectionParams StepDetectionParams::load(const config::Ini& ini) {
  StepDetectionParams p;
  config::Section s(ini, "step_detection");
  s.get("lowpass_hz", p.lowpass_hz, 0.1, 50.0);
  s.get("min_peak_mps2", p.min_peak_mps2, 0.0, 100.0);
  s.get("min_interval_s", p.min_interval_s, 0.0, 10.0);
  s.finish();
  return p;
}

StepDetector::StepDetector(const StepDetectionParams& params, double sample_rate_hz)
    : params_(params), lowpass_(butterworth_lowpass(params.lowpass_hz, sample_rate_hz)) {}

void StepDetector::reset() {
  state_ = State{};
}

std::optional<StepEvent> StepDetector::update(double t_s, double acc_norm_mps2) {
  State& s = state_;
  const double y = filter(lowpass_, s.lowpass, acc_norm_mps2);
  std::optional<StepEvent> step;
  if (s.have2 && s.y1 > s.y2 && s.y1 >= y && s.y1 > params_.min_peak_mps2 &&
      s.t1 - s.last_step_s >= params_.min_interval_s) {
    const double valley = s.valley_window.empty() ? s.y1 : s.valley_window.front().second;
    step = StepEvent{s.t1, s.y1, std::min(valley, s.y1)};
    s.last_step_s = s.t1;
    s.valley_window.clear();
  }
  // Sliding minimum over the samples after the last step and within kValleyMemory_s.
  while (!s.valley_window.empty() && s.valley_window.back().second >= y) s.valley_window.pop_back();
  s.valley_window.emplace_back(t_s, y);
  while (s.valley_window.front().first < t_s - kValleyMemory_s) s.valley_window.pop_front();
  s.y2 = s.y1;
  s.have2 = s.have1;
  s.y1 = y;
  s.t1 = t_s;
  s.have1 = true;
  return step;
}

}  // namespace spinpdr::pdr
