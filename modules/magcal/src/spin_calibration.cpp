#include "spinpdr/magcal/spin_calibration.h"

#include "fit_detail.h"

namespace spinpdr::magcal {

SpinCalibrationResult fit_spin_window(const SpinWindow& spin, const std::vector<double>& t_s,
                                      const std::vector<Eigen::Vector2d>& field_uT,
                                      const EllipseFitParams& params) {
  SpinCalibrationResult out;
  out.spin = spin;
  const std::string span =
      "spin window " + detail::fixed(spin.start_s, 2) + "-" + detail::fixed(spin.end_s, 2) + " s";
  if (t_s.size() != field_uT.size()) {
    out.error = span + ": " + std::to_string(t_s.size()) + " times but " +
                std::to_string(field_uT.size()) + " field samples";
    return out;
  }
  // Sample times are the window's own edges, so a tolerance far below a sample period keeps
  // them in despite the rounding of origin + offset.
  constexpr double kTolerance_s = 1e-9;
  const double from_s = spin.origin_s + spin.start_s - kTolerance_s;
  const double to_s = spin.origin_s + spin.end_s + kTolerance_s;
  std::vector<Eigen::Vector2d> points;
  for (std::size_t i = 0; i < t_s.size(); ++i)
    if (t_s[i] >= from_s && t_s[i] <= to_s) points.push_back(field_uT[i]);
  auto fit = fit_ellipse(points, params);
  if (!fit.ok()) {
    out.error = span + ": " + fit.error;
    return out;
  }
  out.fit = std::move(fit.fit);
  return out;
}

SpinCalibrationResult calibrate_spin(const std::vector<double>& t_s,
                                     const std::vector<double>& yaw_rate_radps,
                                     const std::vector<Eigen::Vector2d>& field_uT,
                                     const SpinDetectionParams& params) {
  if (field_uT.size() != t_s.size())
    return {std::nullopt, std::nullopt,
            "spin calibration: " + std::to_string(t_s.size()) + " times but " +
                std::to_string(field_uT.size()) + " field samples"};
  const auto spin = detect_spin(t_s, yaw_rate_radps, params);
  if (!spin.ok()) return {std::nullopt, std::nullopt, spin.error};
  return fit_spin_window(*spin.spin, t_s, field_uT, params.fit_params());
}

}  // namespace spinpdr::magcal
