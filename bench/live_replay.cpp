// live_replay [BATCH_INI]
//
// Replays each run's recording sample by sample, as a phone would feed it, through the causal
// heading methods built as `spinpdr run` builds them (first pass, make_estimator, the step
// detector's steps after the walk's start), and prints per method the cost of each sample
// (update, heading_rad and, at a step, on_step, timed one sample at a time: mean, 99th
// percentile and worst, in ns) and its delay. Default: config_ini/real/ipin2023.ini, whose six
// IPIN phone trials are imported into a temporary folder first.
// A second table: while the person stands between the calibration's end and the walk's start,
// the share of the samples at which each method's heading is within kAgree_deg of spincal3d's
// (the field where the phone is, tilt-compensated).
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <vector>

#include "spinpdr/batch/batch_config.h"
#include "spinpdr/core/angles.h"
#include "spinpdr/io/import.h"
#include "spinpdr/io/imu_reader.h"
#include "spinpdr/pdr/step_detector.h"
#include "spinpdr/pdr/step_length.h"
#include "spinpdr/pipeline/algorithms.h"
#include "spinpdr/pipeline/first_pass.h"
#include "spinpdr/pipeline/sample_checks.h"
#include "spinpdr/stats/order.h"

namespace {

using namespace spinpdr;
using Clock = std::chrono::steady_clock;

const std::vector<pipeline::Algorithm> kMethods = {
    pipeline::Algorithm::spincal3d, pipeline::Algorithm::fused, pipeline::Algorithm::live};

struct Costs {
  std::vector<double> ns;  // one per sample
};

constexpr double kAgree_deg = 10.0;

// The standing before the walk: its samples, and per method (kMethods' order) those at which
// its heading was within kAgree_deg of spincal3d's.
struct Standing {
  double from_s = 0.0, to_s = 0.0;
  std::uint64_t samples = 0;
  std::vector<std::uint64_t> agree = std::vector<std::uint64_t>(kMethods.size(), 0);
};

// One sample's headings, in kMethods' order (spincal3d's first), into `st` when it falls in
// the standing.
void check_standing(double t_s, const std::vector<std::optional<double>>& headings, Standing& st) {
  if (t_s < st.from_s || t_s >= st.to_s) return;
  ++st.samples;
  const auto& ref = headings.front();
  for (std::size_t i = 1; i < headings.size(); ++i) {
    const auto& h = headings[i];
    st.agree[i] += ref && h && std::abs(core::wrap_pi(*h - *ref)) <= kAgree_deg * core::kDegToRad;
  }
}

// The run's recording as a rawlog: converted into `work` when the run reads another format.
pipeline::RunConfig with_rawlog(pipeline::RunConfig cfg, const std::filesystem::path& work) {
  if (cfg.input.source.empty()) return cfg;
  const auto rawlog = (work / (cfg.name + ".rawlog")).string();
  io::run_import(*cfg.input.importer, cfg.input.source, rawlog, cfg.input.import_options);
  cfg.input.rawlog = rawlog;
  cfg.input.find_side_files();
  return cfg;
}

// Every sample of the run through each method; returns the walk's samples and steps.
std::pair<std::uint64_t, std::uint64_t> replay(const pipeline::RunConfig& cfg,
                                               std::map<std::string, Costs>& costs,
                                               Standing& standing) {
  const Eigen::Matrix3d r = pdr::body_from_sensor(cfg.sensor.up_axis, cfg.sensor.forward_axis);
  const auto fp = pipeline::first_pass(cfg, r);
  std::vector<std::pair<std::string, std::unique_ptr<pdr::HeadingEstimator>>> methods;
  for (const auto a : kMethods) {
    auto built = pipeline::make_estimator(a, cfg, fp.calibrations);
    if (!built.estimator) throw std::runtime_error(name(a) + ": cannot run: " + built.error);
    methods.emplace_back(name(a), std::move(built.estimator));
  }
  const double walk_start_s = fp.calibrations.walk.walk_start_s;
  standing.from_s = fp.calibrations.walk.calibration_end_s;
  standing.to_s = walk_start_s;
  std::vector<std::optional<double>> headings(methods.size());
  pdr::StepDetector detector(cfg.step_detection, fp.rate_hz);
  io::ImuReader reader(cfg.input.rawlog, {cfg.input.sensor_label});
  pipeline::SampleChecks checks(cfg.input.rawlog);
  core::ImuSample raw;
  std::uint64_t samples = 0, steps = 0;
  double sink = 0.0;
  while (reader.next(raw)) {
    if (!checks.accept(raw)) continue;
    const auto s = pdr::to_body(raw, r);
    std::optional<pdr::StepEvent> step;
    if (s.has_acc) step = detector.update(s.t_s, s.acc_mps2.norm());
    if (step && step->t_s < walk_start_s) step.reset();
    const double length_m = step ? pdr::step_length_m(cfg.step_length, *step) : 0.0;
    ++samples;
    steps += step.has_value();
    for (std::size_t i = 0; i < methods.size(); ++i) {
      auto& [n, e] = methods[i];
      const auto t0 = Clock::now();
      e->update(s);
      headings[i] = e->heading_rad();
      if (step) e->on_step(step->t_s, length_m);
      costs[n].ns.push_back(std::chrono::duration<double, std::nano>(Clock::now() - t0).count());
      sink += headings[i].value_or(0.0);
    }
    check_standing(s.t_s, headings, standing);
  }
  if (sink == 42.0) std::cout << "";  // keeps the headings from being optimised away
  return {samples, steps};
}

}  // namespace

int main(int argc, char** argv) try {
  namespace fs = std::filesystem;
  const std::string batch =
      argc > 1 ? argv[1] : std::string(SPINPDR_SOURCE_DIR) + "/config_ini/real/ipin2023.ini";
  const auto spec = batch::load_batch(batch);
  const auto work =
      fs::temp_directory_path() / ("spinpdr-live-replay-" + std::to_string(::getpid()));
  fs::create_directories(work);
  std::map<std::string, Costs> costs;
  std::uint64_t samples = 0, steps = 0;
  std::vector<Standing> standings(spec.runs.size());
  for (std::size_t i = 0; i < spec.runs.size(); ++i) {
    const auto [n, k] = replay(with_rawlog(spec.runs[i].config, work), costs, standings[i]);
    samples += n;
    steps += k;
  }
  fs::remove_all(work);
  std::cout << "Replayed " << spec.runs.size() << " recordings of " << batch << ": " << samples
            << " samples, " << steps << " walking steps, each sample timed alone (the clock adds "
            << "about 20-40 ns to each figure)\n\n"
            << "| method | delay s | mean ns/sample | p99 ns | worst ns |\n"
            << "|---|---:|---:|---:|---:|\n";
  for (const auto a : kMethods) {
    const auto& v = costs[name(a)].ns;
    double sum = 0.0;
    for (const double x : v) sum += x;
    // Streaming estimators give one heading per sample, from the samples up to it, and have no
    // way to revise it later: its delay is 0 (metrics.json delay_s).
    std::printf(
        "| %s | 0 | %.0f | %.0f | %.0f |\n", name(a).c_str(), sum / static_cast<double>(v.size()),
        spinpdr::stats::quantile(v, 0.99).value_or(NAN), *std::max_element(v.begin(), v.end()));
  }
  std::printf(
      "\nStanding between the calibration's end and the walk's start: the share of the samples "
      "at which the heading is within %.0f deg of spincal3d's, the field where the phone is\n\n"
      "| run | standing s |",
      kAgree_deg);
  for (std::size_t m = 1; m < kMethods.size(); ++m)
    std::printf(" %s %% |", name(kMethods[m]).c_str());
  std::printf("\n|---|---:|");
  for (std::size_t m = 1; m < kMethods.size(); ++m) std::printf("---:|");
  std::printf("\n");
  for (std::size_t i = 0; i < spec.runs.size(); ++i) {
    const Standing& st = standings[i];
    std::printf("| %s | %.1f |", spec.runs[i].name.c_str(), st.to_s - st.from_s);
    for (std::size_t m = 1; m < kMethods.size(); ++m) {
      if (st.samples == 0)
        std::printf(" - |");
      else
        std::printf(" %.0f |",
                    100.0 * static_cast<double>(st.agree[m]) / static_cast<double>(st.samples));
    }
    std::printf("\n");
  }
  return 0;
} catch (const std::exception& e) {
  std::cerr << "live_replay: " << e.what() << "\n";
  return 1;
}
