#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "commands.h"
#include "spinpdr/core/errors.h"
#include "spinpdr/io/imu_reader.h"
#include "spinpdr/io/rawlog_info.h"
#include "spinpdr/pdr/gravity_axis.h"
#include "spinpdr/pipeline/calibration.h"

namespace spinpdr::app {
namespace {

struct InfoArgs {
  std::vector<std::string> files;
  bool json = false;
  io::InfoOptions options;
};

// A second pass over the first IMU stream, stopped after the span a run's first pass averages
// over, so that both see the same direction.
std::optional<pdr::GravityAxis> find_gravity_axis(const std::string& file) {
  io::ImuReader reader(file);
  pdr::GravityAxisCheck check(pipeline::first_pass_gravity_params());
  core::ImuSample s;
  while (!check.done() && reader.next(s)) check.update(s);
  return check.result();
}

std::string gravity_line(const std::optional<pdr::GravityAxis>& g) {
  if (!g) return "  gravity axis: too few accelerometer samples\n";
  if (g->direction_spread_deg > pdr::kSteadyDirectionSpread_deg)
    return "  gravity axis: none steady (the direction spreads by " +
           std::to_string(static_cast<int>(g->direction_spread_deg)) +
           " deg: the sensor turned over)\n";
  return "  gravity axis: " + pdr::describe_gravity_axis(*g) + "\n";
}

nlohmann::json gravity_json(const std::optional<pdr::GravityAxis>& g) {
  if (!g) return nullptr;
  return {{"axis", g->nearest_axis},
          {"off_axis_deg", g->off_nearest_deg},
          {"up_sensor", {g->up_sensor.x(), g->up_sensor.y(), g->up_sensor.z()}},
          {"mean_norm_mps2", g->mean_norm_mps2},
          {"direction_spread_deg", g->direction_spread_deg},
          {"t_s", g->t_s},
          {"duration_s", g->duration_s},
          {"samples", g->samples}};
}

int run_info(const InfoArgs& args) {
  int exit_code = 0;
  nlohmann::json all = nlohmann::json::array();
  for (const auto& file : args.files) {
    try {
      const auto summary = io::summarize_rawlog(file, args.options);
      if (summary.damage) std::cerr << "spinpdr info: warning: " << *summary.damage << "\n";
      const bool has_imu = summary.imu_observations() > 0;
      const auto gravity = has_imu ? find_gravity_axis(file) : std::nullopt;
      if (args.json) {
        all.push_back(io::summary_to_json(summary));
        all.back()["gravity_axis"] = gravity_json(gravity);
      } else {
        std::cout << io::format_summary(summary, args.options);
        if (has_imu) std::cout << gravity_line(gravity);
      }
    } catch (const std::exception& e) {
      std::cerr << "spinpdr info: error: " << e.what() << "\n";
      if (args.json) all.push_back({{"file", file}, {"error", e.what()}});
      exit_code = 1;
    }
  }
  if (args.json) std::cout << all.dump(2) << "\n";
  return exit_code;
}

}  // namespace

Action add_info_command(CLI::App& app) {
  auto args = std::make_shared<InfoArgs>();
  auto* cmd = app.add_subcommand("info", "Summarise what rawlogs hold (counts, rates, gaps)");
  cmd->footer(
      "Per observation class and sensor label: count, time span, mean rate, time gaps and\n"
      "non-increasing timestamps; the IMU fields present; the signed sensor axis gravity lies\n"
      "along in the first still second of the first IMU stream (the [sensor] up_axis it implies;\n"
      "the time is from that stream's first sample). A truncated or damaged file is read up to\n"
      "the damage, with a warning naming the last good object. Exit status: 0, or 1 when a file\n"
      "cannot be read at all (missing, not a rawlog); the other files are still read.");
  cmd->add_option("files", args->files, "Rawlog files (.rawlog, gzip or plain)")->required();
  cmd->add_flag("--json", args->json, "Print one JSON array with an object per file");
  cmd->add_option("--gap", args->options.gap_threshold_s,
                  "A step between timestamps longer than this is a gap [s]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  return [args] { return run_info(*args); };
}

}  // namespace spinpdr::app
