#pragma once
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

namespace spinpdr::pipeline {

/// Runs a producer on a thread of its own and hands its values over in the order it made
/// them, a batch at a time, at most a few batches ahead (bounded memory). What the consumer
/// sees does not depend on the timing: the same values in the same order as from calling the
/// producer in place, then, if it threw, its exception (rethrown once every value it emitted
/// before has been taken).
template <typename T>
class Prefetch {
 public:
  /// Gives the producer one value; false when the consumer is gone (the producer should stop).
  using Emit = std::function<bool(T&&)>;

  explicit Prefetch(std::function<void(const Emit&)> produce, std::size_t batch = 1024,
                    std::size_t max_batches_ahead = 8)
      : batch_(batch),
        max_ahead_(max_batches_ahead),
        thread_([this, produce = std::move(produce)] { run(produce); }) {}
  /// Stops the producer (at its next value) and waits for it.
  ~Prefetch() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    changed_.notify_all();
    thread_.join();
  }
  Prefetch(const Prefetch&) = delete;
  Prefetch& operator=(const Prefetch&) = delete;

  /// The next batch into `out` (its contents replaced); false once the producer is done.
  bool next_batch(std::vector<T>& out) {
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
  /// The next value; false once the producer is done.
  bool next(T& out) {
    if (taken_ == current_.size()) {
      taken_ = 0;
      if (!next_batch(current_)) {
        current_.clear();
        return false;
      }
    }
    out = std::move(current_[taken_++]);
    return true;
  }

 private:
  // Hands a full (or the last) batch over; false when the consumer is gone.
  bool hand_over(std::vector<T>& batch, bool last) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait(lock, [&] { return stop_ || ready_.size() < max_ahead_; });
    if (stop_) return false;
    if (!batch.empty()) ready_.push_back(std::move(batch));
    done_ = last;
    lock.unlock();
    changed_.notify_all();
    batch.clear();
    batch.reserve(batch_);
    return true;
  }
  void run(const std::function<void(const Emit&)>& produce) {
    std::vector<T> batch;
    batch.reserve(batch_);
    try {
      produce([&](T&& v) {
        batch.push_back(std::move(v));
        return batch.size() < batch_ || hand_over(batch, false);
      });
      hand_over(batch, true);
    } catch (...) {
      // The values emitted before the exception first, then the exception.
      if (!hand_over(batch, false)) return;
      std::lock_guard<std::mutex> lock(mutex_);
      error_ = std::current_exception();
      done_ = true;
      changed_.notify_all();
    }
  }

  std::size_t batch_, max_ahead_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::vector<T>> ready_;  ///< guarded by mutex_
  bool done_ = false, stop_ = false;  ///< guarded by mutex_
  std::exception_ptr error_;          ///< guarded by mutex_
  std::vector<T> current_;            ///< the consumer's batch
  std::size_t taken_ = 0;             ///< values of current_ handed out
  std::thread thread_;                ///< last: starts once the rest is built
};

}  // namespace spinpdr::pipeline
