#pragma once
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "spinpdr/config/ini.h"
#include "spinpdr/pdr/heading.h"

namespace spinpdr::pipeline {

/// The spin must start within this long after the first sample: the first pass keeps this
/// much of the yaw rate and horizontal field (about 12 MB at 100 Hz), never the whole file.
constexpr double kSpinSearch_s = 300.0;

/// What the first pass collects: body-frame yaw rate and horizontal field (forward, left).
struct SpinData {
  std::vector<double> t_s;
  std::vector<double> yaw_rate_radps;
  std::vector<Eigen::Vector2d> mag_uT;
};

struct SpinCalibration {
  double start_s = 0.0, end_s = 0.0;  ///< spin window, seconds from the first sample
  double turns = 0.0;
  bool fitted = false;                    ///< false: spin found (or given) but the fit failed
  pdr::HorizontalCalibration horizontal;  ///< h = M (raw - centre), in uT
  nlohmann::ordered_json report;          ///< metrics.json "calibration"
  std::string error;                      ///< why spincal cannot run; empty when fitted
};

/// Finds the spin (or takes [spin_calibration] start_s/end_s) and fits the ellipse to the
/// horizontal field inside it. Never throws for bad data: the error says what went wrong.
/// Throws config::ConfigError for a bad [spin_calibration] section.
SpinCalibration calibrate_spin(const SpinData& data, double t0_s, const config::Ini& ini);

}  // namespace spinpdr::pipeline
