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
#include "spinpdr/pipeline/first_pass.h"
#include "spinpdr/pipeline/outputs.h"
#include "spinpdr/pipeline/sample_checks.h"

namespace spinpdr::pipeline {
namespace {

// The algorithms of the run that a tilted sensor biases, for the axes warning.
std::vector<std::string> level_algorithms(const RunConfig& cfg) {
  std::vector<std::string> names;
  for (const auto a : cfg.heading.algorithms)
    if (info(a).assumes_level) names.push_back(name(a));
  return names;
}

// Every algorithm a tilted sensor does not bias, for the same warning's remedy.
std::vector<std::string> tilt_compensated() {
  std::vector<std::string> names;
  for (const auto& a : algorithm_table())
    if (a.compensates_tilt) names.push_back(a.name);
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
    if (const auto w =
            pdr::axes_warning(*fp.gravity, cfg.sensor, level_algorithms(cfg), tilt_compensated()))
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
