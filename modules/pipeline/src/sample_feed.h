#pragma once
// Internal to spinpdr_pipeline: the second pass's reading on a thread of its own.
#include <condition_variable>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "spinpdr/pdr/mounting.h"

namespace spinpdr::pipeline {

/// Reads a rawlog's IMU samples on its own thread, screens them (SampleChecks) and turns them
/// into the body frame, and hands them over in file order, in batches. Decoding the rawlog
/// then overlaps the PDR work: the samples, and so every output, are exactly those of a
/// plain loop over ImuReader::next. Memory stays bounded (a few batches ahead).
class SampleFeed {
 public:
  SampleFeed(std::string rawlog, std::string sensor_label, const Eigen::Matrix3d& body_from_sensor);
  /// Stops the reading thread and waits for it.
  ~SampleFeed();
  SampleFeed(const SampleFeed&) = delete;
  SampleFeed& operator=(const SampleFeed&) = delete;

  /// The next batch of accepted samples into `out` (replacing its contents); false once the
  /// file is over. Rethrows what the reading thread threw.
  bool next_batch(std::vector<pdr::BodySample>& out);
  /// After next_batch() returned false: SampleChecks' warnings, then the reader's damage.
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  static constexpr std::size_t kBatchSamples = 1024;
  static constexpr std::size_t kMaxBatchesAhead = 8;
  void read_all();

  std::string rawlog_, sensor_label_;
  Eigen::Matrix3d body_from_sensor_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::vector<pdr::BodySample>> ready_;  ///< guarded by mutex_
  bool done_ = false, stop_ = false;                ///< guarded by mutex_
  std::exception_ptr error_;                        ///< guarded by mutex_
  std::vector<std::string> warnings_;               ///< written before done_ is set
  std::thread thread_;
};

}  // namespace spinpdr::pipeline
