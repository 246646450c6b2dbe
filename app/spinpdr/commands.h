#pragma once
#include <CLI/CLI.hpp>

#include <functional>
#include <string>
#include <vector>

namespace spinpdr::app {

/// A subcommand registers its options on `app` and returns the action to run once parsed; the
/// action's return value is the process exit code.
using Action = std::function<int()>;

Action add_info_command(CLI::App& app);
Action add_map_command(CLI::App& app);
Action add_fit_steps_command(CLI::App& app);
Action add_import_command(CLI::App& app);
Action add_keys_command(CLI::App& app);
Action add_merge_command(CLI::App& app);
Action add_report_command(CLI::App& app);
Action add_run_command(CLI::App& app);
Action add_sim_command(CLI::App& app);

/// The line a usage error ends with: "run 'spinpdr SUB --help' for the options" (or, with no
/// subcommand, the pointer to the list of subcommands).
std::string help_hint(const std::string& subcommand);
/// "unknown option '--outt' (did you mean '--out'?)" for the first long option in `args` that
/// neither `cmd` nor a command above it has; empty when every one is known.
std::string unknown_option_message(const CLI::App& cmd, const std::vector<std::string>& args);
/// Prints a CLI11 parse error of `app` (args: the command line after the program name) as two
/// lines on stderr, the problem and help_hint(), and returns the exit status of a usage error, 2.
int report_usage_error(const CLI::App& app, const CLI::ParseError& e,
                       const std::vector<std::string>& args);

/// Creates the folders above an output file or prefix (throws, naming the folder, if it cannot).
void create_output_folder(const std::string& path);

}  // namespace spinpdr::app
