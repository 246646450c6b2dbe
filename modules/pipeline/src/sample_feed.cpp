#include "sample_feed.h"

#include "spinpdr/io/imu_reader.h"
#include "spinpdr/pipeline/sample_checks.h"

namespace spinpdr::pipeline {

SampleFeed::SampleFeed(std::string rawlog, std::string sensor_label,
                       const Eigen::Matrix3d& body_from_sensor)
    : rawlog_(std::move(rawlog)),
      sensor_label_(std::move(sensor_label)),
      body_from_sensor_(body_from_sensor),
      thread_([this] { read_all(); }) {}

SampleFeed::~SampleFeed() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  changed_.notify_all();
  thread_.join();
}

void SampleFeed::read_all() {
  try {
    io::ImuReader reader(rawlog_, {sensor_label_});
    SampleChecks checks(rawlog_);
    io::ImuSample s;
    std::vector<pdr::BodySample> batch;
    batch.reserve(kBatchSamples);
    bool more = true;
    while (more) {
      more = reader.next(s);
      if (more && checks.accept(s)) batch.push_back(pdr::to_body(s, body_from_sensor_));
      if (batch.size() < kBatchSamples && more) continue;
      if (!more) {
        warnings_ = checks.warnings();
        if (reader.damage()) warnings_.push_back(*reader.damage());
      }
      std::unique_lock<std::mutex> lock(mutex_);
      changed_.wait(lock, [&] { return stop_ || ready_.size() < kMaxBatchesAhead; });
      if (stop_) return;
      if (!batch.empty()) ready_.push_back(std::move(batch));
      done_ = !more;
      lock.unlock();
      changed_.notify_all();
      batch = {};
      batch.reserve(kBatchSamples);
    }
  } catch (...) {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      error_ = std::current_exception();
      done_ = true;
    }
    changed_.notify_all();
  }
}

bool SampleFeed::next_batch(std::vector<pdr::BodySample>& out) {
  std::unique_lock<std::mutex> lock(mutex_);
  changed_.wait(lock, [&] { return !ready_.empty() || done_; });
  if (ready_.empty()) {
    if (error_) std::rethrow_exception(error_);
    return false;
  }
  out = std::move(ready_.front());
  ready_.pop_front();
  lock.unlock();
  changed_.notify_all();
  return true;
}

}  // namespace spinpdr::pipeline
