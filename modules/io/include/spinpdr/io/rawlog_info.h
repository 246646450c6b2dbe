#pragma once
#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "spinpdr/io/rawlog_reader.h"

namespace spinpdr::io {

struct InfoOptions {
  double gap_threshold_s = 0.2;  ///< a step between timestamps longer than this is a gap
  std::size_t max_listed = 5;    ///< gaps and non-increasing timestamps listed per stream
};

struct TimeGap {
  std::uint64_t index = 0;  ///< index in the stream of the entry after the gap
  double t_s = 0.0;         ///< time of the entry before the gap [s]
  double dt_s = 0.0;        ///< length of the step [s]
};

/// One stream: the entries of one observation (or action) class with one sensor label.
struct StreamSummary {
  std::string class_name;  ///< as class_name() gives it
  std::string label;
  bool is_imu = false;  ///< a CObservationIMU stream
  std::uint64_t count = 0;
  std::uint64_t untimed = 0;  ///< entries without a valid timestamp
  std::optional<double> t_first_s, t_last_s;
  std::uint64_t gaps = 0;
  double max_step_s = 0.0;
  std::vector<TimeGap> listed_gaps;
  std::uint64_t non_increasing = 0;  ///< entries whose time is not after the previous one's
  std::vector<TimeGap> listed_non_increasing;  ///< dt_s <= 0
  /// IMU only: observations carrying each field group (all three axes where it has three).
  std::vector<std::pair<std::string, std::uint64_t>> imu_fields;
  std::uint64_t non_finite = 0;  ///< IMU only: observations with a NaN or Inf field

  double span_s() const;
  std::optional<double> mean_rate_hz() const;
};

struct RawlogSummary {
  std::string path;
  bool compressed = false;
  RawlogLayout layout = RawlogLayout::kEmpty;
  std::uint64_t objects = 0;
  std::vector<StreamSummary> streams;  ///< in order of first appearance
  std::optional<std::string> damage;
  std::uint64_t imu_observations() const;
};

/// Reads the whole file once (streaming) and summarises it. Throws IoError as RawlogReader.
RawlogSummary summarize_rawlog(const std::string& path, const InfoOptions& options = {});

/// A human-readable report: a table of streams, IMU fields, gaps, damage.
std::string format_summary(const RawlogSummary& summary, const InfoOptions& options = {});
nlohmann::json summary_to_json(const RawlogSummary& summary);

}  // namespace spinpdr::io
