#include "spinpdr/pipeline/algorithms.h"

#include <cmath>
#include <stdexcept>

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

BuiltEstimator make_estimator(const std::string& name, const RunConfig& cfg,
                              const Calibrations& calibrations) {
  const SpinCalibration& spin = calibrations.spin;
  const FieldCalibration3d& field = calibrations.field;
  const double declination_rad = cfg.sensor.declination_deg * core::kDegToRad;
  const Eigen::Matrix3d r = pdr::body_from_sensor(cfg.sensor.up_axis, cfg.sensor.forward_axis);
  BuiltEstimator b;
  if (name == "spincal") {
    if (!spin.fitted) {
      b.error = spin.error;
      return b;
    }
    b.estimator = std::make_unique<pdr::MagneticHeading>(spin.horizontal, declination_rad);
  } else if (name == "magnetic") {
    b.estimator =
        std::make_unique<pdr::MagneticHeading>(pdr::HorizontalCalibration{}, declination_rad);
  } else if (name == "rotvec") {
    b.estimator = std::make_unique<pdr::RotationVectorHeading>();
  } else if (name == "heuristic") {
    b.estimator = std::make_unique<pdr::HeuristicHeading>(pdr::HeuristicParams::load(cfg.ini));
  } else if (name == "madgwick") {
    const auto p = pdr::MadgwickParams::load(cfg.ini);
    b.estimator = std::make_unique<pdr::MargHeading>(pdr::MargHeading::Kind::kMadgwick, p.beta, 0.0,
                                                     p.initial == "levelled", r, declination_rad);
  } else if (name == "mahony") {
    const auto p = pdr::MahonyParams::load(cfg.ini);
    b.estimator = std::make_unique<pdr::MargHeading>(pdr::MargHeading::Kind::kMahony, p.kp, p.ki,
                                                     p.initial == "levelled", r, declination_rad);
  } else if (name == "spincal3d") {
    const auto p = pdr::Spincal3dParams::load(cfg.ini);
    if (!field.fitted) {
      b.error = field.error;
      return b;
    }
    b.estimator =
        std::make_unique<pdr::TiltCompensatedHeading>(p, field.calibration, declination_rad);
  } else if (name == "fused" || name == "smoothed" || name == "gridded") {
    if (!field.fitted || !field.reference) {
      b.error = field.fitted ? "no quasi-static sample for the field's reference dip" : field.error;
      return b;
    }
    const auto p = pdr::FusedParams::load(cfg.ini);
    if (name == "fused")
      b.estimator = std::make_unique<pdr::FusedHeading>(p, field.calibration, *field.reference,
                                                        declination_rad);
    else
      b.estimator = std::make_unique<pdr::SmoothedHeading>(
          pdr::SmoothedParams::load(cfg.ini), p, field.calibration, *field.reference,
          declination_rad, calibrations.walk.walk_start_s,
          name == "gridded" ? std::optional(pdr::GridParams::load(cfg.ini)) : std::nullopt);
  } else if (name == "truth") {
    if (cfg.input.ground_truth.empty()) {
      b.error = "needs a ground-truth track ([input] ground_truth or <rawlog>_gt.txt)";
      return b;
    }
    b.estimator = std::make_unique<TruthHeading>(io::read_track(cfg.input.ground_truth));
  } else {
    throw std::logic_error("make_estimator: unknown algorithm " + name);
  }
  return b;
}

}  // namespace spinpdr::pipeline
