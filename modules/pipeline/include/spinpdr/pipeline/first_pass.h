#pragma once
#include <Eigen/Core>

#include <cstdint>
#include <optional>

#include "spinpdr/pdr/gravity_axis.h"
#include "spinpdr/pipeline/calibration.h"
#include "spinpdr/pipeline/run_config.h"

namespace spinpdr::pipeline {

/// Everything the first pass learns: the clock, the rate, the calibrations, the walk start.
struct FirstPass {
  double t0_s = 0.0;
  double rate_hz = 0.0;
  std::uint64_t samples = 0;
  Calibrations calibrations;
  std::optional<pdr::GravityAxis> gravity;  ///< where gravity lay on average, if known
};

/// The run's first pass over cfg.input.rawlog (at most kSpinSearch_s of it): the clock, the
/// rate, the calibrations and the walk start. Throws core::IoError for a file without IMU
/// samples.
FirstPass first_pass(const RunConfig& cfg, const Eigen::Matrix3d& body_from_sensor);

}  // namespace spinpdr::pipeline
