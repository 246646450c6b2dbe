#include "sim_test_util.h"

#include <cmath>
#include <map>
#include <memory>

#include "spinpdr/config/ini.h"
#include "spinpdr/io/imu_reader.h"
#include "spinpdr/io/text_files.h"
#include "spinpdr/study/simulation.h"
#include "test_support.h"

namespace spinpdr::sim::test {

std::string scenario_file(const std::string& name) {
  return std::string(SPINPDR_SOURCE_DIR) + "/config_ini/scenarios/" + name + ".ini";
}

Scenario load(const std::string& name, const std::vector<std::string>& overrides) {
  auto ini = config::Ini::load(scenario_file(name));
  for (const auto& o : overrides) {
    const auto dot = o.find('.'), eq = o.find('=');
    ini.set(o.substr(0, dot), o.substr(dot + 1, eq - dot - 1), o.substr(eq + 1), "test");
  }
  return load_scenario(ini);
}

const SimRun& simulated(const std::string& name, const std::vector<std::string>& overrides) {
  static spinpdr::test::TempDir dir;
  static std::map<std::string, std::unique_ptr<SimRun>> cache;
  std::string key = name;
  for (const auto& o : overrides) key += "|" + o;
  auto& slot = cache[key];
  if (slot) return *slot;
  slot = std::make_unique<SimRun>();
  const auto report = study::write_simulation(load(name, overrides),
                                              dir.file("run" + std::to_string(cache.size())));
  slot->files = report.files;
  slot->meta = report.meta;
  io::ImuReader reader(report.files.rawlog);
  core::ImuSample s;
  while (reader.next(s)) slot->samples.push_back(s);
  slot->truth = io::read_track(report.files.ground_truth);
  slot->steps = io::read_steps(report.files.steps);
  return *slot;
}

std::vector<double> lowpass_5hz(const std::vector<double>& x, double rate_hz) {
  // Bilinear-transform Butterworth biquad, started at rest on the first sample.
  const double w = std::tan(M_PI * 5.0 / rate_hz), q = std::sqrt(0.5);
  const double n = 1.0 / (1.0 + w / q + w * w);
  const double b0 = w * w * n, b1 = 2.0 * b0, b2 = b0;
  const double a1 = 2.0 * (w * w - 1.0) * n, a2 = (1.0 - w / q + w * w) * n;
  std::vector<double> y;
  if (x.empty()) return y;
  double x1 = x[0], x2 = x[0], y1 = x[0], y2 = x[0];
  for (double v : x) {
    const double o = b0 * v + b1 * x1 + b2 * x2 - a1 * y1 - a2 * y2;
    x2 = x1, x1 = v, y2 = y1, y1 = o;
    y.push_back(o);
  }
  return y;
}

std::vector<DetectedStep> detect_steps(const std::vector<double>& t_s,
                                       const std::vector<double>& acc_norm, double rate_hz) {
  const auto f = lowpass_5hz(acc_norm, rate_hz);
  std::vector<std::size_t> peaks;
  for (std::size_t i = 1; i + 1 < f.size(); ++i) {
    if (!(f[i] > 11.0 && f[i] >= f[i - 1] && f[i] > f[i + 1])) continue;
    if (!peaks.empty() && t_s[i] - t_s[peaks.back()] < 0.4) {
      if (f[i] > f[peaks.back()]) peaks.back() = i;
      continue;
    }
    peaks.push_back(i);
  }
  std::vector<DetectedStep> out;
  for (std::size_t k = 0; k < peaks.size(); ++k) {
    double lo = f[peaks[k]];
    for (std::size_t i = k ? peaks[k - 1] : peaks[k]; i <= peaks[k]; ++i) lo = std::min(lo, f[i]);
    out.push_back({t_s[peaks[k]], k ? f[peaks[k]] - lo : 0.0});
  }
  return out;
}

}  // namespace spinpdr::sim::test
