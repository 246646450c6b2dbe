// spinpdr: pedestrian dead reckoning from MRPT rawlogs. The subcommands live in cmd_*.cpp;
// this file only wires them to the command line.
#include <mrpt/system/os.h>

#include <iostream>
#include <map>
#include <string>

#include "commands.h"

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
  actions["map"] = spinpdr::app::add_map_command(app);
  actions["merge"] = spinpdr::app::add_merge_command(app);
  actions["report"] = spinpdr::app::add_report_command(app);
  actions["run"] = spinpdr::app::add_run_command(app);
  actions["sim"] = spinpdr::app::add_sim_command(app);

  // CLI11 would report a mistyped subcommand as "a subcommand is required": name it instead.
  if (argc > 1 && argv[1][0] != '-' && actions.count(argv[1]) == 0) {
    std::cerr << "spinpdr: unknown subcommand '" << argv[1] << "'\n\n" << app.help();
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
    // Usage errors exit 2, as POSIX tools do, with the usage of what was being parsed.
    std::cerr << "spinpdr: " << e.what() << "\n\n";
    const CLI::App* context = &app;
    for (const auto* sub : app.get_subcommands()) context = sub;
    std::cerr << (context == &app ? app.help() : context->help(app.get_name()));
    return 2;
  }
  for (const auto* sub : app.get_subcommands()) return actions.at(sub->get_name())();
  return 2;
}
