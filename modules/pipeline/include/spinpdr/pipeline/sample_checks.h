#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "spinpdr/core/imu_sample.h"

namespace spinpdr::pipeline {

/// Screens the sample stream before any estimator sees it: samples with NaN or Inf in a
/// present field, and samples whose time does not increase, are dropped and counted; gaps
/// longer than gap_s are counted (the estimators carry on across them), and so are changes of
/// the sample rate (the step detector's filters are designed for the rate of the file's start).
class SampleChecks {
 public:
  explicit SampleChecks(std::string path, double gap_s = 0.2)
      : path_(std::move(path)), gap_s_(gap_s) {}
  bool accept(const core::ImuSample& s);
  /// One line per kind of problem seen, naming the file, the count and the first place.
  std::vector<std::string> warnings() const;

  std::uint64_t non_finite() const { return non_finite_; }
  std::uint64_t non_increasing() const { return non_increasing_; }
  std::uint64_t gaps() const { return gaps_; }
  std::uint64_t rate_changes() const { return rate_changes_; }

  /// Intervals that set the nominal rate, and how many in a row must agree on another rate
  /// before it counts as a change (so that jitter and single dropouts never do).
  static constexpr int kRateWindow = 50;
  /// An interval more than this fraction away from the nominal one is off-rate; off-rate
  /// intervals agree with each other when they are within half of it.
  static constexpr double kRateTolerance = 0.25;

 private:
  std::string path_;
  double gap_s_;
  std::uint64_t index_ = 0;
  bool have_last_ = false;
  double last_t_s_ = 0.0;
  std::uint64_t non_finite_ = 0, non_increasing_ = 0, gaps_ = 0;
  std::uint64_t first_non_finite_ = 0, first_non_increasing_ = 0;
  double largest_gap_s_ = 0.0, largest_gap_at_s_ = 0.0;
  std::uint64_t last_index_ = 0;

  void check_rate(double dt_s);
  // Rate-change detection: the nominal interval (median of the first kRateWindow), and the
  // current run of off-rate intervals that agree with its first one.
  std::vector<double> first_dts_s_;
  double nominal_dt_s_ = 0.0;
  int off_run_ = 0;
  double off_dt_s_ = 0.0;
  std::uint64_t off_start_index_ = 0;
  double off_start_t_s_ = 0.0;
  std::uint64_t rate_changes_ = 0;
  double first_change_from_hz_ = 0.0, first_change_to_hz_ = 0.0, first_change_t_s_ = 0.0;
  std::uint64_t first_change_index_ = 0;
};

}  // namespace spinpdr::pipeline
