// xsens_to_rawlog IN.txt OUT.rawlog [MAG_SCALE_UT]
// Converts an Xsens MTi CSV export (PacketCounter,SampleTimeFine,Acc_X..Z [m/s^2],
// Gyr_X..Z [rad/s], Mag_X..Z [normalised: 1.0 = field at calibration], Roll,Pitch,Yaw) into an
// observations-only rawlog of CObservationIMU labelled XSENS. SampleTimeFine counts 100 us
// ticks and wraps at 2^32; the recording has no absolute time, so t starts at 0.
#include <cmath>
#include <cstdint>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "spinpdr/io/rawlog_writer.h"

namespace {

bool parse_row(const std::string& line, std::vector<double>& v) {
  v.clear();
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    char* end = nullptr;
    const double x = std::strtod(cell.c_str(), &end);
    if (cell.empty() || *end != '\0' || !std::isfinite(x)) return false;
    v.push_back(x);
  }
  return v.size() == 14;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3 || argc > 4) {
    std::cerr << "usage: xsens_to_rawlog IN.txt OUT.rawlog [MAG_SCALE_UT (default 50)]\n";
    return 2;
  }
  const double mag_scale_uT = argc == 4 ? std::stod(argv[3]) : 50.0;
  std::ifstream in(argv[1]);
  if (!in) {
    std::cerr << argv[1] << ": cannot be opened\n";
    return 1;
  }
  try {
    spinpdr::io::RawlogWriter out(argv[2], {true, 9, "XSENS"});
    std::string line;
    std::getline(in, line);  // header
    std::vector<double> v;
    std::int64_t first_tick = -1, unwrap = 0, prev_tick = -1;
    for (int line_no = 2; std::getline(in, line); ++line_no) {
      if (!parse_row(line, v)) {
        std::cerr << argv[1] << ":" << line_no << ": malformed row\n";
        return 1;
      }
      const auto tick = static_cast<std::int64_t>(v[1]);
      if (prev_tick >= 0 && tick < prev_tick) unwrap += std::int64_t{1} << 32;
      prev_tick = tick;
      if (first_tick < 0) first_tick = tick;
      spinpdr::io::ImuSample s;
      s.t_s = static_cast<double>(tick + unwrap - first_tick) * 1e-4;
      s.acc_mps2 = {v[2], v[3], v[4]};
      s.gyr_radps = {v[5], v[6], v[7]};
      s.mag_uT = Eigen::Vector3d(v[8], v[9], v[10]) * mag_scale_uT;
      s.has_acc = s.has_gyr = s.has_mag = true;
      out.write(s);
    }
    out.commit();
    std::cout << argv[2] << ": " << out.objects_written() << " IMU samples\n";
  } catch (const std::exception& e) {
    std::cerr << "xsens_to_rawlog: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
