#include "step_delay.h"

#include <stdexcept>

namespace spinpdr::pipeline {

std::vector<StepView> StepDelay::add(double t_s, double raw_length_m,
                                     const std::optional<mrpt::poses::CPose2D>& truth) {
  const StepView v{state_.added++, t_s, raw_length_m, truth};
  if (!bounded_) return {v};
  state_.waiting.push_back(v);
  return release(state_.bounder.add(t_s, raw_length_m));
}

std::vector<StepView> StepDelay::advance(double t_s) {
  if (!bounded_ || state_.waiting.empty()) return {};
  return release(state_.bounder.advance(t_s));
}

std::vector<StepView> StepDelay::flush() {
  if (!bounded_) return {};
  return release(state_.bounder.flush());
}

std::vector<StepView> StepDelay::release(const std::vector<pdr::EdgeStepBounder::Final>& finals) {
  std::vector<StepView> out;
  for (const auto& f : finals) {
    // The bounder numbers the steps as they were added and hands them out in that order.
    if (state_.waiting.empty() || state_.waiting.front().index != f.index)
      throw std::logic_error("StepDelay: a final step out of order");
    out.push_back(state_.waiting.front());
    out.back().length_m = f.length_m;
    state_.waiting.pop_front();
  }
  return out;
}

}  // namespace spinpdr::pipeline
