#include "spinpdr/pdr/step_detector.h"

#include <algorithm>
#include <cmath>

#include "spinpdr/config/section.h"
#include "spinpdr/stats/order.h"

namespace spinpdr::pdr {

namespace {
// A valley older than this belongs to standing still, not to the step that follows.
constexpr double kValleyMemory_s = 1.5;

const config::Choices<StepMethod> kMethods = {{"paper", StepMethod::paper},
                                              {"adaptive", StepMethod::adaptive}};
}  // namespace

const std::string& to_string(StepMethod method) {
  return config::choice_name(kMethods, method);
}

StepDetectionParams StepDetectionParams::load(const config::Ini& ini) {
  StepDetectionParams p;
  config::Section s(ini, "step_detection");
  s.get_choice("method", p.method, kMethods);
  s.get("lowpass_hz", p.lowpass_hz, 0.1, 50.0);
  s.get("min_peak_mps2", p.min_peak_mps2, 0.0, 100.0);
  s.get("min_interval_s", p.min_interval_s, 0.0, 10.0);
  s.get("adaptive_window_s", p.adaptive_window_s, 0.1, 60.0);
  s.get("adaptive_sigmas", p.adaptive_sigmas, -5.0, 5.0);
  s.get("min_prominence_mps2", p.min_prominence_mps2, 0.0, 50.0);
  s.finish();
  return p;
}

StepDetector::StepDetector(const StepDetectionParams& params, double sample_rate_hz)
    : params_(params), lowpass_(butterworth_lowpass(params.lowpass_hz, sample_rate_hz)) {}

void StepDetector::reset() {
  state_ = State{};
}

double StepDetector::threshold(double y, double dt_s) {
  State& s = state_;
  if (params_.method != StepMethod::adaptive) return params_.min_peak_mps2;
  if (!s.have_level) {
    s.level_mean = y;
    s.have_level = true;
  }
  const double a = std::clamp(dt_s / params_.adaptive_window_s, 0.0, 1.0);
  const double d = y - s.level_mean;
  s.level_mean += a * d;
  s.level_var += a * (d * d - s.level_var);
  return s.level_mean + params_.adaptive_sigmas * std::sqrt(s.level_var);
}

std::optional<StepEvent> StepDetector::update(double t_s, double acc_norm_mps2) {
  State& s = state_;
  const double y = filter(lowpass_, s.lowpass, acc_norm_mps2);
  // The level as it was before this sample judges the peak one sample back.
  const double limit = threshold(y, s.have1 ? t_s - s.t1 : 0.0);
  s.limit_mps2 = limit;
  std::optional<StepEvent> step;
  const double valley = s.valley_window.empty() ? s.y1 : s.valley_window.front().second;
  const bool prominent =
      params_.method != StepMethod::adaptive || s.y1 - valley >= params_.min_prominence_mps2;
  if (s.have2 && s.y1 > s.y2 && s.y1 >= y && s.y1 > limit && prominent &&
      s.t1 - s.last_step_s >= params_.min_interval_s) {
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

std::vector<bool> standing_steps(const std::vector<StepEvent>& steps, double window_s,
                                 double ratio) {
  std::vector<bool> standing(steps.size(), false);
  if (steps.empty() || ratio <= 0.0) return standing;
  std::vector<double> ranges;
  for (const auto& s : steps) ranges.push_back(s.peak_mps2 - s.valley_mps2);
  const double limit = ratio * *stats::median(ranges);  // not empty: steps is not
  // The steps within window_s of step i are [lo, hi): both ends only move forward.
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    while (steps[lo].t_s < steps[i].t_s - window_s) ++lo;
    while (hi < steps.size() && steps[hi].t_s <= steps[i].t_s + window_s) ++hi;
    // Never empty: the window holds step i.
    standing[i] = *stats::median({ranges.begin() + static_cast<std::ptrdiff_t>(lo),
                                  ranges.begin() + static_cast<std::ptrdiff_t>(hi)}) < limit;
  }
  return standing;
}

}  // namespace spinpdr::pdr
