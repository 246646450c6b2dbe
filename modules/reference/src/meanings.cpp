#include <stdexcept>

#include "meanings_table.h"
#include "spinpdr/reference/ini_reference.h"

namespace spinpdr::reference {
namespace detail {

void add_meaning(Meanings& all, IniKind kind, const std::string& key, const std::string& meaning) {
  if (!all.emplace(std::make_pair(kind, key), meaning).second)
    throw std::logic_error("meanings: " + kind_name(kind) + " " + key + " is listed twice");
}

}  // namespace detail
namespace {

const detail::Meanings& meanings() {
  static const detail::Meanings all = [] {
    detail::Meanings m;
    detail::add_run_meanings(m);
    detail::add_other_meanings(m);
    return m;
  }();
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
