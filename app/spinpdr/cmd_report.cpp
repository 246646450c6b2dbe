#include <iostream>
#include <memory>
#include <string>

#include "commands.h"
#include "spinpdr/config/ini.h"
#include "spinpdr/report/report.h"

namespace spinpdr::app {
namespace {

struct ReportArgs {
  std::string out_dir;
  std::string config;
};

int report_command(const ReportArgs& args) {
  try {
    render::RenderOptions options;
    if (!args.config.empty()) {
      const auto ini = config::Ini::load(args.config);
      ini.check_sections({"render"});
      options = render::RenderOptions::load(ini);
    }
    const auto result = report::write_report(args.out_dir, options);
    for (const auto& w : result.warnings) std::cerr << "spinpdr report: warning: " << w << "\n";
    std::cout << args.out_dir << "/report.html: " << result.runs_ok << " run(s), "
              << result.runs_failed << " failed, " << result.figures.size() << " figure(s)\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "spinpdr report: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

Action add_report_command(CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  auto* cmd = app.add_subcommand("report", "(Re)build the figures and report of an output folder");
  cmd->footer(
      "Reads OUTDIR/summary.json (or every OUTDIR/*/metrics.json when there is none), renders\n"
      "each run's figures into OUTDIR/<run>/fig_*.png and writes OUTDIR/report.md and a\n"
      "self-contained OUTDIR/report.html (figures embedded; open it in any browser). The\n"
      "[render] section of --config sets the size (width_px, height_px) and which figures\n"
      "(figures = map, heading, steps, spin, particles). Exit status 1 when OUTDIR or its\n"
      "summary cannot be read.");
  cmd->add_option("outdir", args->out_dir, "Output folder of `spinpdr run`")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--config", args->config, "INI file with a [render] section")
      ->check(CLI::ExistingFile);
  return [args] { return report_command(*args); };
}

}  // namespace spinpdr::app
