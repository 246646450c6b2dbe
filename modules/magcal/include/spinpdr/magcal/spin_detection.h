#pragma once
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "spinpdr/magcal/ellipse_fit.h"

namespace spinpdr::config {
class Ini;
}

namespace spinpdr::magcal {

/// How the in-place spin before walking is found, and how its ellipse fit is judged. Loaded
/// from the INI section [spin_calibration].
struct SpinDetectionParams {
  /// Override of the detection: the window in seconds from the file's first sample [s]. Both
  /// or neither.
  std::optional<double> start_s;
  std::optional<double> end_s;
  double min_rate_dps = 45.0;  ///< a spin's smoothed |rate| stays above this [deg/s]
  /// The window is widened from the part above min_rate_dps to where the smoothed rate falls
  /// below this (or changes sign), then trimmed to where the raw rate exceeds it, so that the
  /// ramps at both ends count but the smoothing's spread does not [deg/s].
  double edge_rate_dps = 10.0;
  double min_turns = 1.5;           ///< integrated angle over the window / 360 deg [-]
  double min_duration_s = 2.0;      ///< time above min_rate_dps within the window [s]
  double smoothing_s = 0.5;         ///< centred moving-average length of the rate [s]; 0: none
  double min_coverage_deg = 270.0;  ///< of the ellipse fit, see EllipseFitParams
  double max_residual_pct = 20.0;   ///< of the ellipse fit, see EllipseFitParams
  /// `fallback`: without a spin or its fit, spincal takes the horizontal part of the 3-D
  /// calibration (or the sensor's own) with a warning (true, "auto"), or cannot run (false,
  /// "none").
  bool fallback = true;

  /// Defaults overlaid with [spin_calibration] (absent section: defaults). Throws
  /// config::ConfigError for bad values, unknown keys, or only one of start_s/end_s.
  [[nodiscard]] static SpinDetectionParams load(const config::Ini& ini);
  EllipseFitParams fit_params() const { return {min_coverage_deg, max_residual_pct}; }
};

enum class SpinDirection { counter_clockwise, clockwise };  ///< seen from above (about "up")
const char* to_string(SpinDirection d);                     ///< "counter_clockwise" or "clockwise"

/// The spin window. Times count from origin_s, the first sample's time.
struct SpinWindow {
  double origin_s = 0.0;        ///< t_s[0] [s]
  double start_s = 0.0;         ///< first sample in the window, from origin_s [s]
  double end_s = 0.0;           ///< last sample in the window, from origin_s [s]
  std::size_t first_index = 0;  ///< into the series given to detect_spin
  std::size_t end_index = 0;    ///< one past the last sample in the window
  bool overridden = false;      ///< from start_s/end_s rather than detected
  bool rate_known = true;       ///< false for an override without rates: turns, rate are 0
  double turns = 0.0;           ///< |integrated rate| / 2 pi over the window [-]
  SpinDirection direction = SpinDirection::counter_clockwise;
  double mean_rate_dps = 0.0;  ///< |integrated rate| / duration [deg/s]

  double duration_s() const { return end_s - start_s; }
};

/// The window on success; otherwise a one-line reason ("no spin found: ...").
struct SpinDetectionResult {
  std::optional<SpinWindow> spin;
  std::string error;  ///< empty on success
  bool ok() const { return spin.has_value(); }
};

/// Finds the first in-place spin: a run of one sign where the smoothed rate about the up axis
/// stays above min_rate_dps for min_duration_s, widened to edge_rate_dps, with at least
/// min_turns; or takes params' start_s/end_s when set. `t_s` must be strictly increasing and
/// start at the file's first sample; `yaw_rate_radps` (counter-clockwise positive, the caller
/// maps axes) has the same length, or is empty with an override.
SpinDetectionResult detect_spin(const std::vector<double>& t_s,
                                const std::vector<double>& yaw_rate_radps,
                                const SpinDetectionParams& params);

}  // namespace spinpdr::magcal
