#include "spinpdr/pdr/step_length.h"

#include <algorithm>
#include <cmath>

#include "spinpdr/config/section.h"

namespace spinpdr::pdr {
namespace {

const config::Choices<StepModel> kModels = {{"linear", StepModel::linear},
                                            {"weinberg", StepModel::weinberg}};

}  // namespace

const std::string& to_string(StepModel model) {
  return config::choice_name(kModels, model);
}

StepLengthParams StepLengthParams::load(const config::Ini& ini) {
  StepLengthParams p;
  config::Section s(ini, "step_length");
  s.get_choice("model", p.model, kModels);
  s.get("k", p.k, 0.0, 10.0);
  s.get("weinberg_k", p.weinberg_k, 0.0, 10.0);
  const config::Choices<bool> edges = {{"bounded", true}, {"raw", false}};
  s.get_choice("edge_steps", p.bound_edge_steps, edges);
  s.finish();
  return p;
}

double linear_step_length_m(double peak_mps2, double valley_mps2, double k) {
  return k * std::max(0.0, peak_mps2 - valley_mps2);
}

double weinberg_step_length_m(double peak_mps2, double valley_mps2, double k) {
  return k * std::pow(std::max(0.0, peak_mps2 - valley_mps2), 0.25);
}

double step_length_m(const StepLengthParams& params, const StepEvent& step) {
  return params.model == StepModel::weinberg
             ? weinberg_step_length_m(step.peak_mps2, step.valley_mps2, params.weinberg_k)
             : linear_step_length_m(step.peak_mps2, step.valley_mps2, params.k);
}

}  // namespace spinpdr::pdr
