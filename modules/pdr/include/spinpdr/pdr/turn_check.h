#pragma once
#include <cstddef>
#include <cstdint>
#include <deque>
#include <utility>

namespace spinpdr::pdr {

/// The largest and the smallest of a sliding window of values (monotonic queues: O(1)
/// amortised a value). Values are numbered from 0 in the order pushed.
class SlidingExtremes {
 public:
  void push(double value);
  /// Forgets the values numbered below `first`.
  void drop_before(std::uint64_t first);
  /// Forgets all but the newest `n` values pushed (a window of the last n).
  void keep_last(std::size_t n) { drop_before(pushed_ > n ? pushed_ - n : 0); }
  /// Of the values pushed and not dropped; the window must not be empty.
  double max() const { return max_.front().second; }
  double min() const { return min_.front().second; }
  void clear() { *this = SlidingExtremes{}; }

 private:
  std::uint64_t pushed_ = 0;
  std::deque<std::pair<std::uint64_t, double>> max_, min_;  ///< (number, value)
};

/// The field's turn against the gyro's. In a steady field the magnetic heading turns exactly
/// as far as the gyro integrates, so their difference (the offset) stays put whatever the
/// person does; walking past steel turns the field while the gyro does not, even where the
/// field's norm and dip hardly change. The offset is low-passed (magnetometer noise, the sway
/// of the steps) and its range over a sliding window is the mismatch.
class TurnConsistency {
 public:
  /// window_s: the span over which the turns are compared [s]; smoothing_s: time constant of
  /// the offset's low-pass [s] (0: none).
  TurnConsistency(double window_s, double smoothing_s);
  /// Adds a magnetic heading and the gyro's integrated heading at the same time (any origin,
  /// wrapped or not: the offset is unwrapped here). Returns the mismatch: how far the smoothed
  /// offset ranged over the last window_s, this sample included [rad] (0 for the first).
  double update(double t_s, double magnetic_rad, double gyro_rad);

 private:
  struct State {
    bool started = false;
    double last_t_s = 0.0;
    double last_raw_rad = 0.0;   ///< the last offset, wrapped
    double unwrapped_rad = 0.0;  ///< the offset, unwrapped
    double smoothed_rad = 0.0;   ///< ... low-passed
    std::deque<double> times_s;  ///< of the smoothed offsets in `offset`
    SlidingExtremes offset;
  };
  double window_s_, smoothing_s_;
  State state_;
};

}  // namespace spinpdr::pdr
