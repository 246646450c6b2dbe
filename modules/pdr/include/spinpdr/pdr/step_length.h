#pragma once
#include <string>

#include "spinpdr/config/ini.h"
#include "spinpdr/pdr/step_detector.h"

namespace spinpdr::pdr {

/// linear: the paper's eq. 5; weinberg: Weinberg (2002).
enum class StepModel { linear, weinberg };
const std::string& to_string(StepModel model);  ///< "linear" | "weinberg"

struct StepLengthParams {
  StepModel model = StepModel::linear;
  double k = 0.052;          ///< linear: L = k (|a|max - |a|min) [m per m/s^2]
  double weinberg_k = 0.42;  ///< Weinberg: L = K (|a|max - |a|min)^(1/4) [m / (m/s^2)^(1/4)]
  /// `edge_steps = bounded` (the default) caps the first and last step of each walking bout
  /// (edge_steps.h); `raw` keeps every step as the model gives it.
  bool bound_edge_steps = true;

  /// Loads [step_length]; throws config::ConfigError.
  static StepLengthParams load(const config::Ini& ini);
};

/// The paper's eq. 5.
double linear_step_length_m(double peak_mps2, double valley_mps2, double k);
/// Weinberg (2002): L = K (max - min)^(1/4).
double weinberg_step_length_m(double peak_mps2, double valley_mps2, double k);
double step_length_m(const StepLengthParams& params, const StepEvent& step);

}  // namespace spinpdr::pdr
