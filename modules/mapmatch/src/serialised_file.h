#pragma once
// One MRPT-serialised object read from a file, for the map readers of this module.
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/serialization/CArchive.h>

#include <filesystem>
#include <string>

#include "spinpdr/core/errors.h"

namespace spinpdr::mapmatch::detail {

/// Reads `T` from `path` (gzip or plain); core::IoError naming the file when it is missing or
/// does not hold a `what` ("an MRPT simplemap").
template <class T>
T read_serialised(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw core::IoError(path, "no such map file");
  T object;
  try {
    mrpt::io::CFileGZInputStream in;  // reads plain files too
    if (!in.open(path)) throw core::IoError(path, "cannot open");
    mrpt::serialization::archiveFrom(in) >> object;
  } catch (const core::IoError&) {
    throw;
  } catch (const std::exception& e) {
    throw core::IoError(path, "not " + what + ": " + core::brief_message(e.what()));
  }
  return object;
}

}  // namespace spinpdr::mapmatch::detail
