#include "spinpdr/pipeline/sample_checks.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace spinpdr::pipeline {

bool SampleChecks::accept(const core::ImuSample& s) {
  const std::uint64_t index = index_++;
  const bool finite = std::isfinite(s.t_s) && (!s.has_acc || s.acc_mps2.allFinite()) &&
                      (!s.has_gyr || s.gyr_radps.allFinite()) &&
                      (!s.has_mag || s.mag_uT.allFinite());
  if (!finite) {
    if (non_finite_++ == 0) first_non_finite_ = index;
    return false;
  }
  if (have_last_ && s.t_s <= last_t_s_) {
    if (non_increasing_++ == 0) first_non_increasing_ = index;
    return false;
  }
  if (have_last_) check_rate(s.t_s - last_t_s_);
  if (have_last_ && s.t_s - last_t_s_ > gap_s_) {
    ++gaps_;
    if (s.t_s - last_t_s_ > largest_gap_s_) {
      largest_gap_s_ = s.t_s - last_t_s_;
      largest_gap_at_s_ = last_t_s_;
    }
  }
  have_last_ = true;
  last_t_s_ = s.t_s;
  last_index_ = index;
  return true;
}

void SampleChecks::check_rate(double dt_s) {
  if (dt_s > gap_s_) {  // a gap is reported as such, and says nothing about the rate
    off_run_ = 0;
    return;
  }
  if (nominal_dt_s_ <= 0.0) {
    first_dts_s_.push_back(dt_s);
    if (first_dts_s_.size() < static_cast<std::size_t>(kRateWindow)) return;
    std::nth_element(first_dts_s_.begin(), first_dts_s_.begin() + kRateWindow / 2,
                     first_dts_s_.end());
    nominal_dt_s_ = first_dts_s_[kRateWindow / 2];
    first_dts_s_.clear();
    return;
  }
  if (std::abs(dt_s - nominal_dt_s_) <= kRateTolerance * nominal_dt_s_) {
    off_run_ = 0;
    return;
  }
  if (off_run_ > 0 && std::abs(dt_s - off_dt_s_) <= 0.5 * kRateTolerance * off_dt_s_) {
    if (++off_run_ < kRateWindow) return;
    if (rate_changes_++ == 0) {
      first_change_from_hz_ = 1.0 / nominal_dt_s_;
      first_change_to_hz_ = 1.0 / off_dt_s_;
      first_change_index_ = off_start_index_;
      first_change_t_s_ = off_start_t_s_;
    }
    nominal_dt_s_ = off_dt_s_;
    off_run_ = 0;
    return;
  }
  off_run_ = 1;  // the first of a possible run at a new rate
  off_dt_s_ = dt_s;
  off_start_index_ = last_index_;
  off_start_t_s_ = last_t_s_;
}

std::vector<std::string> SampleChecks::warnings() const {
  std::vector<std::string> w;
  if (non_finite_ > 0)
    w.push_back(path_ + ": " + std::to_string(non_finite_) +
                " IMU samples with NaN or Inf skipped (the first is sample " +
                std::to_string(first_non_finite_) + ")");
  if (non_increasing_ > 0)
    w.push_back(path_ + ": " + std::to_string(non_increasing_) +
                " IMU samples whose time does not increase skipped (the first is sample " +
                std::to_string(first_non_increasing_) + ")");
  if (gaps_ > 0) {
    std::ostringstream o;
    o << path_ << ": " << gaps_ << " time gaps longer than " << gap_s_ << " s (the longest, "
      << largest_gap_s_ << " s, after t = " << std::fixed << largest_gap_at_s_ << ")";
    w.push_back(o.str());
  }
  if (rate_changes_ > 0) {
    std::ostringstream o;
    o << path_ << ": the sample rate changes from " << std::setprecision(3) << first_change_from_hz_
      << " Hz to " << first_change_to_hz_ << " Hz at sample " << first_change_index_
      << " (t = " << std::fixed << std::setprecision(2) << first_change_t_s_ << ")";
    if (rate_changes_ > 1) o << " and " << rate_changes_ - 1 << " more times";
    o << "; the step detector keeps the rate of the start";
    w.push_back(o.str());
  }
  return w;
}

}  // namespace spinpdr::pipeline
