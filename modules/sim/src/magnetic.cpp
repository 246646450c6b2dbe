#include "spinpdr/sim/magnetic.h"

#include <algorithm>
#include <cmath>

#include "spinpdr/core/angles.h"

namespace spinpdr::sim {

Eigen::Vector3d earth_field_enu_uT(double intensity_uT, double inclination_deg,
                                   double declination_deg) {
  const double I = inclination_deg * core::kDegToRad, D = declination_deg * core::kDegToRad;
  return intensity_uT *
         Eigen::Vector3d(std::cos(I) * std::sin(D), std::cos(I) * std::cos(D), -std::sin(I));
}

Eigen::Vector3d dipole_field_uT(const Dipole& dipole, const Eigen::Vector3d& point_m) {
  constexpr double kMu0Over4PiInMicrotesla = 0.1;  // 1e-7 T m/A
  const Eigen::Vector3d r = point_m - dipole.position_m;
  const double d = std::max(r.norm(), 0.05);
  const Eigen::Vector3d u =
      r.norm() > 0.0 ? Eigen::Vector3d(r / r.norm()) : Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d& m = dipole.moment_Am2;
  return kMu0Over4PiInMicrotesla * (3.0 * m.dot(u) * u - m) / (d * d * d);
}

Eigen::Vector3d MagneticWorld::field_uT(const Eigen::Vector3d& point_m) const {
  Eigen::Vector3d b = earth_uT;
  for (const auto& d : dipoles) b += dipole_field_uT(d, point_m);
  return b;
}

}  // namespace spinpdr::sim
