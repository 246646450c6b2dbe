// Google Benchmark: IMU samples per second through each heading algorithm's update(), built
// the way `spinpdr run` builds it (pipeline::make_estimator) from default parameters and a
// fitted identity calibration. The samples are a steady walk: gravity plus a 2 Hz bounce, a
// slow turn, a field that turns with it, noise from a fixed seed.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "spinpdr/config/ini.h"
#include "spinpdr/core/angles.h"
#include "spinpdr/pipeline/algorithms.h"
#include "spinpdr/pipeline/run_config.h"

namespace {

using namespace spinpdr;

std::vector<pdr::BodySample> walk_samples(std::size_t n) {
  std::mt19937 rng(1);
  std::normal_distribution<double> noise(0.0, 0.05);
  std::vector<pdr::BodySample> v(n);
  for (std::size_t i = 0; i < n; ++i) {
    auto& s = v[i];
    s.t_s = 1700000000.0 + static_cast<double>(i) / 100.0;
    const double t = static_cast<double>(i) / 100.0;
    const double yaw = 0.05 * t;
    s.has_acc = s.has_gyr = s.has_mag = true;
    s.acc_mps2 = {noise(rng), noise(rng), 9.81 + 2.0 * std::sin(2 * M_PI * 2.0 * t) + noise(rng)};
    s.gyr_radps = {noise(rng), noise(rng), 0.05 + noise(rng)};
    s.mag_uT = {22.0 * std::cos(yaw), -22.0 * std::sin(yaw), -40.0};
  }
  return v;
}

const std::vector<pdr::BodySample>& samples() {
  static const auto v = walk_samples(100000);
  return v;
}

pipeline::Calibrations fitted_identity() {
  pipeline::Calibrations c;
  c.spin.fitted = true;
  c.field.fitted = true;
  c.field.reference = pdr::FieldReference{45.0, 62.0 * core::kDegToRad};
  return c;
}

void heading_update(benchmark::State& state, spinpdr::pipeline::Algorithm algorithm) {
  const std::string& name = spinpdr::pipeline::name(algorithm);
  const auto ini =
      config::Ini::parse("[input]\nrawlog = unused.rawlog\n", "bench.ini", "/nonexistent");
  const auto cfg = pipeline::RunConfig::load(ini);
  auto built = pipeline::make_estimator(algorithm, cfg, fitted_identity());
  pdr::HeadingEstimator* estimator = built.get();
  if (!estimator) {
    state.SkipWithError(("cannot build " + name + ": " + built.error).c_str());
    return;
  }
  const auto& v = samples();
  std::size_t i = 0;
  for (auto _ : state) {
    estimator->update(v[i]);
    benchmark::DoNotOptimize(estimator->heading_rad());
    if (++i == v.size()) {
      i = 0;
      state.PauseTiming();
      estimator->reset();  // time runs forward again from the first sample
      state.ResumeTiming();
    }
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()));
}

}  // namespace

int main(int argc, char** argv) {
  using spinpdr::pipeline::Algorithm;
  for (const auto& a : spinpdr::pipeline::algorithm_table())
    if (a.id != Algorithm::truth)  // a yardstick that reads the ground truth, not an estimator
      benchmark::RegisterBenchmark(("heading/" + a.name).c_str(), heading_update, a.id);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
