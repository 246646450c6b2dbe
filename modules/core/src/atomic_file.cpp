#include "spinpdr/core/atomic_file.h"

#include <unistd.h>

#include <filesystem>
#include <system_error>

#include "spinpdr/core/errors.h"

namespace spinpdr::core {

std::string temp_path_for(const std::string& path) {
  const std::filesystem::path p(path);
  return (p.parent_path() /
          ("." + p.stem().string() + ".tmp-" + std::to_string(::getpid()) + p.extension().string()))
      .string();
}

void move_into_place(const std::string& tmp, const std::string& path) {
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (!ec) return;
  std::error_code ignored;  // keeps ec, the reason the rename failed
  std::filesystem::remove(tmp, ignored);
  throw IoError(path, "cannot be moved into place: " + ec.message());
}

void write_atomically(const std::string& path,
                      const std::function<void(const std::string& tmp)>& write) {
  const std::string tmp = temp_path_for(path);
  try {
    write(tmp);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw;
  }
  move_into_place(tmp, path);
}

}  // namespace spinpdr::core
