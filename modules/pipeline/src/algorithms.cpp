#include "spinpdr/pipeline/algorithms.h"

#include <cmath>

#include "spinpdr/core/angles.h"
#include "spinpdr/io/text_files.h"
#include "spinpdr/pdr/fused.h"
#include "spinpdr/pdr/gyro_heading.h"
#include "spinpdr/pdr/heuristic.h"
#include "spinpdr/pdr/live.h"
#include "spinpdr/pdr/marg.h"
#include "spinpdr/pdr/smoothed.h"
#include "spinpdr/pdr/spincal3d.h"
#include "spinpdr/pipeline/truth_heading.h"

namespace spinpdr::pipeline {

namespace {

// The calibrated field's estimators, or why the calibration cannot give them.
BuiltEstimator field_estimator(Algorithm a, const RunConfig& cfg, const Calibrations& c,
                               double declination_rad) {
  const FieldCalibration3d& field = c.field;
  BuiltEstimator b;
  b.calibration = field.source;
  if (a == Algorithm::spincal3d) {
    if (!field.fitted)
      b.error = field.error;
    else
      b.estimator = std::make_unique<pdr::TiltCompensatedHeading>(cfg.spincal3d, field.calibration,
                                                                  declination_rad);
    return b;
  }
  if (!field.fitted || !field.reference) {
    b.error = field.fitted ? "no quasi-static sample for the field's reference dip" : field.error;
    return b;
  }
  if (a == Algorithm::fused)
    b.estimator = std::make_unique<pdr::FusedHeading>(cfg.fused, field.calibration,
                                                      *field.reference, declination_rad);
  else if (a == Algorithm::live)
    b.estimator = std::make_unique<pdr::LiveHeading>(
        cfg.live, cfg.smoothed, cfg.fused, field.calibration, *field.reference, declination_rad,
        c.walk.walk_start_s, c.walk.calibration_end_s, cfg.gridded);
  else
    b.batch_estimator = std::make_unique<pdr::SmoothedHeading>(
        cfg.smoothed, cfg.fused, field.calibration, *field.reference, declination_rad,
        c.walk.walk_start_s, a == Algorithm::gridded ? std::optional(cfg.gridded) : std::nullopt);
  return b;
}

// spincal without its spin: the 2-D heading from the horizontal block of the 3-D calibration
// (its coupling to the vertical axis left out, as a spin cannot see it either), or from the
// field as the sensor gives it.
BuiltEstimator spin_fallback(const Calibrations& c, double declination_rad) {
  BuiltEstimator b;
  pdr::HorizontalCalibration h;
  const bool from_3d = c.field.fitted && c.field.source != "factory";
  if (from_3d) {
    h.matrix = c.field.calibration.soft_iron.topLeftCorner<2, 2>();
    h.centre_uT = c.field.calibration.centre_uT.head<2>();
  }
  b.estimator = std::make_unique<pdr::MagneticHeading>(h, declination_rad);
  b.calibration = from_3d
                      ? "fallback: horizontal part of the 3-D calibration (" + c.field.source + ")"
                      : "fallback: factory";
  b.warning = "spincal: " + c.spin.error + "; it uses " +
              (from_3d ? "the horizontal part of the 3-D calibration (" + c.field.source + ")"
                       : "the field as the sensor calibrated it") +
              " instead ([spin_calibration] fallback = none turns this off)";
  return b;
}

}  // namespace

BuiltEstimator make_estimator(Algorithm a, const RunConfig& cfg, const Calibrations& c) {
  const SpinCalibration& spin = c.spin;
  const double declination_rad = cfg.sensor.declination_deg * core::kDegToRad;
  const Eigen::Matrix3d r = pdr::body_from_sensor(cfg.sensor.up_axis, cfg.sensor.forward_axis);
  const bool levelled_madgwick = cfg.madgwick.initial == pdr::MargStart::levelled;
  const bool levelled_mahony = cfg.mahony.initial == pdr::MargStart::levelled;
  BuiltEstimator b;
  switch (a) {
    case Algorithm::spincal:
      if (spin.fitted) {
        b.estimator = std::make_unique<pdr::MagneticHeading>(spin.horizontal, declination_rad);
        b.calibration = "spin";
      } else if (cfg.spin_calibration.fallback) {
        return spin_fallback(c, declination_rad);
      } else {
        b.error = spin.error;
      }
      break;
    case Algorithm::magnetic:
      b.estimator =
          std::make_unique<pdr::MagneticHeading>(pdr::HorizontalCalibration{}, declination_rad);
      b.calibration = "none (the raw field)";
      break;
    case Algorithm::rotvec:
      b.estimator = std::make_unique<pdr::RotationVectorHeading>();
      break;
    case Algorithm::heuristic:
      b.estimator = std::make_unique<pdr::HeuristicHeading>(cfg.heuristic);
      break;
    case Algorithm::madgwick:
      b.estimator =
          std::make_unique<pdr::MargHeading>(pdr::MargHeading::Kind::kMadgwick, cfg.madgwick.beta,
                                             0.0, levelled_madgwick, r, declination_rad);
      b.calibration = "none (the raw field)";
      break;
    case Algorithm::mahony:
      b.estimator =
          std::make_unique<pdr::MargHeading>(pdr::MargHeading::Kind::kMahony, cfg.mahony.kp,
                                             cfg.mahony.ki, levelled_mahony, r, declination_rad);
      b.calibration = "none (the raw field)";
      break;
    case Algorithm::spincal3d:
    case Algorithm::fused:
    case Algorithm::smoothed:
    case Algorithm::gridded:
    case Algorithm::live:
      return field_estimator(a, cfg, c, declination_rad);
    case Algorithm::truth:
      if (cfg.input.ground_truth.empty())
        b.error = "needs a ground-truth track ([input] ground_truth or <rawlog>_gt.txt)";
      else
        b.estimator = std::make_unique<TruthHeading>(io::read_track(cfg.input.ground_truth));
      break;
  }
  return b;
}

}  // namespace spinpdr::pipeline
