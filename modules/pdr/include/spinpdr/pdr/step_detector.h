#pragma once
#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "spinpdr/config/ini.h"
#include "spinpdr/pdr/biquad.h"

namespace spinpdr::pdr {

/// The paper's peak detector (Sec. 5): low-pass |a| at lowpass_hz; a step is a local maximum
/// above min_peak_mps2, at least min_interval_s after the previous step.
///
/// `adaptive` replaces the fixed threshold by one that follows the signal's own level: the
/// running mean of the low-passed |a| plus adaptive_sigmas running standard deviations (both
/// over adaptive_window_s), and asks each peak to rise min_prominence_mps2 above the valley
/// before it. A phone held in front of the body peaks at 11-11.6 m/s^2, where the paper's
/// fixed 11 m/s^2 misses steps.
enum class StepMethod { paper, adaptive };
const std::string& to_string(StepMethod method);  ///< "paper" | "adaptive"

struct StepDetectionParams {
  StepMethod method = StepMethod::paper;
  double lowpass_hz = 5.0;           ///< [Hz]
  double min_peak_mps2 = 11.0;       ///< paper: the fixed threshold [m/s^2]
  double min_interval_s = 0.4;       ///< [s]
  double adaptive_window_s = 2.0;    ///< adaptive: time constant of the running level [s]
  double adaptive_sigmas = 0.5;      ///< adaptive: threshold above the running mean [sd]
  double min_prominence_mps2 = 1.0;  ///< adaptive: peak minus preceding valley [m/s^2]

  /// Loads [step_detection] (every key optional); throws config::ConfigError.
  static StepDetectionParams load(const config::Ini& ini);
};

struct StepEvent {
  double t_s = 0.0;          ///< time of the peak [s]
  double peak_mps2 = 0.0;    ///< low-passed |a| at the peak
  double valley_mps2 = 0.0;  ///< lowest low-passed |a| since the previous step, within 1.5 s
};

/// Streams |a| samples and reports each step one sample after its peak.
class StepDetector {
 public:
  StepDetector(const StepDetectionParams& params, double sample_rate_hz);
  void reset();
  std::optional<StepEvent> update(double t_s, double acc_norm_mps2);
  /// The low-passed |a| of the last sample.
  double filtered_mps2() const { return state_.y1; }
  /// The threshold the last sample's peak test used (min_peak_mps2 for the paper's method).
  double threshold_mps2() const { return state_.limit_mps2; }

 private:
  struct State {
    BiquadState lowpass;
    bool have1 = false, have2 = false;
    double y1 = 0.0, y2 = 0.0, t1 = 0.0;  ///< the last two filtered values, time of y1
    double last_step_s = -1e300;
    /// (t, y) with increasing y: the front is the minimum of the valley window.
    std::deque<std::pair<double, double>> valley_window;
    bool have_level = false;
    double level_mean = 0.0, level_var = 0.0;  ///< running level of y (adaptive)
    double limit_mps2 = 0.0;                   ///< the last threshold, for diagnostics
  };
  /// The threshold a peak must pass now; updates the running level with y.
  double threshold(double y, double dt_s);
  StepDetectionParams params_;
  Biquad lowpass_;
  State state_;
};

/// Which steps were found while the person stood: those where the median peak-to-valley range
/// of the steps within window_s of it (itself included) is under `ratio` times the median range
/// of all `steps`. Swaying and handling a phone while standing make peaks above the threshold
/// too, but weaker than walking's (a hand-held phone at the IPIN trials' turnaround stands:
/// 0.7-2 m/s^2, against 2-4 walking). It looks window_s ahead, so only a method that waits
/// for the end of the walk can use it; ratio 0 finds none.
std::vector<bool> standing_steps(const std::vector<StepEvent>& steps, double window_s,
                                 double ratio);

}  // namespace spinpdr::pdr
