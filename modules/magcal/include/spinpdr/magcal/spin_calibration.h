#pragma once
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "spinpdr/magcal/ellipse_fit.h"
#include "spinpdr/magcal/spin_detection.h"

namespace spinpdr::magcal {

/// The paper's spin calibration (its eqs. 12-16): the window and, on success, the ellipse.
struct SpinCalibrationResult {
  std::optional<SpinWindow> spin;  ///< the window used, also when the fit failed
  std::optional<EllipseFit> fit;   ///< on success
  std::string error;               ///< empty on success, else one line
  bool ok() const { return fit.has_value(); }
};

/// Fits the ellipse to the horizontal field samples whose time t_s [s, same clock as the spin's
/// origin_s] lies inside the window. `field_uT` holds the two horizontal components, in the
/// order that the heading formula uses, one per time.
SpinCalibrationResult fit_spin_window(const SpinWindow& spin, const std::vector<double>& t_s,
                                      const std::vector<Eigen::Vector2d>& field_uT,
                                      const EllipseFitParams& params = {});

/// detect_spin, then fit_spin_window, on the samples of one stream: t_s from the file's first
/// sample, the rate about the up axis [rad/s] and the horizontal field [uT], all of one length.
SpinCalibrationResult calibrate_spin(const std::vector<double>& t_s,
                                     const std::vector<double>& yaw_rate_radps,
                                     const std::vector<Eigen::Vector2d>& field_uT,
                                     const SpinDetectionParams& params);

}  // namespace spinpdr::magcal
