#include "spinpdr/io/imu_reader.h"

#include <mrpt/core/Clock.h>
#include <mrpt/obs/CObservation.h>
#include <mrpt/obs/CObservationIMU.h>

#include "imu_fields.h"

namespace spinpdr::io {
namespace {

bool has3(const mrpt::obs::CObservationIMU& imu, int first) {
  const auto i = static_cast<std::size_t>(first);
  return detail::field_present(imu, i) && detail::field_present(imu, i + 1) &&
         detail::field_present(imu, i + 2);
}

Eigen::Vector3d get3(const mrpt::obs::CObservationIMU& imu, int first) {
  const auto& m = imu.rawMeasurements;
  return {m[first], m[first + 1], m[first + 2]};
}

std::string label_of(const mrpt::serialization::CSerializable& obj) {
  if (const auto* o = dynamic_cast<const mrpt::obs::CObservation*>(&obj)) return o->sensorLabel;
  return {};
}

}  // namespace

ImuReader::ImuReader(const std::string& path, ImuReaderOptions options)
    : reader_(path), label_(std::move(options.sensor_label)), label_fixed_(!label_.empty()) {}

bool ImuReader::next(core::ImuSample& out) {
  using mrpt::obs::CObservationIMU;
  static_assert(
      mrpt::obs::IMU_WY == mrpt::obs::IMU_WZ + 1 && mrpt::obs::IMU_WX == mrpt::obs::IMU_WZ + 2,
      "MRPT stores gyro rates as yaw, pitch, roll (z, y, x)");
  while (auto obj = reader_.next()) {
    if (obj->GetRuntimeClass() != CLASS_ID(CObservationIMU)) {
      ++skipped_[{class_name(*obj), label_of(*obj)}];
      continue;
    }
    const auto& imu = static_cast<const CObservationIMU&>(*obj);
    if (!label_fixed_) {
      label_ = imu.sensorLabel;
      label_fixed_ = true;
    } else if (imu.sensorLabel != label_) {
      ++skipped_[{"CObservationIMU", imu.sensorLabel}];
      continue;
    }
    out.t_s = mrpt::Clock::toDouble(imu.timestamp);
    out.has_acc = has3(imu, mrpt::obs::IMU_X_ACC);
    out.acc_mps2 = out.has_acc ? get3(imu, mrpt::obs::IMU_X_ACC) : Eigen::Vector3d::Zero();
    out.has_gyr = has3(imu, mrpt::obs::IMU_WZ);
    if (out.has_gyr) {
      const auto& m = imu.rawMeasurements;
      out.gyr_radps = {m[mrpt::obs::IMU_WX], m[mrpt::obs::IMU_WY], m[mrpt::obs::IMU_WZ]};
    } else {
      out.gyr_radps.setZero();
    }
    out.has_mag = has3(imu, mrpt::obs::IMU_MAG_X);
    out.mag_uT = out.has_mag
                     ? Eigen::Vector3d(get3(imu, mrpt::obs::IMU_MAG_X) * core::kMicroteslaPerGauss)
                     : Eigen::Vector3d::Zero();
    ++samples_;
    return true;
  }
  return false;
}

std::string ImuReader::no_imu_message() const {
  return reader_.path() + ": " + no_imu_problem();
}

std::string ImuReader::no_imu_problem() const {
  std::string what;
  for (const auto& [key, count] : skipped_) {
    if (!what.empty()) what += ", ";
    what += std::to_string(count) + " " + key.first;
    if (!key.second.empty()) what += " '" + key.second + "'";
  }
  if (what.empty()) what = "nothing readable";
  return "no IMU observations" +
         (label_fixed_ && !label_.empty() ? " labelled '" + label_ + "'" : std::string()) +
         " (the file has " + what + ")";
}

}  // namespace spinpdr::io
