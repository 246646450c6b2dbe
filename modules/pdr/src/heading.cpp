#include "spinpdr/pdr/heading.h"

#include "spinpdr/pdr/angles.h"

namespace spinpdr::pdr {

double wrap_pi(double a) {
  // remainder() returns an angle in range unchanged; skipping the call for those (nearly every
  // heading difference) took it off the run's profile, where it was 5 %.
  if (a > -M_PI && a <= M_PI) return a;
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

double heading_from_field_rad(double m_forward, double m_left, double declination_rad) {
  return wrap_pi(std::atan2(m_forward, m_left) - declination_rad);
}

MagneticHeading::MagneticHeading(const HorizontalCalibration& calibration, double declination_rad)
    : calibration_(calibration), declination_rad_(declination_rad) {}

void MagneticHeading::update(const BodySample& s) {
  if (!s.has_mag) return;
  const Eigen::Vector2d h = calibration_.apply(s.mag_uT.head<2>());
  state_.heading_rad = heading_from_field_rad(h.x(), h.y(), declination_rad_);
}

}  // namespace spinpdr::pdr
