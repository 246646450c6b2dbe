// spinpdr: pedestrian dead reckoning from MRPT rawlogs. The subcommands live in cmd_*.cpp;
// this file only wires them to the command line.
#include <mrpt/system/os.h>

#include <iostream>
#include <map>
#include <string>
#include <vector>

#include "commands.h"
#include "spinpdr/config/ini.h"
#include "spinpdr/config/shown_text.h"

int main(int argc, char** argv) {
  CLI::App app{
      "spinpdr: pedestrian dead reckoning from MRPT rawlogs of body-worn IMU data, with\n"
      "spin-calibrated magnetometer heading. Run 'spinpdr <subcommand> --help' for details.",
      "spinpdr"};
  app.set_version_flag("--version", std::string("spinpdr ") + SPINPDR_VERSION + " (" +
                                        mrpt::system::MRPT_getVersion() + ")");
  app.require_subcommand(1);
  std::map<std::string, spinpdr::app::Action> actions;
  actions["info"] = spinpdr::app::add_info_command(app);
  actions["fit-steps"] = spinpdr::app::add_fit_steps_command(app);
  actions["import"] = spinpdr::app::add_import_command(app);
  actions["keys"] = spinpdr::app::add_keys_command(app);
  actions["map"] = spinpdr::app::add_map_command(app);
  actions["merge"] = spinpdr::app::add_merge_command(app);
  actions["report"] = spinpdr::app::add_report_command(app);
  actions["run"] = spinpdr::app::add_run_command(app);
  actions["sim"] = spinpdr::app::add_sim_command(app);

  const std::vector<std::string> args(argv + (argc > 0 ? 1 : 0), argv + argc);
  // Without arguments the list of subcommands is what a new user needs.
  if (args.empty()) {
    std::cerr << "spinpdr: a subcommand is required\n\n" << app.help();
    return 2;
  }
  // CLI11 would report a mistyped subcommand as "a subcommand is required": name it instead.
  if (args[0][0] != '-' && actions.count(args[0]) == 0) {
    std::vector<std::string> names;
    for (const auto& a : actions) names.push_back(a.first);
    const auto near = spinpdr::config::nearest_name(args[0], names);
    std::cerr << "spinpdr: unknown subcommand '" << spinpdr::config::shown_text(args[0]) << "'"
              << (near.empty() ? "" : " (did you mean '" + near + "'?)") << "\n"
              << spinpdr::app::help_hint("") << "\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // Usage errors exit 2, as POSIX tools do.
    return spinpdr::app::report_usage_error(app, e, args);
  }
  for (const auto* sub : app.get_subcommands()) return actions.at(sub->get_name())();
  return 2;
}
