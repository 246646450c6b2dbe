#pragma once
#include <mrpt/obs/CObservationIMU.h>
#include <mrpt/serialization/CSerializable.h>

#include <cstdint>
#include <memory>
#include <string>

#include "spinpdr/core/imu_sample.h"

namespace spinpdr::io {

struct RawlogWriterOptions {
  bool compress = true;                  ///< gzip, as MRPT's own tools write rawlogs; false: plain
  int gzip_level = 1;                    ///< 1 (fast) .. 9 (small)
  std::string imu_sensor_label = "IMU";  ///< sensorLabel of the IMU observations written
};

/// Writes an observations-only rawlog. Output goes to a temporary file beside `path`, which
/// commit() renames into place: a failed or abandoned write never leaves a partial file under
/// the final name, and a reader of the old file never sees a half-written one.
class RawlogWriter {
 public:
  explicit RawlogWriter(const std::string& path, RawlogWriterOptions options = {});
  ~RawlogWriter();  ///< without commit(): removes the temporary file
  RawlogWriter(const RawlogWriter&) = delete;
  RawlogWriter& operator=(const RawlogWriter&) = delete;

  /// Any MRPT object (observations, or actions and sensory frames for the other layout).
  void write(const mrpt::serialization::CSerializable& object);
  /// One CObservationIMU with the sample's fields (magnetometer converted to gauss).
  void write(const core::ImuSample& sample);
  /// Flushes, closes and renames the file into place. Throws IoError on failure.
  void commit();

  std::uint64_t objects_written() const { return objects_; }
  const std::string& path() const { return path_; }

 private:
  struct Stream;
  std::string path_;
  std::string tmp_path_;
  std::unique_ptr<Stream> stream_;
  mrpt::obs::CObservationIMU imu_;  // reused: one allocation for the whole file
  std::uint64_t objects_ = 0;
};

/// The CObservationIMU that RawlogWriter writes for a sample.
void fill_observation(const core::ImuSample& sample, mrpt::obs::CObservationIMU& obs);

}  // namespace spinpdr::io
