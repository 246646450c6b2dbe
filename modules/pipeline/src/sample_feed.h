#pragma once
// Internal to spinpdr_pipeline: the second pass's reading on a thread of its own.
#include <string>
#include <vector>

#include "spinpdr/pdr/mounting.h"
#include "spinpdr/pipeline/prefetch.h"

namespace spinpdr::pipeline {

/// Reads a rawlog's IMU samples on a thread of its own (Prefetch), screens them
/// (SampleChecks) and turns them into the body frame: decoding the rawlog overlaps the PDR
/// work, and the samples, so every output, are exactly those of a plain loop over
/// ImuReader::next.
class SampleFeed {
 public:
  SampleFeed(const std::string& rawlog, const std::string& sensor_label,
             const Eigen::Matrix3d& body_from_sensor);
  /// The next batch of accepted samples (replacing `out`); false once the file is over.
  bool next_batch(std::vector<pdr::BodySample>& out) { return samples_.next_batch(out); }
  /// After next_batch() returned false: SampleChecks' warnings, then the reader's damage.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  std::vector<std::string> warnings_;  ///< written by the reading thread before it ends
  Prefetch<pdr::BodySample> samples_;  ///< last: its thread starts once the rest is built
};

}  // namespace spinpdr::pipeline
