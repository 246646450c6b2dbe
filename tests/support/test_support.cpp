#include "test_support.h"

#include <mrpt/core/Clock.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <memory>
#include <random>
#include <sstream>
#include <stdexcept>

namespace spinpdr::test {

TempDir::TempDir() {
  static int counter = 0;
  path_ = std::filesystem::temp_directory_path() /
          ("spinpdr-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(path_);
  std::filesystem::create_directories(path_);
}

TempDir::~TempDir() {
  std::error_code ec;
  std::filesystem::remove_all(path_, ec);
}

std::vector<core::ImuSample> make_samples(std::size_t n, unsigned seed, double rate_hz) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<core::ImuSample> out(n);
  const double t0_s = 1700000000.0;
  for (std::size_t i = 0; i < n; ++i) {
    auto& s = out[i];
    s.t_s = t0_s + static_cast<double>(i) / rate_hz;
    s.acc_mps2 = {noise(rng), noise(rng), 9.81 + noise(rng)};
    s.gyr_radps = {0.1 * noise(rng), 0.1 * noise(rng), 0.1 * noise(rng)};
    s.mag_uT = {20.0 + noise(rng), -5.0 + noise(rng), -40.0 + noise(rng)};
    s.has_acc = s.has_gyr = s.has_mag = true;
  }
  return out;
}

core::ImuSample as_stored(const core::ImuSample& s) {
  core::ImuSample r = s;
  r.t_s = mrpt::Clock::toDouble(mrpt::Clock::fromDouble(s.t_s));
  r.mag_uT = (s.mag_uT / core::kMicroteslaPerGauss) * core::kMicroteslaPerGauss;
  return r;
}

void write_bytes(const std::string& path, const std::string& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write test file " + path);
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read test file " + path);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string joined_lines(const std::vector<std::string>& lines) {
  std::string s;
  for (const auto& l : lines) s += l + "\n";
  return s;
}

std::string run_command(const std::string& cmd, int& status) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  if (!p) return out;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), p.get())) out += buf.data();
  status = pclose(p.release());
  return out;
}

std::string shared_datasets_dir() {
  const std::filesystem::path dir =
      std::filesystem::path(SPINPDR_SOURCE_DIR) / ".." / "shared" / "datasets";
  return std::filesystem::is_directory(dir) ? std::filesystem::canonical(dir).string() : "";
}

}  // namespace spinpdr::test
