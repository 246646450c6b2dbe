// Usage errors: one line saying what is wrong and one pointing at the help, which is long
// enough to scroll the error out of sight if printed with it.
#include <algorithm>
#include <iostream>
#include <string>
#include <vector>

#include "commands.h"
#include "spinpdr/config/ini.h"
#include "spinpdr/config/shown_text.h"

namespace spinpdr::app {
namespace {

// The long option names of `cmd` and of the commands above it, without their dashes.
std::vector<std::string> long_option_names(const CLI::App& cmd) {
  std::vector<std::string> names;
  for (const CLI::App* a = &cmd; a != nullptr; a = a->get_parent())
    for (const auto* opt : a->get_options())
      for (const auto& name : opt->get_lnames()) names.push_back(name);
  return names;
}

// The subcommand whose arguments were being parsed, or `app` itself.
const CLI::App& parse_context(const CLI::App& app) {
  const CLI::App* context = &app;
  for (const auto* sub : app.get_subcommands()) context = sub;
  return *context;
}

}  // namespace

std::string help_hint(const std::string& subcommand) {
  return subcommand.empty() ? "run 'spinpdr --help' for the subcommands"
                            : "run 'spinpdr " + subcommand + " --help' for the options";
}

std::string unknown_option_message(const CLI::App& cmd, const std::vector<std::string>& args) {
  const auto known = long_option_names(cmd);
  for (const auto& arg : args) {
    if (arg == "--") break;
    if (arg.size() < 3 || arg.compare(0, 2, "--") != 0) continue;
    const std::string name = arg.substr(2, arg.find('=') - 2);
    if (std::find(known.begin(), known.end(), name) != known.end()) continue;
    const auto near = config::nearest_name(name, known);
    return "unknown option '--" + config::shown_text(name) + "'" +
           (near.empty() ? "" : " (did you mean '--" + near + "'?)");
  }
  return {};
}

int report_usage_error(const CLI::App& app, const CLI::ParseError& e,
                       const std::vector<std::string>& args) {
  const CLI::App& context = parse_context(app);
  const std::string sub = &context == &app ? "" : context.get_name();
  // CLI11 checks required arguments before unknown ones: "--out is required" for `--outt x`
  // hides the typo, which is the thing to fix.
  std::string what = unknown_option_message(context, args);
  if (what.empty()) what = e.what();
  std::cerr << "spinpdr" << (sub.empty() ? "" : " " + sub) << ": " << what << "\n"
            << help_hint(sub) << "\n";
  return 2;
}

}  // namespace spinpdr::app
