#include "spinpdr/pdr/attitude.h"

#include <cmath>

namespace spinpdr::pdr {

Eigen::Vector3d coning_rotation_vector(const Eigen::Vector3d& da0, const Eigen::Vector3d& da1) {
  return da1 + da0.cross(da1) / 12.0;
}

Eigen::Quaterniond quaternion_from_rotation_vector(const Eigen::Vector3d& phi) {
  const double angle = phi.norm();
  if (angle < 1e-12) {
    // sin(a/2)/a -> 1/2: first-order form, exact to O(a^2) where a^2 underflows anyway.
    return Eigen::Quaterniond(1.0, 0.5 * phi.x(), 0.5 * phi.y(), 0.5 * phi.z()).normalized();
  }
  const Eigen::Vector3d v = phi * (std::sin(0.5 * angle) / angle);
  return Eigen::Quaterniond(std::cos(0.5 * angle), v.x(), v.y(), v.z());
}

Eigen::Quaterniond levelled_attitude(const Eigen::Vector3d& acc) {
  if (acc.norm() < 1e-9) return Eigen::Quaterniond::Identity();
  // The rotation taking the measured up direction onto world z, turning as little as possible.
  return Eigen::Quaterniond::FromTwoVectors(acc.normalized(), Eigen::Vector3d::UnitZ());
}

double heading_of(const Eigen::Quaterniond& q, const Eigen::Vector3d& direction_sensor) {
  const Eigen::Vector3d w = q * direction_sensor;
  return std::atan2(w.y(), w.x());
}

}  // namespace spinpdr::pdr
