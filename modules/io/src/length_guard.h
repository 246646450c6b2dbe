#pragma once
// Internal to spinpdr_io: a look at an object's length fields before MRPT deserialises it.
#include <cstddef>
#include <string>
#include <string_view>

namespace spinpdr::io::detail {

/// How many bytes of the next object check_length_fields() wants to see.
std::size_t length_guard_peek_bytes();

/// MRPT sizes a string or container from a 32-bit length field and allocates (and zeroes) that
/// much before it reads a byte of it, so one damaged length turns into a multi-gigabyte
/// allocation. For the objects a rawlog of IMU data holds (CObservationIMU, CSensoryFrame,
/// CActionCollection, in MRPT's own layout) this reads those fields from `ahead` (the start of
/// the next top-level object) and returns why the object cannot be genuine, or empty: a sensor
/// label longer than 4096 bytes, more than 64 IMU fields (old versions), more than 65536
/// entries in a frame, a CObservationIMU whose sensor pose is not a CPose3D, a top-level class
/// name that MRPT does not know or whose class a rawlog does not hold (not an observation, a
/// sensory frame or an action collection). Objects of other classes or layouts are left to
/// MRPT.
std::string check_length_fields(std::string_view ahead);

}  // namespace spinpdr::io::detail
