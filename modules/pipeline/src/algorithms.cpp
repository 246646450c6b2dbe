#include "spinpdr/pipeline/algorithms.h"

#include <cmath>
#include <stdexcept>

namespace spinpdr::pipeline {

BuiltEstimator make_estimator(const std::string& name, const RunConfig& cfg,
                              const SpinCalibration& spin) {
  const double declination_rad = cfg.sensor.declination_deg * M_PI / 180.0;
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
  } else {
    throw std::logic_error("make_estimator: unknown algorithm " + name);
  }
  return b;
}

}  // namespace spinpdr::pipeline
