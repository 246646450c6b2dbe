#pragma once
#include <cmath>

namespace spinpdr::pdr {

/// Circular mean of a stream of angles, via the sums of their (weighted) sines and cosines.
class CircularMean {
 public:
  void add(double angle_rad, double weight = 1.0) {
    sin_sum_ += weight * std::sin(angle_rad);
    cos_sum_ += weight * std::cos(angle_rad);
    ++count_;
  }
  bool empty() const { return count_ == 0; }
  double mean_rad() const { return std::atan2(sin_sum_, cos_sum_); }
  /// The length of the summed unit vectors: 0 when nothing was added or the angles cancel.
  double resultant() const { return std::hypot(sin_sum_, cos_sum_); }
  void clear() { *this = CircularMean{}; }

 private:
  double sin_sum_ = 0.0, cos_sum_ = 0.0;
  long count_ = 0;
};

}  // namespace spinpdr::pdr
