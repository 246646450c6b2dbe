#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "commands.h"
#include "spinpdr/core/errors.h"
#include "spinpdr/io/rawlog_info.h"

namespace spinpdr::app {
namespace {

struct InfoArgs {
  std::vector<std::string> files;
  bool json = false;
  io::InfoOptions options;
};

int run_info(const InfoArgs& args) {
  int exit_code = 0;
  nlohmann::json all = nlohmann::json::array();
  for (const auto& file : args.files) {
    try {
      const auto summary = io::summarize_rawlog(file, args.options);
      if (summary.damage) std::cerr << "spinpdr info: warning: " << *summary.damage << "\n";
      if (args.json) {
        all.push_back(io::summary_to_json(summary));
      } else {
        std::cout << io::format_summary(summary, args.options);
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
      "non-increasing timestamps; the IMU fields present. A truncated or damaged file is read\n"
      "up to the damage, with a warning naming the last good object. Exit status: 0, or 1 when\n"
      "a file cannot be read at all (missing, not a rawlog); the other files are still read.");
  cmd->add_option("files", args->files, "Rawlog files (.rawlog, gzip or plain)")->required();
  cmd->add_flag("--json", args->json, "Print one JSON array with an object per file");
  cmd->add_option("--gap", args->options.gap_threshold_s,
                  "A step between timestamps longer than this is a gap [s]")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  return [args] { return run_info(*args); };
}

}  // namespace spinpdr::app
