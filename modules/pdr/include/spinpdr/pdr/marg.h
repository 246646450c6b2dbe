#pragma once
#include <Eigen/Geometry>
#include <optional>
#include <string>

#include "spinpdr/config/ini.h"
#include "spinpdr/pdr/heading.h"

namespace spinpdr::pdr {

/// Both MARG filters follow their published definitions: they run on the sensor's own axes
/// and their quaternion q rotates sensor vectors into an earth frame with x along the
/// horizontal magnetic field (magnetic north), z up (so y points west: north-west-up).

/// A quaternion from the first accelerometer and magnetometer samples (sensor axes): z along
/// the measured specific force, x along the field's part perpendicular to it. Identity when
/// either vector is zero or they are parallel.
Eigen::Quaterniond marg_levelled_attitude(const Eigen::Vector3d& acc, const Eigen::Vector3d& mag);

/// The ENU heading (CCW from east, [rad]) of a sensor-frame direction under a MARG quaternion,
/// with the magnetic declination (east of north positive) applied.
double marg_heading_rad(const Eigen::Quaterniond& q, const Eigen::Vector3d& direction_sensor,
                        double declination_rad);

/// How a MARG filter starts: levelled (marg_levelled_attitude of the first samples) or from
/// the identity.
enum class MargStart { levelled, identity };
const std::string& to_string(MargStart start);  ///< "levelled" | "identity"

struct MadgwickParams {
  double beta = 0.005;  ///< gradient-descent gain [rad/s] (the paper's value)
  MargStart initial = MargStart::levelled;
  static MadgwickParams load(const config::Ini& ini);  ///< [madgwick]
};

struct MahonyParams {
  double kp = 0.03;  ///< proportional gain [rad/s] (the paper's value)
  double ki = 0.0;   ///< integral gain [rad/s^2]
  MargStart initial = MargStart::levelled;
  static MahonyParams load(const config::Ini& ini);  ///< [mahony]
};

/// One step of Madgwick's MARG filter (2010 report, eqs. 25-34, in double precision with an
/// exact square root): gradient of the gravity and field objectives, normalised, subtracted
/// from the gyro's quaternion rate with gain beta. Without a magnetometer (mag zero) the
/// gravity objective alone is used, as the report's IMU variant.
Eigen::Quaterniond madgwick_step(const Eigen::Quaterniond& q, const Eigen::Vector3d& gyr_radps,
                                 const Eigen::Vector3d& acc, const Eigen::Vector3d& mag,
                                 double beta, double dt_s);

/// One step of Mahony's explicit complementary filter (2008) as in its MARG form: error =
/// a x v_est + m x w_est (field reference rebuilt from the estimate), gyro corrected by
/// kp e + ki (integral of e); `integral` carries the integral term between steps.
Eigen::Quaterniond mahony_step(const Eigen::Quaterniond& q, const Eigen::Vector3d& gyr_radps,
                               const Eigen::Vector3d& acc, const Eigen::Vector3d& mag, double kp,
                               double ki, double dt_s, Eigen::Vector3d& integral);

/// `madgwick` / `mahony` as heading estimators: the filter on the sensor axes (mapped back
/// from the body sample), heading of the body's forward axis.
class MargHeading : public HeadingEstimator {
 public:
  enum class Kind { kMadgwick, kMahony };
  MargHeading(Kind kind, double gain1, double gain2, bool levelled,
              const Eigen::Matrix3d& body_from_sensor, double declination_rad);
  void reset() override { state_ = State{}; }
  void update(const BodySample& s) override;
  std::optional<double> heading_rad() const override;
  /// The filter's own quaternion (sensor to magnetic north-west-up), as published.
  std::optional<Eigen::Quaterniond> attitude() const override;

 private:
  struct State {
    bool initialised = false;
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    Eigen::Vector3d integral = Eigen::Vector3d::Zero();
    double last_t_s = 0.0;
  };
  Kind kind_;
  double gain1_, gain2_;
  bool levelled_;
  Eigen::Matrix3d sensor_from_body_;
  Eigen::Vector3d forward_sensor_;  ///< the body's forward axis in sensor axes
  double declination_rad_;
  State state_;
};

}  // namespace spinpdr::pdr
