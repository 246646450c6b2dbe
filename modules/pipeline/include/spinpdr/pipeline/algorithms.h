#pragma once
#include <memory>
#include <string>

#include "spinpdr/pdr/heading.h"
#include "spinpdr/pipeline/algorithm.h"
#include "spinpdr/pipeline/calibration.h"
#include "spinpdr/pipeline/run_config.h"

namespace spinpdr::pipeline {

/// An estimator ready to run, or the reason this algorithm cannot run on this recording.
struct BuiltEstimator {
  std::unique_ptr<pdr::HeadingEstimator> estimator;
  std::string error;
};

/// Builds the algorithm from the run's configuration and the first pass's calibrations.
BuiltEstimator make_estimator(Algorithm algorithm, const RunConfig& config,
                              const Calibrations& calibrations);

}  // namespace spinpdr::pipeline
