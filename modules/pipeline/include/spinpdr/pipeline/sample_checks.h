#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "spinpdr/io/imu_sample.h"

namespace spinpdr::pipeline {

/// Screens the sample stream before any estimator sees it: samples with NaN or Inf in a
/// present field, and samples whose time does not increase, are dropped and counted; gaps
/// longer than gap_s are counted (the estimators carry on across them).
class SampleChecks {
 public:
  explicit SampleChecks(std::string path, double gap_s = 0.2)
      : path_(std::move(path)), gap_s_(gap_s) {}
  bool accept(const io::ImuSample& s);
  /// One line per kind of problem seen, naming the file, the count and the first place.
  std::vector<std::string> warnings() const;

  std::uint64_t non_finite() const { return non_finite_; }
  std::uint64_t non_increasing() const { return non_increasing_; }
  std::uint64_t gaps() const { return gaps_; }

 private:
  std::string path_;
  double gap_s_;
  std::uint64_t index_ = 0;
  bool have_last_ = false;
  double last_t_s_ = 0.0;
  std::uint64_t non_finite_ = 0, non_increasing_ = 0, gaps_ = 0;
  std::uint64_t first_non_finite_ = 0, first_non_increasing_ = 0;
  double largest_gap_s_ = 0.0, largest_gap_at_s_ = 0.0;
};

}  // namespace spinpdr::pipeline
