#pragma once
// Internal to spinpdr_io.
#include <mrpt/obs/CObservationIMU.h>

#include <cstddef>
#include <cstring>

namespace spinpdr::io::detail {

/// Whether IMU field i is present. MRPT fills dataIsPresent straight from the file's bytes
/// (ReadBuffer), so a damaged file leaves any byte value in those bools, and reading such a
/// bool is undefined behaviour (UBSan, found by fuzz_rawlog). The byte is read as a byte:
/// anything but 0 is present.
inline bool field_present(const mrpt::obs::CObservationIMU& imu, std::size_t i) {
  unsigned char byte = 0;
  std::memcpy(&byte, &imu.dataIsPresent[i], 1);
  return byte != 0;
}

}  // namespace spinpdr::io::detail
