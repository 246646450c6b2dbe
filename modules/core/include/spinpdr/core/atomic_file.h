#pragma once
// Writing a file so that it is either the old one or the complete new one, never half of it:
// through a temporary name beside it, renamed into place at the end.
#include <functional>
#include <string>

namespace spinpdr::core {

/// The temporary name of `path` for this process: hidden, in the same folder (so that the
/// rename stays on one file system), with ".tmp-PID" before the extension, which it keeps
/// because some writers (MRPT's CImage) pick the format by extension.
std::string temp_path_for(const std::string& path);

/// Renames `tmp` to `path`; removes `tmp` and throws IoError(path, "cannot be moved into
/// place: WHY") when that fails.
void move_into_place(const std::string& tmp, const std::string& path);

/// Calls `write(tmp)` with temp_path_for(path), then moves it into place. `write` throws (an
/// IoError naming `path`) when it fails; `tmp` is removed and the exception passed on.
void write_atomically(const std::string& path,
                      const std::function<void(const std::string& tmp)>& write);

}  // namespace spinpdr::core
