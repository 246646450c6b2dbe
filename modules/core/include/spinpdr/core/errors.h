#pragma once
#include <stdexcept>
#include <string>

namespace spinpdr::core {

/// An input or output file that cannot be used. what() is one line that starts with the path.
class IoError : public std::runtime_error {
 public:
  IoError(const std::string& path, const std::string& problem);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

/// One line from an exception message: for MRPT's stacked exceptions, the innermost message
/// without locations and backtraces.
std::string brief_message(const std::string& message);

}  // namespace spinpdr::core
