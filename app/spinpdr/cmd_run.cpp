#include <filesystem>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "commands.h"
#include "spinpdr/config/ini.h"
#include "spinpdr/pipeline/run.h"

namespace spinpdr::app {
namespace {

struct RunArgs {
  std::string config;
  std::string out = "out";
  bool quiet = false;
};

std::string cell(const nlohmann::ordered_json& v, int precision) {
  if (v.is_null()) return "-";
  std::ostringstream o;
  o << std::fixed << std::setprecision(precision) << v.get<double>();
  return o.str();
}

void print_summary(const pipeline::RunOutcome& r) {
  const auto& m = r.metrics;
  std::cout << "run " << m["run"].get<std::string>() << ": " << m["samples"] << " samples, "
            << m["steps"]["detected"] << " steps";
  if (!m["steps"]["true"].is_null()) std::cout << " (true " << m["steps"]["true"] << ")";
  std::cout << "; outputs in " << r.out_dir << "\n";
  std::cout << "  " << std::left << std::setw(12) << "algorithm" << std::right << std::setw(12)
            << "distance_m" << std::setw(11) << "closure_m" << std::setw(11) << "closure_%"
            << std::setw(9) << "ate_m" << std::setw(10) << "final_m"
            << "  status\n";
  for (const auto& [name, a] : m["algorithms"].items()) {
    std::cout << "  " << std::left << std::setw(12) << name << std::right << std::setw(12)
              << cell(a["distance_m"], 2) << std::setw(11) << cell(a["closure_error_m"], 2)
              << std::setw(11) << cell(a["closure_pct"], 2) << std::setw(9)
              << cell(a["ate_rmse_m"], 2) << std::setw(10) << cell(a["final_error_m"], 2) << "  "
              << a["status"].get<std::string>() << "\n";
  }
}

int run_command(const RunArgs& args) {
  try {
    const auto ini = config::Ini::load(args.config);
    const auto cfg = pipeline::RunConfig::load(ini);
    const auto outcome = pipeline::run(cfg, args.out);
    for (const auto& w : outcome.warnings) std::cerr << "spinpdr run: warning: " << w << "\n";
    if (!args.quiet) print_summary(outcome);
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "spinpdr run: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

Action add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  auto* cmd = app.add_subcommand("run", "Dead-reckon a walk with every configured heading method");
  cmd->add_option("config", args->config, "Run INI file (see config_ini/demo.ini)")->required();
  cmd->add_option("--out", args->out, "Output folder; each run writes OUT/<run name>/")
      ->capture_default_str();
  cmd->add_flag("--quiet", args->quiet, "Print warnings and errors only");
  cmd->footer(
      "Writes per run: track_<algo>.txt (t x y phi per step) and .tum, heading_<algo>.txt\n"
      "(t psi per IMU sample), steps.csv and metrics.json. An algorithm that cannot run on the\n"
      "recording (no spin found, no magnetometer) is reported with status \"error\" and the run\n"
      "still succeeds. Exit status: 0, or 1 when the INI or the rawlog cannot be used.");
  return [args] { return run_command(*args); };
}

}  // namespace spinpdr::app
