#pragma once
#include <Eigen/Geometry>
#include <optional>

#include "spinpdr/pdr/heading.h"

namespace spinpdr::pdr {

/// `rotvec`: strapdown attitude by the paper's rotation-vector update (eqs. 1-3) with the
/// two-sample coning correction, levelled from the first accelerometer sample; heading of the
/// body's forward axis. Gyro only, so it drifts with the gyro bias; align_heading() puts it in
/// the magnetic methods' frame at the start of walking.
class RotationVectorHeading : public HeadingEstimator {
 public:
  void reset() override { state_ = State{}; }
  void update(const BodySample& s) override;
  std::optional<double> heading_rad() const override;
  std::optional<Eigen::Quaterniond> attitude() const override;
  void align_heading(double psi_rad) override;
  bool relative() const override { return true; }

 private:
  struct State {
    bool initialised = false;
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  ///< body to world (z up)
    Eigen::Vector3d previous_increment_rad = Eigen::Vector3d::Zero();
    double last_t_s = 0.0;
    double yaw_offset_rad = 0.0;
  };
  State state_;
};

}  // namespace spinpdr::pdr
