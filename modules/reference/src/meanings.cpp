#include <map>

#include "spinpdr/reference/ini_reference.h"

namespace spinpdr::reference {
namespace {

using Meanings = std::map<std::pair<IniKind, std::string>, std::string>;

const Meanings& meanings() {
  static const Meanings all = {};
  return all;
}

}  // namespace

std::optional<std::string> meaning_of(IniKind kind, const std::string& section,
                                      const std::string& key) {
  const auto it = meanings().find({kind, section + "." + key});
  if (it == meanings().end()) return std::nullopt;
  return it->second;
}

std::vector<std::pair<IniKind, std::string>> known_meanings() {
  std::vector<std::pair<IniKind, std::string>> out;
  for (const auto& [k, meaning] : meanings()) out.push_back(k);
  return out;
}

}  // namespace spinpdr::reference
