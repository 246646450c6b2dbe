#pragma once
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>

#include "spinpdr/core/imu_sample.h"
#include "spinpdr/io/rawlog_reader.h"

namespace spinpdr::io {

struct ImuReaderOptions {
  /// Read the CObservationIMU entries with this sensor label only. Empty: the label of the first
  /// IMU observation in the file (entries of other IMU labels are skipped and counted).
  std::string sensor_label;
};

/// Streams the IMU samples of a rawlog, one at a time, in file order. Every other entry is
/// skipped and counted per class and sensor label, so that a caller can say what the file holds
/// when it has no IMU data. Errors and damage behave as in RawlogReader.
class ImuReader {
 public:
  using ClassAndLabel = std::pair<std::string, std::string>;

  explicit ImuReader(const std::string& path, ImuReaderOptions options = {});

  /// Fills `out` with the next IMU sample; false once the readable data is over.
  bool next(core::ImuSample& out);

  std::uint64_t samples_read() const { return samples_; }
  /// The IMU sensor label being read (empty until the first IMU sample).
  const std::string& sensor_label() const { return label_; }
  /// Entries not returned by next(), per class name and sensor label.
  const std::map<ClassAndLabel, std::uint64_t>& skipped() const { return skipped_; }
  /// One line naming the file and what it holds, for a file that has no IMU samples.
  std::string no_imu_message() const;
  /// The same without the path, for IoError(path, problem).
  std::string no_imu_problem() const;
  const RawlogReader& rawlog() const { return reader_; }
  const std::optional<std::string>& damage() const { return reader_.damage(); }

 private:
  RawlogReader reader_;
  std::string label_;
  bool label_fixed_ = false;
  std::uint64_t samples_ = 0;
  std::map<ClassAndLabel, std::uint64_t> skipped_;
};

}  // namespace spinpdr::io
