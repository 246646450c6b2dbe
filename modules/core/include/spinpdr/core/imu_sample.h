#pragma once
#include <Eigen/Core>

namespace spinpdr::core {

/// One IMU reading in the sensor's own axes, as stored in the rawlog. A field whose `has_` flag
/// is false was not recorded and holds zeros.
struct ImuSample {
  double t_s = 0.0;  ///< time [s], UNIX epoch where the source has one
  Eigen::Vector3d acc_mps2 = Eigen::Vector3d::Zero();   ///< specific force [m/s^2]
  Eigen::Vector3d gyr_radps = Eigen::Vector3d::Zero();  ///< angular rate [rad/s]
  Eigen::Vector3d mag_uT = Eigen::Vector3d::Zero();     ///< magnetic field [uT]
  bool has_acc = false;
  bool has_gyr = false;
  bool has_mag = false;
};

/// MRPT stores the magnetometer in gauss (CObservationIMU docs); spinpdr works in microtesla.
constexpr double kMicroteslaPerGauss = 100.0;

}  // namespace spinpdr::core
