#include "spinpdr/pdr/spincal3d.h"

#include <algorithm>
#include <cmath>

#include "spinpdr/config/section.h"
#include "spinpdr/pdr/angles.h"

namespace spinpdr::pdr {

double lowpass_weight(double dt_s, double tau_s) {
  if (!(dt_s > 0.0)) return 0.0;
  if (!(tau_s > 0.0)) return 1.0;
  return -std::expm1(-dt_s / tau_s);
}

void GravityFilter::update(double t_s, const Eigen::Vector3d& acc) {
  State& st = state_;
  if (!st.primed) {
    st.acc_mps2 = acc;
    st.primed = true;
  } else {
    st.acc_mps2 += lowpass_weight(t_s - st.last_t_s, tau_s_) * (acc - st.acc_mps2);
  }
  st.last_t_s = t_s;
}

std::optional<Eigen::Vector3d> GravityFilter::up() const {
  if (!state_.primed || state_.acc_mps2.norm() < 1e-9) return std::nullopt;
  return state_.acc_mps2.normalized();
}

std::optional<double> tilt_compensated_heading_rad(const Eigen::Vector3d& field,
                                                   const Eigen::Vector3d& up_in,
                                                   double declination_rad) {
  const Eigen::Vector3d up = up_in.normalized();
  // Forward and left in the horizontal plane: the heading formula of a level sensor then
  // applies unchanged to the field's components along them.
  const Eigen::Vector3d forward = Eigen::Vector3d::UnitX() - up.x() * up;
  if (forward.norm() < 1e-6) return std::nullopt;
  const Eigen::Vector3d f = forward.normalized();
  const Eigen::Vector3d left = up.cross(f);
  const Eigen::Vector3d horizontal = field - field.dot(up) * up;
  if (horizontal.norm() < 1e-9 * std::max(1.0, field.norm())) return std::nullopt;
  return heading_from_field_rad(horizontal.dot(f), horizontal.dot(left), declination_rad);
}

double dip_angle_rad(const Eigen::Vector3d& field, const Eigen::Vector3d& up) {
  const double n = field.norm();
  if (n <= 0.0) return 0.0;
  return std::asin(std::clamp(-field.dot(up.normalized()) / n, -1.0, 1.0));
}

namespace {
const config::Choices<FieldWindow> kWindows = {{"auto", FieldWindow::automatic},
                                               {"spin", FieldWindow::spin},
                                               {"motion", FieldWindow::motion},
                                               {"before_walk", FieldWindow::before_walk}};
const config::Choices<FieldFallback> kFallbacks = {{"auto", FieldFallback::automatic},
                                                   {"none", FieldFallback::none},
                                                   {"factory", FieldFallback::factory}};
}  // namespace

const std::string& to_string(FieldWindow window) {
  return config::choice_name(kWindows, window);
}

const std::string& to_string(FieldFallback fallback) {
  return config::choice_name(kFallbacks, fallback);
}

Spincal3dParams Spincal3dParams::load(const config::Ini& ini) {
  Spincal3dParams p;
  config::Section s(ini, "spincal3d");
  s.get("gravity_tau_s", p.gravity_tau_s, 0.01, 60.0);
  s.get_choice("window", p.window, kWindows);
  s.get("motion_rate_dps", p.motion_rate_dps, 1.0, 2000.0);
  s.get("motion_smoothing_s", p.motion_smoothing_s, 0.0, 10.0);
  s.get("motion_gap_s", p.motion_gap_s, 0.0, 60.0);
  s.get("motion_min_duration_s", p.motion_min_duration_s, 0.0, 600.0);
  s.get("jump_uT", p.jump_uT, 0.1, 1000.0);
  s.get("jump_skip_s", p.jump_skip_s, 0.0, 60.0);
  s.get("max_residual_pct", p.max_residual_pct, 0.1, 100.0);
  s.get("min_thickness_ratio", p.min_thickness_ratio, 0.0, 1.0);
  s.get_choice("fallback", p.fallback, kFallbacks);
  s.finish();
  return p;
}

TiltCompensatedHeading::TiltCompensatedHeading(const Spincal3dParams& params,
                                               const FieldCalibration& calibration,
                                               double declination_rad)
    : params_(params),
      calibration_(calibration),
      declination_rad_(declination_rad),
      state_{GravityFilter(params.gravity_tau_s), std::nullopt} {}

std::optional<double> calibrated_heading_rad(const FieldCalibration& calibration,
                                             const Eigen::Vector3d& h, const Eigen::Vector3d& up,
                                             double declination_rad) {
  if (calibration.horizontal_only) return heading_from_field_rad(h.x(), h.y(), declination_rad);
  return tilt_compensated_heading_rad(h, up, declination_rad);
}

void TiltCompensatedHeading::update(const BodySample& s) {
  State& st = state_;
  if (s.has_acc) st.gravity.update(s.t_s, s.acc_mps2);
  const auto up = st.gravity.up();
  if (!s.has_mag || !up) return;
  if (const auto psi =
          calibrated_heading_rad(calibration_, calibration_.apply(s.mag_uT), *up, declination_rad_))
    st.heading_rad = psi;
}

}  // namespace spinpdr::pdr
