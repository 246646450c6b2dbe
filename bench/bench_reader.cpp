// bench_reader [--minutes M] [--rate HZ] [--repeat N]
//
// Writes one synthetic IMU rawlog (default: 1 hour at 100 Hz) gzip-compressed and plain, reads
// each three ways side by side in one run, and prints a Markdown table: a bare MRPT
// deserialisation loop (CFileGZInputStream + `archive >> obj` until EOF: the floor for this
// format), spinpdr's ImuReader, and MRPT's `rawlog-edit --info` when it is installed. The
// readers take turns, N rounds; the table shows the median time of each.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "bare_mrpt_loop.h"
#include "spinpdr/io/imu_reader.h"
#include "spinpdr/io/rawlog_writer.h"

namespace {

struct Args {
  double minutes = 60.0;
  double rate_hz = 100.0;
  int repeat = 3;
};

Args parse(int argc, char** argv) {
  Args a;
  for (int i = 1; i < argc; ++i) {
    const std::string k = argv[i];
    auto value = [&] {
      if (i + 1 >= argc) throw std::invalid_argument(k + " needs a value");
      return std::string(argv[++i]);
    };
    if (k == "--minutes")
      a.minutes = std::stod(value());
    else if (k == "--rate")
      a.rate_hz = std::stod(value());
    else if (k == "--repeat")
      a.repeat = std::stoi(value());
    else
      throw std::invalid_argument("unknown option " + k + " (see the comment at the top)");
  }
  return a;
}

std::size_t write_rawlog(const std::string& path, const Args& a, bool compress) {
  const auto n = static_cast<std::size_t>(a.minutes * 60.0 * a.rate_hz);
  std::mt19937_64 rng(42);
  std::normal_distribution<double> noise(0.0, 1.0);
  spinpdr::io::RawlogWriter w(path, {compress, 1, "IMU"});
  spinpdr::core::ImuSample s;
  s.has_acc = s.has_gyr = s.has_mag = true;
  for (std::size_t i = 0; i < n; ++i) {
    s.t_s = 1700000000.0 + static_cast<double>(i) / a.rate_hz;
    s.acc_mps2 = {noise(rng), noise(rng), 9.81 + noise(rng)};
    s.gyr_radps = {noise(rng), noise(rng), noise(rng)};
    s.mag_uT = {20 + noise(rng), noise(rng), -40 + noise(rng)};
    w.write(s);
  }
  w.commit();
  return n;
}

std::size_t spinpdr_reader(const std::string& path) {
  spinpdr::io::ImuReader r(path);
  spinpdr::core::ImuSample s;
  double checksum = 0;  // keeps the loop from being optimised away
  while (r.next(s)) checksum += s.acc_mps2.z();
  if (checksum == 0.123) std::cerr << "";
  return r.samples_read();
}

std::size_t rawlog_edit_info(const std::string& path) {
  const std::string cmd = "rawlog-edit --info -i '" + path + "' >/dev/null 2>&1";
  if (std::system(cmd.c_str()) != 0) throw std::runtime_error("rawlog-edit --info failed");
  return 0;
}

double seconds(const std::function<std::size_t()>& f, std::size_t& count) {
  const auto t0 = std::chrono::steady_clock::now();
  count = f();
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Method {
  std::string name;
  std::function<std::size_t(const std::string&)> run;
};

// Runs every method on `path` in turn, `repeat` rounds, and prints one table row per method.
void measure(const std::string& path, const std::string& format, std::size_t n,
             const std::vector<Method>& methods, int repeat) {
  std::vector<std::vector<double>> times_s(methods.size());
  for (int r = 0; r < repeat; ++r) {
    for (std::size_t k = 0; k < methods.size(); ++k) {
      std::size_t count = 0;
      times_s[k].push_back(seconds([&] { return methods[k].run(path); }, count));
      if (count != 0 && count != n) throw std::runtime_error(methods[k].name + ": wrong count");
    }
  }
  const double bare_s = median(times_s[0]);
  for (std::size_t k = 0; k < methods.size(); ++k) {
    const double t = median(times_s[k]);
    std::cout << "| " << format << " | " << std::fixed << std::setprecision(1)
              << std::filesystem::file_size(path) / 1e6 << " | " << methods[k].name << " | "
              << std::setprecision(3) << t << " | " << std::setprecision(0)
              << static_cast<double>(n) / t << " | " << std::setprecision(2) << t / bare_s
              << " |\n";
  }
}

}  // namespace

int main(int argc, char** argv) try {
  const Args a = parse(argc, argv);
  const auto dir = std::filesystem::temp_directory_path() /
                   ("spinpdr-bench-reader-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::vector<Method> methods = {
      {"bare MRPT loop (`archive >> obj`)", spinpdr::bench::bare_mrpt_loop},
      {"spinpdr `ImuReader`", spinpdr_reader}};
  const bool have_rawlog_edit = std::system("command -v rawlog-edit >/dev/null 2>&1") == 0;
  if (have_rawlog_edit) methods.push_back({"MRPT `rawlog-edit --info`", rawlog_edit_info});

  std::size_t n = 0;
  std::cout << "| format | MB | reader | median s | IMU objects/s | time vs bare loop |\n"
            << "|---|---:|---|---:|---:|---:|\n";
  for (const bool compress : {true, false}) {
    const std::string path = (dir / (compress ? "imu_gz.rawlog" : "imu_plain.rawlog")).string();
    n = write_rawlog(path, a, compress);
    measure(path, compress ? "gzip" : "plain", n, methods, a.repeat);
    std::filesystem::remove(path);
  }
  std::cout << "\n"
            << n << " CObservationIMU (" << a.minutes << " min at " << a.rate_hz
            << " Hz); median of " << a.repeat << " rounds"
            << (have_rawlog_edit ? "" : "; rawlog-edit not installed (Debian package mrpt-apps)")
            << "\n";
  std::filesystem::remove_all(dir);
  return 0;
} catch (const std::exception& e) {
  std::cerr << "bench_reader: " << e.what() << "\n";
  return 1;
}
