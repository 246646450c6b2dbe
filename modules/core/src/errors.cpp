#include "spinpdr/core/errors.h"

#include <sstream>

namespace spinpdr::core {

IoError::IoError(const std::string& path, const std::string& problem)
    : std::runtime_error(path + ": " + problem), path_(path) {}

namespace {
std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}
}  // namespace

std::string brief_message(const std::string& message) {
  // MRPT stacks exceptions as "==== MRPT exception ====\nMessage: ...\nOriginal exception:\n..."
  // with locations and backtraces between: the innermost "Message:" says what went wrong.
  std::istringstream in(message);
  std::string line, first, innermost;
  while (std::getline(in, line)) {
    const std::string t = trim(line);
    if (first.empty() && !t.empty()) first = t;
    if (t.rfind("Message:", 0) == 0) innermost = trim(t.substr(8));
  }
  std::string out = innermost.empty() ? first : innermost;
  // Advice meant for MRPT's own plain-stream API, wrong for a reader that handles both.
  const auto advice = out.find(" (Perhaps it's a gz-compressed stream?");
  if (advice != std::string::npos) out.erase(advice);
  return out;
}

}  // namespace spinpdr::core
