#pragma once
#include <memory>
#include <string>

#include "spinpdr/pdr/heading.h"
#include "spinpdr/pipeline/calibration.h"
#include "spinpdr/pipeline/run_config.h"

namespace spinpdr::pipeline {

/// An estimator ready to run, or the reason this algorithm cannot run on this recording.
struct BuiltEstimator {
  std::unique_ptr<pdr::HeadingEstimator> estimator;
  std::string error;
};

/// Builds the named algorithm (one of known_algorithms()) from the run's configuration and
/// the first pass's calibrations.
BuiltEstimator make_estimator(const std::string& name, const RunConfig& config,
                              const Calibrations& calibrations);

}  // namespace spinpdr::pipeline
