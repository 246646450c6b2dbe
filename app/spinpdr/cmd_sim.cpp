#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "commands.h"
#include "spinpdr/batch/batch_config.h"
#include "spinpdr/config/ini.h"
#include "spinpdr/sim/scenario.h"
#include "spinpdr/study/simulation.h"

namespace spinpdr::app {
namespace {

struct SimArgs {
  std::string scenario;
  std::string prefix;
  std::uint64_t seed = 0;
  bool seed_given = false;
  std::vector<std::string> overrides;  // section.key=value
  study::SimOptions options;
};

int run_sim(const SimArgs& args) {
  try {
    auto ini = config::Ini::load(args.scenario);
    batch::apply_sets(ini, args.overrides);
    auto scenario = sim::load_scenario(ini);
    if (args.seed_given) scenario.seed = args.seed;
    create_output_folder(args.prefix);
    const auto t0 = std::chrono::steady_clock::now();
    const auto report = study::write_simulation(scenario, args.prefix, args.options);
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto& m = report.meta;
    std::ostringstream o;
    o << std::fixed << std::setprecision(1);
    o << "spinpdr sim: " << report.samples << " samples ("
      << m["end_time_s"].get<double>() - m["start_time_s"].get<double>() << " s at "
      << m["rate_hz"].get<double>() << " Hz, " << report.dropped << " dropped), "
      << m["steps"].get<std::size_t>() << " steps over " << m["distance_m"].get<double>() << " m, "
      << m["turns"].get<int>() << " turns, seed " << scenario.seed << ", in "
      << std::setprecision(2) << elapsed << " s\n";
    for (const auto* f : {&report.files.rawlog, &report.files.ground_truth, &report.files.steps,
                          &report.files.meta})
      o << "  wrote " << *f << "\n";
    std::cout << o.str();
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "spinpdr sim: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

Action add_sim_command(CLI::App& app) {
  auto args = std::make_shared<SimArgs>();
  auto* cmd = app.add_subcommand("sim", "Simulate a chest-worn walker: IMU rawlog + ground truth");
  cmd->footer(
      "Writes PREFIX.rawlog (one CObservationIMU per sample: accelerometer, gyroscope,\n"
      "magnetometer), PREFIX_gt.txt (t x y phi per sample), PREFIX_steps.txt (true heel\n"
      "strikes with step lengths) and PREFIX_meta.json (distance, steps, spin window, hard and\n"
      "soft iron, seed, ...). The scenario keys are documented in\n"
      "config_ini/scenarios/paper_loop150.ini. The same scenario and seed give byte-identical\n"
      "files. Exit status: 0, 1 for a bad scenario or an unwritable output, 2 for usage.");
  cmd->add_option("scenario", args->scenario, "Scenario INI file")->required();
  cmd->add_option("--out", args->prefix, "Output prefix (PREFIX.rawlog, PREFIX_gt.txt, ...)")
      ->required();
  cmd->add_option_function<std::uint64_t>(
      "--seed", [args](std::uint64_t s) { args->seed = s, args->seed_given = true; },
      "Random seed (overrides [scenario] seed)");
  cmd->add_option("--set", args->overrides,
                  "Override a scenario key: section.key=value (repeat --set for more)")
      ->allow_extra_args(false);
  cmd->add_option("--gzip-level", args->options.gzip_level, "Rawlog compression, 1 fast .. 9 small")
      ->capture_default_str()
      ->check(CLI::Range(1, 9));
  cmd->add_option("--label", args->options.sensor_label, "sensorLabel of the IMU observations")
      ->capture_default_str();
  return [args] { return run_sim(*args); };
}

}  // namespace spinpdr::app
