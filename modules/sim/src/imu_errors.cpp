#include "spinpdr/sim/imu_errors.h"

#include <cmath>
#include <stdexcept>

#include "spinpdr/core/angles.h"
#include "spinpdr/core/units.h"

namespace spinpdr::sim {

NoiseParams noise_profile(const std::string& name) {
  NoiseParams p;
  p.profile = name;
  if (name == "none") return p;
  if (name == "ellipse_n") {
    // Table 1 of the paper: accelerometer 5 mg, gyroscope 7 deg/h, magnetometer 3 mGauss,
    // read as per-sample white noise. The gyro also gets a constant bias of the same 7 deg/h
    // (a datasheet "7 deg/h" is an in-run bias figure): gyro-only heading then drifts by the
    // order this class of sensor shows, about 0.1 deg per minute.
    p.acc_noise_mps2 = 0.005 * core::kStandardGravity_mps2;
    p.gyro_noise_degps = 7.0 / 3600.0;
    p.gyro_bias_sd_degps = 7.0 / 3600.0;
    p.mag_noise_uT = 0.3;
    return p;
  }
  if (name == "phone_mems") {
    // Consumer-grade MEMS as in a smartphone: noise of a few mg and 0.1 deg/s per sample at
    // 100 Hz, a turn-on gyro bias around 0.5 deg/s that wanders, accelerometer bias of tens
    // of mg, magnetometer noise near 0.6 uT.
    p.acc_noise_mps2 = 0.03;
    p.acc_bias_sd_mps2 = 0.05;
    p.gyro_noise_degps = 0.1;
    p.gyro_bias_sd_degps = 0.5;
    p.gyro_bias_walk_degps_per_sqrt_s = 0.005;
    p.mag_noise_uT = 0.6;
    return p;
  }
  throw std::invalid_argument("unknown noise profile '" + name + "'");
}

ImuErrorModel::ImuErrorModel(const NoiseParams& noise, const MagnetometerParams& mag,
                             double sample_dt_s, Rng rng)
    : noise_(noise), mag_(mag), dt_s_(sample_dt_s), rng_(rng) {
  // Both biases are drawn first and always, so that overriding one does not shift the other.
  const Eigen::Vector3d acc_draw = noise3(noise.acc_bias_sd_mps2);
  const Eigen::Vector3d gyro_draw = noise3(noise.gyro_bias_sd_degps * core::kDegToRad);
  acc_bias_mps2_ = noise.acc_bias_given ? noise.acc_bias_mps2 : acc_draw;
  gyro_bias0_radps_ =
      noise.gyro_bias_given ? Eigen::Vector3d(noise.gyro_bias_degps * core::kDegToRad) : gyro_draw;
  gyro_bias_radps_ = gyro_bias0_radps_;
}

Eigen::Vector3d ImuErrorModel::noise3(double sd) {
  const double a = rng_.normal(), b = rng_.normal(), c = rng_.normal();
  if (sd == 0.0) return Eigen::Vector3d::Zero();  // not -0.0 in the meta file
  return sd * Eigen::Vector3d(a, b, c);
}

core::ImuSample ImuErrorModel::measure(double stamp_s, const SensorState& state,
                                       const Eigen::Vector3d& field_world_uT) {
  core::ImuSample s;
  s.t_s = stamp_s;
  s.has_acc = s.has_gyr = s.has_mag = true;
  s.acc_mps2 = state.specific_force_mps2 + acc_bias_mps2_ + noise3(noise_.acc_noise_mps2);
  s.gyr_radps = state.angular_rate_radps + gyro_bias_radps_ +
                noise3(noise_.gyro_noise_degps * core::kDegToRad);
  const Eigen::Vector3d field_sensor = state.sensor_to_world.transpose() * field_world_uT;
  s.mag_uT = mag_.soft_iron * field_sensor + mag_.hard_iron_uT + noise3(noise_.mag_noise_uT);
  gyro_bias_radps_ +=
      noise3(noise_.gyro_bias_walk_degps_per_sqrt_s * core::kDegToRad * std::sqrt(dt_s_));
  return s;
}

}  // namespace spinpdr::sim
