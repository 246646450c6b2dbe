#pragma once
#include <Eigen/Core>

#include <vector>

namespace spinpdr::sim {

/// The Earth's field in ENU [uT]: F (cos I sin D, cos I cos D, -sin I), with inclination I
/// positive downwards (northern hemisphere) and declination D positive east of north.
Eigen::Vector3d earth_field_enu_uT(double intensity_uT, double inclination_deg,
                                   double declination_deg);

/// A magnetic dipole (a steel pillar, a radiator, a loudspeaker) in world ENU coordinates.
struct Dipole {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment_Am2 = Eigen::Vector3d::Zero();
};

/// The field of a point dipole at `point` [uT]: mu0/(4 pi) (3 (m.r^) r^ - m) / |r|^3.
/// Closer than 5 cm it is evaluated at 5 cm (the point model does not hold inside the object).
Eigen::Vector3d dipole_field_uT(const Dipole& dipole, const Eigen::Vector3d& point_m);

/// The field the walker moves through: Earth's uniform field plus local anomalies.
struct MagneticWorld {
  Eigen::Vector3d earth_uT = Eigen::Vector3d::Zero();
  std::vector<Dipole> dipoles;
  Eigen::Vector3d field_uT(const Eigen::Vector3d& point_m) const;
};

}  // namespace spinpdr::sim
