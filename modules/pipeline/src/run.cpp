#include "spinpdr/pipeline/run.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <memory>

#include "sample_feed.h"
#include "spinpdr/core/errors.h"
#include "spinpdr/eval/metrics.h"
#include "spinpdr/io/import.h"
#include "spinpdr/io/imu_reader.h"
#include "spinpdr/pdr/gravity_axis.h"
#include "spinpdr/pdr/step_detector.h"
#include "spinpdr/pipeline/calibration.h"
#include "spinpdr/pipeline/outputs.h"
#include "spinpdr/pipeline/sample_checks.h"

namespace spinpdr::pipeline {
namespace {

// Everything the first pass learns: the clock, the rate, the calibrations, the walk start.
struct FirstPass {
  double t0_s = 0.0;
  double rate_hz = 0.0;
  std::uint64_t samples = 0;
  Calibrations calibrations;
  std::optional<pdr::GravityAxis> gravity;  ///< where gravity lay on average, if known
};

// The step detector over the first pass's accelerometer, for the walk start.
std::vector<double> first_pass_steps(const RunConfig& cfg, double rate_hz,
                                     const std::vector<std::pair<double, double>>& acc_norms) {
  pdr::StepDetector detector(cfg.step_detection, rate_hz);
  std::vector<double> steps;
  for (const auto& [t, a] : acc_norms)
    if (const auto e = detector.update(t, a)) steps.push_back(e->t_s);
  return steps;
}

FirstPass first_pass(const RunConfig& cfg, const Eigen::Matrix3d& body_from_sensor) {
  io::ImuReader reader(cfg.input.rawlog, {cfg.input.sensor_label});
  FirstPass fp;
  SpinData data;
  MotionData motion;
  std::vector<std::pair<double, double>> acc_norms;
  SampleChecks checks(cfg.input.rawlog);
  pdr::GravityAxisCheck gravity(first_pass_gravity_params());
  core::ImuSample s;
  std::vector<double> dts;
  double last_t = 0.0;
  while (reader.next(s)) {
    if (!checks.accept(s)) continue;
    if (fp.samples == 0) fp.t0_s = s.t_s;
    if (fp.samples > 0 && dts.size() < 500) dts.push_back(s.t_s - last_t);
    last_t = s.t_s;
    ++fp.samples;
    if (s.t_s - fp.t0_s > kSpinSearch_s) break;
    gravity.update(s);
    const auto b = pdr::to_body(s, body_from_sensor);
    if (b.has_acc) acc_norms.emplace_back(b.t_s, b.acc_mps2.norm());
    if (!b.has_gyr || !b.has_mag) continue;
    data.t_s.push_back(b.t_s);
    data.yaw_rate_radps.push_back(b.gyr_radps.z());
    data.mag_uT.emplace_back(b.mag_uT.x(), b.mag_uT.y());
    if (!b.has_acc) continue;
    motion.t_s.push_back(b.t_s);
    motion.gyr_radps.push_back(b.gyr_radps);
    motion.acc_mps2.push_back(b.acc_mps2);
    motion.mag_uT.push_back(b.mag_uT);
  }
  if (fp.samples == 0) throw core::IoError(cfg.input.rawlog, reader.no_imu_problem());
  if (dts.empty()) throw core::IoError(cfg.input.rawlog, "only one usable IMU sample");
  std::nth_element(dts.begin(), dts.begin() + dts.size() / 2, dts.end());
  fp.rate_hz = 1.0 / dts[dts.size() / 2];
  fp.gravity = gravity.result();
  Calibrations& c = fp.calibrations;
  c.spin = calibrate_spin(data, fp.t0_s, cfg.spin_calibration);
  c.walk = find_walk_windows(motion, c.spin, first_pass_steps(cfg, fp.rate_hz, acc_norms), fp.t0_s,
                             cfg.spincal3d, cfg.walk_start);
  c.field = calibrate_field_3d(motion, c.spin, c.walk, fp.t0_s, cfg.spincal3d);
  return fp;
}

// The algorithms of the run that a tilted sensor biases, for the axes warning.
std::vector<std::string> level_algorithms(const RunConfig& cfg) {
  std::vector<std::string> names;
  for (const auto a : cfg.heading.algorithms)
    if (info(a).assumes_level) names.push_back(name(a));
  return names;
}

// Converts [input] source into `<out_dir>/<name>.rawlog` unless that file is newer than the
// source and the import configuration: one INI goes from the recording to the report, and a
// second run does not convert again.
void import_source(RunConfig& cfg, const std::string& out_dir, std::vector<std::string>& notes) {
  namespace fs = std::filesystem;
  const std::string rawlog = (fs::path(out_dir) / (cfg.name + ".rawlog")).string();
  std::error_code ec;
  const auto cached = fs::last_write_time(rawlog, ec);
  bool fresh = !ec && fs::last_write_time(cfg.input.source, ec) <= cached && !ec;
  if (fresh && !cfg.input.import_config.empty())
    fresh = fs::last_write_time(cfg.input.import_config, ec) <= cached && !ec;
  if (!fresh) {
    const auto report =
        io::run_import(*cfg.input.importer, cfg.input.source, rawlog, cfg.input.import_options);
    for (const auto& w : io::issue_warnings(report)) notes.push_back(w);
    for (const auto& w : report.warnings) notes.push_back(cfg.input.source + ": " + w);
  }
  cfg.input.rawlog = rawlog;
  cfg.input.find_side_files();
}

}  // namespace

RunOutcome run(const RunConfig& config, const std::string& out_root) {
  RunOutcome outcome;
  outcome.out_dir = (std::filesystem::path(out_root) / config.name).string();
  std::error_code ec;
  std::filesystem::create_directories(outcome.out_dir, ec);
  if (ec) throw core::IoError(outcome.out_dir, "cannot create the output folder: " + ec.message());
  RunConfig cfg = config;
  if (!cfg.input.source.empty()) import_source(cfg, outcome.out_dir, outcome.warnings);

  const Eigen::Matrix3d r = pdr::body_from_sensor(cfg.sensor.up_axis, cfg.sensor.forward_axis);
  // The second pass reads on a thread of its own (decoding the rawlog was a quarter of a
  // run), from now on, while the first pass reads the start again; the writer sees the same
  // samples in the same order as from a plain loop.
  SampleFeed feed(cfg.input.rawlog, cfg.input.sensor_label, r);
  const FirstPass fp = first_pass(cfg, r);

  // Wrong axes give plausible-looking nonsense (no spin, a tilted field): said before anything.
  if (fp.gravity)
    if (const auto w = pdr::axes_warning(*fp.gravity, cfg.sensor, level_algorithms(cfg)))
      outcome.warnings.push_back(cfg.name + ": " + *w);
  if (!fp.calibrations.spin.warning.empty())
    outcome.warnings.push_back(cfg.name + ": " + fp.calibrations.spin.warning);
  if (!fp.calibrations.field.warning.empty())
    outcome.warnings.push_back(cfg.name + ": " + fp.calibrations.field.warning);
  RunWriter writer(cfg, outcome.out_dir, fp.calibrations, fp.rate_hz);
  for (std::vector<pdr::BodySample> batch; feed.next_batch(batch);)
    for (const auto& b : batch) writer.add(b);
  for (const auto& w : feed.warnings()) outcome.warnings.push_back(w);
  outcome.metrics = writer.finish(fp.t0_s, outcome.warnings);
  outcome.steps = writer.step_events();
  if (writer.waypoints()) outcome.waypoints = *writer.waypoints();
  return outcome;
}

}  // namespace spinpdr::pipeline
