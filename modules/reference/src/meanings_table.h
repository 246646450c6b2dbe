#pragma once
#include <map>
#include <string>
#include <utility>

#include "spinpdr/reference/ini_reference.h"

// The table behind meaning_of(), split by INI kind so that each file stays readable.
namespace spinpdr::reference::detail {

using Meanings = std::map<std::pair<IniKind, std::string>, std::string>;

/// One entry per (kind, "section.key"); throws std::logic_error for one listed twice, which
/// a plain map insert would hide by keeping either.
void add_meaning(Meanings& all, IniKind kind, const std::string& key, const std::string& meaning);

void add_run_meanings(Meanings& all);    ///< meanings_run.cpp
void add_other_meanings(Meanings& all);  ///< meanings_other.cpp: import, scenario, map

}  // namespace spinpdr::reference::detail
