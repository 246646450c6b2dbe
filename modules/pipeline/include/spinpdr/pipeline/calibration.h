#pragma once
#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "spinpdr/magcal/spin_detection.h"
#include "spinpdr/pdr/gravity_axis.h"
#include "spinpdr/pdr/heading.h"
#include "spinpdr/pdr/spincal3d.h"
#include "spinpdr/pdr/walk_start.h"

namespace spinpdr::pipeline {

/// The spin must start within this long after the first sample: the first pass keeps this
/// much of the yaw rate and horizontal field (about 12 MB at 100 Hz), never the whole file.
constexpr double kSpinSearch_s = 300.0;

/// The axes check of a run's first pass, which reads kSpinSearch_s of the recording: `spinpdr
/// info` checks with it too, so that both judge the same stretch.
inline pdr::GravityAxisParams first_pass_gravity_params() {
  pdr::GravityAxisParams p;
  p.span_s = kSpinSearch_s;
  return p;
}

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
  std::string warning;                    ///< fitted, but poorly: what a user should know
};

/// Finds the spin (or takes [spin_calibration] start_s/end_s) and fits the ellipse to the
/// horizontal field inside it. Never throws for bad data: the error says what went wrong.
SpinCalibration calibrate_spin(const SpinData& data, double t0_s,
                               const magcal::SpinDetectionParams& params);

/// What the first pass keeps for the 3-D calibration (body frame, samples with gyroscope,
/// accelerometer and magnetometer, within kSpinSearch_s; about 2.4 MB at 100 Hz).
struct MotionData {
  std::vector<double> t_s;
  std::vector<Eigen::Vector3d> gyr_radps, acc_mps2, mag_uT;
};

/// The 3-D ellipsoid calibration for spincal3d and fused, and its reference field.
struct FieldCalibration3d {
  bool fitted = false;
  /// Which samples were fitted: "spin_override" ([spin_calibration] start_s/end_s), "motion"
  /// (the calibration motion), "spin_2d" (a flat spin: its ellipse, the up axis left as
  /// measured), "before_walk" (the samples before walking), "factory" (no fit: the sensor's
  /// own calibration, [spincal3d] fallback = factory or auto), "rejected_fit" (fallback =
  /// auto: the fit that failed its residual test, steadier than the sensor's own).
  std::string source;
  double start_s = 0.0, end_s = 0.0;  ///< the fitted samples, seconds from the first sample
  std::optional<double> jump_s;       ///< the last re-calibration jump before start_s
  pdr::FieldCalibration calibration;
  std::optional<pdr::FieldReference> reference;  ///< nullopt: no quasi-static sample for the dip
  nlohmann::ordered_json report;                 ///< metrics.json "calibration_3d"
  std::string error;                             ///< why spincal3d cannot run; empty when fitted
  /// With [spincal3d] fallback = auto after a failed fit: what was used instead, and why.
  std::string warning;
};

/// The calibration window ("calibration motion" detection) and walk start, before the fit.
struct WalkWindows {
  std::optional<std::pair<double, double>> motion_s;  ///< from the first sample
  double walk_start_s = 0.0;                          ///< absolute (UNIX) time
  /// The end of the spin or of the calibration motion, whichever is later; the first sample's
  /// time without either. Absolute (UNIX) time.
  double calibration_end_s = 0.0;
  std::string walk_start_source;  ///< "walking_bout" | "calibration_end" | "first_sample"
};

/// Chooses the samples as [spincal3d] window says (see Spincal3dParams), skips past the last
/// re-calibration jump, fits the ellipsoid and takes the reference norm (the sphere's radius)
/// and dip (median over quasi-static samples from the fit's start to 10 s into the walk).
/// Never throws for bad data.
FieldCalibration3d calibrate_field_3d(const MotionData& data, const SpinCalibration& spin,
                                      const WalkWindows& windows, double t0_s,
                                      const pdr::Spincal3dParams& params);

/// The calibration motion in `data` (see [spincal3d] motion_*), and where walking starts: the
/// first walking bout (see [walk_start]) after the spin or calibration motion, else the end of
/// that, else the first sample. `step_times_s` absolute, from the step detector.
WalkWindows find_walk_windows(const MotionData& data, const SpinCalibration& spin,
                              const std::vector<double>& step_times_s, double t0_s,
                              const pdr::Spincal3dParams& spincal3d,
                              const pdr::WalkStartParams& walk_start);

/// Everything the first pass hands to the second.
struct Calibrations {
  SpinCalibration spin;
  FieldCalibration3d field;
  WalkWindows walk;
};

}  // namespace spinpdr::pipeline
