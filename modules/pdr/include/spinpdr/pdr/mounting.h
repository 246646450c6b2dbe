#pragma once
#include <Eigen/Core>
#include <string>

#include "spinpdr/config/ini.h"
#include "spinpdr/core/imu_sample.h"

namespace spinpdr::pdr {

/// How the sensor sits on the body: which signed sensor axes point up and forward. The body
/// frame is x forward, y left, z up (right-handed).
struct SensorParams {
  std::string up_axis = "+x";       ///< +x, -x, +y, -y, +z or -z (the paper's chest mount: +x)
  std::string forward_axis = "+z";  ///< a signed axis perpendicular to up_axis
  double declination_deg = 0.0;     ///< magnetic declination, east of north positive [deg]

  /// Loads [sensor]; throws config::ConfigError for unknown keys, bad axes or a pair that is
  /// not perpendicular.
  static SensorParams load(const config::Ini& ini);
};

/// Parses "+x" .. "-z" into a unit vector; throws std::invalid_argument otherwise.
Eigen::Vector3d parse_axis(const std::string& axis);

/// The rotation taking sensor-frame vectors into the body frame (x forward, y left, z up).
/// Throws std::invalid_argument when the axes are not perpendicular.
Eigen::Matrix3d body_from_sensor(const std::string& up_axis, const std::string& forward_axis);

/// One IMU sample in the body frame.
struct BodySample {
  double t_s = 0.0;
  Eigen::Vector3d acc_mps2 = Eigen::Vector3d::Zero();
  Eigen::Vector3d gyr_radps = Eigen::Vector3d::Zero();
  Eigen::Vector3d mag_uT = Eigen::Vector3d::Zero();
  bool has_acc = false, has_gyr = false, has_mag = false;
};

BodySample to_body(const core::ImuSample& s, const Eigen::Matrix3d& body_from_sensor);

}  // namespace spinpdr::pdr
