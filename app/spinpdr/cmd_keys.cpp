#include <algorithm>
#include <iostream>
#include <memory>
#include <string>

#include "commands.h"
#include "spinpdr/reference/ini_reference.h"

namespace spinpdr::app {
namespace {

struct KeysArgs {
  bool markdown = false;
  std::string section;  ///< only this section; empty: every one
};

int keys_command(const KeysArgs& args) {
  auto keys = reference::ini_keys();
  if (!args.section.empty()) {
    keys.erase(std::remove_if(keys.begin(), keys.end(),
                              [&](const auto& k) { return k.key.section != args.section; }),
               keys.end());
    if (keys.empty()) {
      std::cerr << "spinpdr keys: error: no section [" << args.section << "]\n";
      return 1;
    }
  }
  if (args.markdown) {
    std::cout << reference::ini_reference_markdown(keys);
    return 0;
  }
  for (const auto& k : keys) {
    std::cout << reference::kind_name(k.kind) << "  [" << k.key.section << "] " << k.key.key
              << " = " << k.key.default_text;
    if (!k.key.range.empty()) std::cout << "    ; " << k.key.range;
    if (!k.unit.empty()) std::cout << (k.key.range.empty() ? "    ; " : ", ") << k.unit;
    std::cout << "\n";
  }
  return 0;
}

}  // namespace

Action add_keys_command(CLI::App& app) {
  auto args = std::make_shared<KeysArgs>();
  auto* cmd = app.add_subcommand("keys", "List every INI key with its default, range and unit");
  cmd->footer(
      "One line per key: the kind of INI file (run, import, scenario, map), [section] key =\n"
      "default, and its range and unit. The defaults are the code's own: every key a run's\n"
      "INI leaves out takes the value shown here. --markdown writes docs/ini-reference.md\n"
      "(with each key's meaning).");
  cmd->add_flag("--markdown", args->markdown, "The Markdown reference, with meanings");
  cmd->add_option("--section", args->section, "Only the keys of this section (e.g. fused)");
  return [args] { return keys_command(*args); };
}

}  // namespace spinpdr::app
