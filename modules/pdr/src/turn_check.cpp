#include "spinpdr/pdr/turn_check.h"

#include "spinpdr/core/angles.h"
#include "spinpdr/pdr/spincal3d.h"

namespace spinpdr::pdr {

void SlidingExtremes::push(double value) {
  while (!max_.empty() && max_.back().second <= value) max_.pop_back();
  while (!min_.empty() && min_.back().second >= value) min_.pop_back();
  max_.emplace_back(pushed_, value);
  min_.emplace_back(pushed_, value);
  ++pushed_;
}

void SlidingExtremes::drop_before(std::uint64_t first) {
  while (!max_.empty() && max_.front().first < first) max_.pop_front();
  while (!min_.empty() && min_.front().first < first) min_.pop_front();
}

TurnConsistency::TurnConsistency(double window_s, double smoothing_s)
    : window_s_(window_s), smoothing_s_(smoothing_s) {}

double TurnConsistency::update(double t_s, double magnetic_rad, double gyro_rad) {
  State& st = state_;
  const double raw = core::wrap_pi(magnetic_rad - gyro_rad);
  if (!st.started) {
    st.started = true;
    st.smoothed_rad = st.unwrapped_rad = raw;
  } else {
    // Between two samples the offset moves by far less than half a turn: its shortest step.
    st.unwrapped_rad += core::wrap_pi(raw - st.last_raw_rad);
    const double dt = t_s - st.last_t_s;
    st.smoothed_rad += lowpass_weight(dt, smoothing_s_) * (st.unwrapped_rad - st.smoothed_rad);
  }
  st.last_t_s = t_s;
  st.last_raw_rad = raw;
  st.offset.push(st.smoothed_rad);
  st.times_s.push_back(t_s);
  while (st.times_s.front() < t_s - window_s_) st.times_s.pop_front();
  st.offset.keep_last(st.times_s.size());
  return st.offset.max() - st.offset.min();
}

}  // namespace spinpdr::pdr
