#pragma once
#include <Eigen/Geometry>

namespace spinpdr::pdr {

/// Attitude helpers. A quaternion q here rotates sensor-frame vectors into the world frame:
/// v_world = q * v_sensor * q^-1.

/// The rotation vector of the paper's eq. 1 ("single subsample + previous period subsample"):
/// Phi = da1 + 1/12 da0 x da1, from this and the previous angular increment [rad].
Eigen::Vector3d coning_rotation_vector(const Eigen::Vector3d& da0_rad,
                                       const Eigen::Vector3d& da1_rad);

/// The paper's eq. 2: the quaternion of a rotation vector (exact for any angle).
Eigen::Quaterniond quaternion_from_rotation_vector(const Eigen::Vector3d& phi_rad);

/// Levelled from a specific-force measurement at rest: the smallest rotation taking the
/// measured up direction onto world z (its yaw is arbitrary: callers align the heading).
/// Returns the identity for a zero vector.
Eigen::Quaterniond levelled_attitude(const Eigen::Vector3d& acc_sensor_mps2);

/// The heading (CCW from world x, [rad]) of a sensor-frame direction under attitude q: the
/// angle of its horizontal projection.
double heading_of(const Eigen::Quaterniond& q, const Eigen::Vector3d& direction_sensor);

}  // namespace spinpdr::pdr
