#include "spinpdr/pipeline/algorithms.h"

#include <cmath>

#include "spinpdr/core/angles.h"
#include "spinpdr/io/text_files.h"
#include "spinpdr/pdr/fused.h"
#include "spinpdr/pdr/gyro_heading.h"
#include "spinpdr/pdr/heuristic.h"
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
  else
    b.batch_estimator = std::make_unique<pdr::SmoothedHeading>(
        cfg.smoothed, cfg.fused, field.calibration, *field.reference, declination_rad,
        c.walk.walk_start_s, a == Algorithm::gridded ? std::optional(cfg.gridded) : std::nullopt);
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
      if (!spin.fitted)
        b.error = spin.error;
      else
        b.estimator = std::make_unique<pdr::MagneticHeading>(spin.horizontal, declination_rad);
      break;
    case Algorithm::magnetic:
      b.estimator =
          std::make_unique<pdr::MagneticHeading>(pdr::HorizontalCalibration{}, declination_rad);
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
      break;
    case Algorithm::mahony:
      b.estimator =
          std::make_unique<pdr::MargHeading>(pdr::MargHeading::Kind::kMahony, cfg.mahony.kp,
                                             cfg.mahony.ki, levelled_mahony, r, declination_rad);
      break;
    case Algorithm::spincal3d:
    case Algorithm::fused:
    case Algorithm::smoothed:
    case Algorithm::gridded:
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
