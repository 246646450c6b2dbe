#pragma once
#include <Eigen/Core>

#include <string>

#include "spinpdr/core/imu_sample.h"
#include "spinpdr/sim/magnetic.h"
#include "spinpdr/sim/random.h"
#include "spinpdr/sim/walker.h"

namespace spinpdr::sim {

/// Sensor errors ([noise] of a scenario). White noise is the standard deviation of one sample.
/// A bias is the explicit vector when given, else drawn per axis with the stated deviation.
struct NoiseParams {
  std::string profile = "ellipse_n";
  double acc_noise_mps2 = 0.0;
  double acc_bias_sd_mps2 = 0.0;
  Eigen::Vector3d acc_bias_mps2 = Eigen::Vector3d::Zero();
  bool acc_bias_given = false;
  double gyro_noise_degps = 0.0;
  double gyro_bias_sd_degps = 0.0;
  Eigen::Vector3d gyro_bias_degps = Eigen::Vector3d::Zero();
  bool gyro_bias_given = false;
  double gyro_bias_walk_degps_per_sqrt_s = 0.0;  ///< bias random walk
  double mag_noise_uT = 0.0;
};

/// The named profiles: "ellipse_n" (the paper's SBG Ellipse-N, Table 1), "phone_mems"
/// (consumer MEMS), "none" (ideal sensors). Throws std::invalid_argument for another name.
NoiseParams noise_profile(const std::string& name);

/// Magnetometer distortion of the sensor: m = S (R^T B) + h, in sensor axes ([magnetic]).
struct MagnetometerParams {
  Eigen::Vector3d hard_iron_uT = Eigen::Vector3d::Zero();
  Eigen::Matrix3d soft_iron = Eigen::Matrix3d::Identity();
};

/// Turns what the sensor experiences into what it reports, with biases (constant plus a random
/// walk for the gyro), white noise and the magnetometer's hard and soft iron. Stateful: call
/// measure() once per sample, in time order.
class ImuErrorModel {
 public:
  ImuErrorModel(const NoiseParams& noise, const MagnetometerParams& mag, double sample_dt_s,
                Rng rng);

  /// The sample reported for `state` in `field_world_uT`, stamped `stamp_s`.
  core::ImuSample measure(double stamp_s, const SensorState& state,
                          const Eigen::Vector3d& field_world_uT);

  const Eigen::Vector3d& initial_gyro_bias_radps() const { return gyro_bias0_radps_; }
  const Eigen::Vector3d& acc_bias_mps2() const { return acc_bias_mps2_; }

 private:
  Eigen::Vector3d noise3(double sd);

  NoiseParams noise_;
  MagnetometerParams mag_;
  double dt_s_;
  Rng rng_;
  Eigen::Vector3d acc_bias_mps2_, gyro_bias0_radps_, gyro_bias_radps_;
};

}  // namespace spinpdr::sim
