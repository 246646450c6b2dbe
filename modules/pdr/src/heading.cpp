#include "spinpdr/pdr/heading.h"

#include "spinpdr/core/angles.h"

namespace spinpdr::pdr {

double heading_from_field_rad(double m_forward, double m_left, double declination_rad) {
  return core::wrap_pi(std::atan2(m_forward, m_left) - declination_rad);
}

MagneticHeading::MagneticHeading(const HorizontalCalibration& calibration, double declination_rad)
    : calibration_(calibration), declination_rad_(declination_rad) {}

void MagneticHeading::update(const BodySample& s) {
  if (!s.has_mag) return;
  const Eigen::Vector2d h = calibration_.apply(s.mag_uT.head<2>());
  state_.heading_rad = heading_from_field_rad(h.x(), h.y(), declination_rad_);
}

}  // namespace spinpdr::pdr
