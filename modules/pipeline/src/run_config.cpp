#include "spinpdr/pipeline/run_config.h"

#include <algorithm>
#include <filesystem>

#include "spinpdr/config/section.h"
#include "spinpdr/config/shown_text.h"
#include "spinpdr/io/import.h"
#include "spinpdr/pipeline/particle_stage.h"

namespace spinpdr::pipeline {
namespace {

// `<stem><suffix>` beside the rawlog when it exists, else empty.
std::string beside(const std::string& rawlog, const std::string& suffix) {
  namespace fs = std::filesystem;
  const fs::path p(rawlog);
  const fs::path candidate = p.parent_path() / (p.stem().string() + suffix);
  std::error_code ec;
  return fs::is_regular_file(candidate, ec) ? candidate.string() : std::string();
}

}  // namespace

InputParams InputParams::load(const config::Ini& ini) {
  InputParams p;
  config::Section s(ini, "input");
  const bool has_rawlog = s.get_path("rawlog", p.rawlog);
  const bool has_source = s.get_path("source", p.source);
  std::string importer;
  if (s.get_choice("importer", importer, io::import_format_names()))
    p.importer = io::parse_import_format(importer);
  s.get_path("import_config", p.import_config);
  const std::string where = ini.section_origin("input") + ": [input] ";
  if (has_rawlog == has_source)
    throw config::ConfigError(where + (has_rawlog
                                           ? "rawlog and source exclude each other"
                                           : "rawlog (or source with importer) is required"));
  if (has_source && !p.importer)
    throw config::ConfigError(where + "source needs importer = " + [] {
      std::string all;
      for (const auto& n : io::import_format_names()) all += (all.empty() ? "" : "|") + n;
      return all;
    }());
  if (!has_source && (p.importer || !p.import_config.empty()))
    throw config::ConfigError(where + "importer and import_config go with source");
  if (!p.import_config.empty())
    p.import_options = io::load_import_options(config::Ini::load(p.import_config));
  s.get_path("ground_truth", p.ground_truth);
  s.get_path("true_steps", p.true_steps);
  s.get_path("waypoints", p.waypoints);
  s.get_path("pressure", p.pressure);
  s.get("sensor_label", p.sensor_label);
  s.get("true_distance_m", p.true_distance_m, 0.0, 1e7);
  s.finish();
  if (has_rawlog) p.find_side_files();
  return p;
}

void InputParams::find_side_files() {
  if (ground_truth.empty()) ground_truth = beside(rawlog, "_gt.txt");
  if (true_steps.empty()) true_steps = beside(rawlog, "_steps.txt");
  if (waypoints.empty()) waypoints = beside(rawlog, "_waypoints.txt");
  if (pressure.empty()) pressure = beside(rawlog, "_pressure.txt");
}

namespace {

config::Choices<Algorithm> algorithm_choices() {
  config::Choices<Algorithm> c;
  for (const auto& a : algorithm_table()) c.emplace_back(a.name, a.id);
  return c;
}

std::vector<std::string> algorithm_names() {
  std::vector<std::string> names;
  for (const auto& a : algorithm_table()) names.push_back(a.name);
  return names;
}

}  // namespace

HeadingParams HeadingParams::load(const config::Ini& ini) {
  HeadingParams p;
  config::Section s(ini, "heading");
  std::vector<std::string> names;  // the defaults, for the key reference
  for (const auto a : p.algorithms) names.push_back(name(a));
  const bool listed = s.get_list("algorithms", names);
  s.get_choice("reference", p.reference, algorithm_choices());
  s.finish();
  // The reference is compared with sample by sample, and a batch method's heading is known
  // only at the end of the walk.
  if (info(p.reference).batch)
    throw config::ConfigError(ini.find("heading", "reference")->origin +
                              ": [heading] reference: " + name(p.reference) +
                              " is a batch method and cannot be the reference; use fused or "
                              "spincal3d");
  if (!listed) return p;
  const auto* v = ini.find("heading", "algorithms");
  const auto known = algorithm_names();
  p.algorithms.clear();
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto& a = names[i];
    const auto it = std::find(known.begin(), known.end(), a);
    if (it == known.end()) {
      throw config::ConfigError(v->origin + ": [heading] algorithms: unknown algorithm '" +
                                config::shown_text(a) + "'" + config::choice_hint(a, known));
    }
    if (std::find(names.begin(), names.begin() + i, a) != names.begin() + i)
      throw config::ConfigError(v->origin + ": [heading] algorithms: '" + config::shown_text(a) +
                                "' listed twice");
    p.algorithms.push_back(algorithm_table()[static_cast<std::size_t>(it - known.begin())].id);
  }
  return p;
}

OutputParams OutputParams::load(const config::Ini& ini) {
  OutputParams p;
  config::Section s(ini, "output");
  s.get("sample_rate_hz", p.sample_rate_hz, 0.0, 1e6);
  s.get("step_signal_walk_s", p.step_signal_walk_s, 0.0, 1e9);
  s.finish();
  return p;
}

EvaluationParams EvaluationParams::load(const config::Ini& ini) {
  static const config::Choices<ClosedWalk> kClosed = {
      {"auto", ClosedWalk::automatic}, {"true", ClosedWalk::yes}, {"false", ClosedWalk::no}};
  EvaluationParams p;
  config::Section s(ini, "evaluation");
  s.get_choice("closed", p.closed, kClosed);
  s.finish();
  return p;
}

const std::vector<std::string>& known_sections() {
  static const std::vector<std::string> names = {"input",           "sensor",  "step_detection",
                                                 "step_length",     "heading", "spin_calibration",
                                                 "madgwick",        "mahony",  "heuristic",
                                                 "spincal3d",       "fused",   "walk_start",
                                                 "smoothed",        "gridded", "render",
                                                 "particle_filter", "perturb", "output",
                                                 "evaluation",      "floors",  "live"};
  return names;
}

RunConfig RunConfig::load(const config::Ini& ini) {
  ini.check_sections(known_sections());
  RunConfig c;
  c.input = InputParams::load(ini);
  c.sensor = pdr::SensorParams::load(ini);
  c.step_detection = pdr::StepDetectionParams::load(ini);
  c.step_length = pdr::StepLengthParams::load(ini);
  c.heading = HeadingParams::load(ini);
  c.spin_calibration = magcal::SpinDetectionParams::load(ini);
  c.walk_start = pdr::WalkStartParams::load(ini);
  c.heuristic = pdr::HeuristicParams::load(ini);
  c.madgwick = pdr::MadgwickParams::load(ini);
  c.mahony = pdr::MahonyParams::load(ini);
  c.spincal3d = pdr::Spincal3dParams::load(ini);
  c.fused = pdr::FusedParams::load(ini);
  c.smoothed = pdr::SmoothedParams::load(ini);
  c.gridded = pdr::GridParams::load(ini);
  c.live = pdr::LiveParams::load(ini);
  c.output = OutputParams::load(ini);
  c.evaluation = EvaluationParams::load(ini);
  c.floors = pdr::FloorParams::load(ini);
  c.particle_filter = mapmatch::FilterParams::load(ini);
  c.perturb = mapmatch::PerturbParams::load(ini);
  check_particle_filter(c, ini);
  c.name = std::filesystem::path(c.input.source.empty() ? c.input.rawlog : c.input.source)
               .stem()
               .string();
  return c;
}

}  // namespace spinpdr::pipeline
