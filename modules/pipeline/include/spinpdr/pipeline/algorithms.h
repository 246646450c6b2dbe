#pragma once
#include <memory>
#include <string>

#include "spinpdr/pdr/heading.h"
#include "spinpdr/pipeline/algorithm.h"
#include "spinpdr/pipeline/calibration.h"
#include "spinpdr/pipeline/run_config.h"

namespace spinpdr::pipeline {

/// An estimator ready to run (a streaming or a batch one), or the reason this algorithm
/// cannot run on this recording.
struct BuiltEstimator {
  std::unique_ptr<pdr::HeadingEstimator> estimator;
  std::unique_ptr<pdr::BatchHeadingEstimator> batch_estimator;
  std::string error;
  std::string warning;  ///< built, but on a fallback: what failed and what it uses instead
  /// The field calibration it uses (metrics.json "calibration"); empty: no magnetometer.
  std::string calibration;
  /// Whichever was built, or null.
  pdr::HeadingEstimator* get() const { return estimator ? estimator.get() : batch_estimator.get(); }
};

/// Builds the algorithm from the run's configuration and the first pass's calibrations.
BuiltEstimator make_estimator(Algorithm algorithm, const RunConfig& config,
                              const Calibrations& calibrations);

}  // namespace spinpdr::pipeline
