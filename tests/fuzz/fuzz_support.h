#pragma once
// Shared by the libFuzzer targets: the importers and readers take a path, so each input goes
// to a file first (one per process, rewritten for every input).
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "spinpdr/config/ini.h"
#include "spinpdr/core/errors.h"

namespace spinpdr::fuzz {

/// A file that holds the current input; removed at exit.
class InputFile {
 public:
  explicit InputFile(const std::string& suffix)
      : path_((std::filesystem::temp_directory_path() /
               ("spinpdr-fuzz-" + std::to_string(::getpid()) + suffix))
                  .string()) {}
  ~InputFile() {
    std::error_code ec;
    std::filesystem::remove(path_, ec);
  }
  const std::string& write(const std::uint8_t* data, std::size_t size) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return path_;
  }

 private:
  std::string path_;
};

/// Runs f and accepts the two documented ways of rejecting bad input (IoError, ConfigError:
/// one-line messages naming the file). Any other exception escaping is a finding: it would
/// reach the user as a bare "std::..." message, so the fuzzer is stopped with it.
template <class F>
void expect_clean_errors(F&& f) {
  try {
    f();
  } catch (const core::IoError& e) {
    if (std::string(e.what()).find('\n') != std::string::npos) {
      std::fprintf(stderr, "IoError message spans lines: %s\n", e.what());
      std::abort();
    }
  } catch (const config::ConfigError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "unexpected exception: %s\n", e.what());
    std::abort();
  }
}

}  // namespace spinpdr::fuzz
