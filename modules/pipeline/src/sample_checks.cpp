#include "spinpdr/pipeline/sample_checks.h"

#include <cmath>
#include <sstream>

namespace spinpdr::pipeline {

bool SampleChecks::accept(const io::ImuSample& s) {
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
  if (have_last_ && s.t_s - last_t_s_ > gap_s_) {
    ++gaps_;
    if (s.t_s - last_t_s_ > largest_gap_s_) {
      largest_gap_s_ = s.t_s - last_t_s_;
      largest_gap_at_s_ = last_t_s_;
    }
  }
  have_last_ = true;
  last_t_s_ = s.t_s;
  return true;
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
  return w;
}

}  // namespace spinpdr::pipeline
