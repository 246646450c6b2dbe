#pragma once
// Shared helpers of the simulator tests: scenario files, a cached simulation per scenario, and
// the paper's step detector (written here, in the tests, on purpose: the simulator shares no
// code with the estimators).
#include <nlohmann/json.hpp>

#include <string>
#include <vector>

#include "spinpdr/core/imu_sample.h"
#include "spinpdr/core/track.h"
#include "spinpdr/sim/scenario.h"
#include "spinpdr/sim/simulate.h"

namespace spinpdr::sim::test {

/// config_ini/scenarios/<name>.ini of the source tree.
std::string scenario_file(const std::string& name);
/// The scenario with `section.key=value` overrides applied.
Scenario load(const std::string& name, const std::vector<std::string>& overrides = {});

/// A simulation written to a temporary folder, with everything read back from the files.
struct SimRun {
  SimFiles files;
  nlohmann::json meta;
  std::vector<core::ImuSample> samples;  ///< as read back from the rawlog
  core::Track truth;
  std::vector<core::TrueStep> steps;
};
/// Runs the named scenario once per test process (with the overrides) and caches the result.
const SimRun& simulated(const std::string& name, const std::vector<std::string>& overrides = {});

/// The paper's step detector: 5 Hz second-order Butterworth low-pass of |a|, local maxima
/// above 11 m/s^2 at least 0.4 s apart (of two closer ones the higher is kept).
struct DetectedStep {
  double t_s = 0.0;
  double peak_to_valley_mps2 =
      0.0;  ///< the peak less the lowest filtered |a| since the previous peak
};
std::vector<double> lowpass_5hz(const std::vector<double>& x, double rate_hz);
std::vector<DetectedStep> detect_steps(const std::vector<double>& t_s,
                                       const std::vector<double>& acc_norm, double rate_hz);

}  // namespace spinpdr::sim::test
