#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "spinpdr/core/imu_sample.h"

namespace spinpdr::test {

/// A fresh directory under the system temp dir, removed with everything in it on destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

/// Deterministic IMU samples at 100 Hz from a fixed UNIX start, all three sensors present,
/// with noise so that no two samples are alike.
std::vector<core::ImuSample> make_samples(std::size_t n, unsigned seed, double rate_hz = 100.0);

/// What a sample reads back as after a trip through a rawlog: MRPT keeps timestamps in 100 ns
/// ticks and the magnetometer in gauss, everything else bit for bit.
core::ImuSample as_stored(const core::ImuSample& s);

void write_bytes(const std::string& path, const std::string& bytes);
std::string read_bytes(const std::string& path);

/// The lines, each ended by a newline: a run's warnings as one string to search and print.
std::string joined_lines(const std::vector<std::string>& lines);

/// Runs a shell command and returns what it printed on stdout; `status` gets pclose's status.
std::string run_command(const std::string& cmd, int& status);

/// The directory that holds the shared recordings (../shared/datasets from the source tree),
/// or empty when it is absent.
std::string shared_datasets_dir();

}  // namespace spinpdr::test
