// badinput_make DIR: writes the damaged and unusual inputs that cases.txt runs spinpdr on,
// each rawlog with a run INI beside it (DIR/<name>.ini). Generated rather than committed, so
// that the damage is described here in words and the files follow the writer's format.
#include <mrpt/obs/CObservationOdometry.h>

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "spinpdr/io/rawlog_writer.h"

namespace {

namespace fs = std::filesystem;
using spinpdr::core::ImuSample;

constexpr double kRate_hz = 100.0;
constexpr double kStart_s = 1700000000.0;

// A person standing still for `seconds`, turning slowly: gravity, a horizontal field that
// rotates with the turn, a little noise (fixed seed).
std::vector<ImuSample> standing(double seconds, double rate_hz = kRate_hz) {
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 0.02);
  std::vector<ImuSample> v;
  const auto n = static_cast<std::size_t>(seconds * rate_hz);
  for (std::size_t i = 0; i < n; ++i) {
    ImuSample s;
    s.t_s = kStart_s + static_cast<double>(i) / rate_hz;
    const double yaw = 0.1 * static_cast<double>(i) / rate_hz;
    s.has_acc = s.has_gyr = s.has_mag = true;
    s.acc_mps2 = {noise(rng), noise(rng), 9.81 + noise(rng)};
    s.gyr_radps = {noise(rng), noise(rng), 0.1 + noise(rng)};
    s.mag_uT = {20.0 * std::cos(yaw), -20.0 * std::sin(yaw), -40.0};
    v.push_back(s);
  }
  return v;
}

void write_rawlog(const std::string& path, const std::vector<ImuSample>& samples,
                  bool compress = false) {
  spinpdr::io::RawlogWriter w(path, {compress, 1, "IMU"});
  for (const auto& s : samples) w.write(s);
  w.commit();
}

void write_text(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
  if (!out) throw std::runtime_error(path + ": cannot be written");
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// Offset of the first sensor label length after `from`: the 4 bytes before the label text.
std::size_t label_length_at(const std::string& bytes, std::size_t from) {
  const auto at = bytes.find("IMU\x88", from);
  if (at == std::string::npos || at < 4) throw std::runtime_error("no sensor label found");
  return at - 4;
}

void make_all(const fs::path& dir) {
  const auto f = [&](const std::string& name) { return (dir / name).string(); };
  const auto ini = [&](const std::string& name, const std::string& rawlog) {
    write_text(f(name + ".ini"), "[input]\nrawlog = " + rawlog + "\n");
  };
  // Files that are not rawlogs at all.
  write_text(f("empty.rawlog"), "");
  ini("empty", "empty.rawlog");
  {
    std::mt19937 rng(11);
    std::string bytes(4096, '\0');
    for (auto& c : bytes) c = static_cast<char>(rng() & 0xFF);
    bytes[0] = 0x42;  // never the gzip magic, so that MRPT's own parser meets the bytes
    write_text(f("random.rawlog"), bytes);
    ini("random", "random.rawlog");
  }
  write_text(f("text.rawlog"), "t,ax,ay,az\n0.00,0.1,0.2,9.8\n0.01,0.1,0.2,9.8\n");
  ini("text", "text.rawlog");

  const auto good = standing(60.0);
  write_rawlog(f("good.rawlog"), good);
  ini("good", "good.rawlog");
  {  // cut in the middle of object 1001 (plain) and in the gzip stream
    const std::string bytes = read_bytes(f("good.rawlog"));
    const std::size_t per_object = bytes.size() / good.size();
    write_text(f("truncated.rawlog"), bytes.substr(0, per_object * 1000 + per_object / 2));
    ini("truncated", "truncated.rawlog");
    write_rawlog(f("good_gz.rawlog"), good, true);
    const std::string gz = read_bytes(f("good_gz.rawlog"));
    write_text(f("truncated_gz.rawlog"), gz.substr(0, gz.size() / 2));
    ini("truncated_gz", "truncated_gz.rawlog");
    fs::remove(f("good_gz.rawlog"));
    // A damaged length field: the sensor label of object 2001 claims 2 GB; and of object 1.
    std::string huge = bytes;
    const std::size_t at = label_length_at(huge, per_object * 2000);
    huge.replace(at, 4, std::string("\x00\x00\x00\x80", 4));
    write_text(f("huge_length.rawlog"), huge);
    ini("huge_length", "huge_length.rawlog");
    std::string first = bytes;
    first.replace(label_length_at(first, 0), 4, std::string("\xff\xff\xff\x7f", 4));
    write_text(f("huge_length_first.rawlog"), first);
  }
  {  // no IMU: odometry only
    spinpdr::io::RawlogWriter w(f("no_imu.rawlog"), {false, 1, "IMU"});
    mrpt::obs::CObservationOdometry odo;
    odo.sensorLabel = "ODOMETRY";
    for (int i = 0; i < 10; ++i) {
      odo.timestamp = mrpt::Clock::fromDouble(kStart_s + i);
      w.write(odo);
    }
    w.commit();
    ini("no_imu", "no_imu.rawlog");
  }
  auto edited = [&](const std::string& name,
                    const std::function<void(std::vector<ImuSample>&)>& edit) {
    auto v = good;
    edit(v);
    write_rawlog(f(name + ".rawlog"), v);
    ini(name, name + ".rawlog");
  };
  edited("no_mag", [](auto& v) {
    for (auto& s : v) s.has_mag = false;
  });
  edited("nan_inf", [](auto& v) {
    v[1500].acc_mps2.x() = std::numeric_limits<double>::quiet_NaN();
    v[1501].gyr_radps.z() = std::numeric_limits<double>::infinity();
    v[1502].mag_uT.y() = -std::numeric_limits<double>::infinity();
  });
  edited("duplicate_time", [](auto& v) {
    v[2000].t_s = v[1999].t_s;
    v[3000].t_s = v[2990].t_s;  // backwards by 0.1 s
  });
  edited("gap_10s", [](auto& v) {
    for (std::size_t i = 3000; i < v.size(); ++i) v[i].t_s += 10.0;
  });
  edited("rate_change", [](auto& v) {
    // From sample 3000 on the clock runs at 50 Hz: the same samples, twice as far apart.
    const double t = v[3000].t_s;
    for (std::size_t i = 3000; i < v.size(); ++i) v[i].t_s = t + 2.0 * (v[i].t_s - t);
  });
  // INI files that are wrong.
  write_text(f("typo.ini"), "[input]\nrawlog = good.rawlog\n[step_detection]\nlowpas_hz = 5\n");
  write_text(f("bad_number.ini"), "[input]\nrawlog = good.rawlog\n[step_length]\nk = 0.05x\n");
  write_text(f("missing_rawlog.ini"), "[input]\nrawlog = nowhere.rawlog\n");
  write_text(f("no_rawlog_key.ini"), "[input]\n");
  write_text(f("floors_typo.ini"),
             "[input]\nrawlog = good.rawlog\n[floors]\nstorey_heigth_m = 3\n");
  // A barometer file with a bad number: an error naming its line, before the run writes.
  write_text(f("bad_pressure.txt"), "# t_s pressure_hpa\n1700000000 980.1\n1700000001 98O\n");
  write_text(f("bad_pressure.ini"), "[input]\nrawlog = good.rawlog\npressure = bad_pressure.txt\n");
  // A single run (no [batch]) whose [render] is wrong: an error before the run, not after it.
  write_text(f("bad_figure.ini"),
             "[input]\nrawlog = good.rawlog\n[render]\nfigures = map, heding\n");
  // A regular file: nothing can be created below it, not even by root.
  write_text(f("a_file"), "not a folder\n");
  // Importer inputs.
  write_text(f("empty.csv"), "");
  write_text(f("binary.txt"), std::string("\x00\x01\x02\xff\xfe", 5) + "\n\x1f\x8b");
}

}  // namespace

int main(int argc, char** argv) try {
  if (argc != 2) {
    std::cerr << "usage: badinput_make DIR\n";
    return 2;
  }
  fs::create_directories(argv[1]);
  make_all(argv[1]);
  return 0;
} catch (const std::exception& e) {
  std::cerr << "badinput_make: " << e.what() << "\n";
  return 1;
}
