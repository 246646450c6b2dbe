#pragma once
#include <optional>
#include <string>
#include <vector>

#include "spinpdr/config/section.h"

namespace spinpdr::reference {

/// The kinds of INI file spinpdr reads, each with its own sections.
enum class IniKind {
  run,       ///< `spinpdr run` (and its batches)
  import,    ///< `spinpdr import --config`
  scenario,  ///< `spinpdr sim`
  map,       ///< a floor plan's image INI (`[particle_filter] map = plan.ini`)
};

/// "run", "import", "scenario", "map".
std::string kind_name(IniKind kind);

/// One key as the reference shows it.
struct KeyDoc {
  IniKind kind = IniKind::run;
  config::KeyInfo key;
  std::string unit;     ///< from the key's suffix (`_hz` -> Hz); empty when it has none
  std::string meaning;  ///< from meaning_of(); empty when it has none
};

/// Every key of every INI kind, in the order its loader asks for it. Each loader runs on a
/// minimal INI of its kind with a config::KeyRecorder, so that the defaults shown are the ones
/// the options structs hold.
std::vector<KeyDoc> ini_keys();

/// The unit a key's name ends in ("_mps2" -> "m/s^2"), or empty.
std::string unit_of(const std::string& key);

/// One line on what a key does, by kind, section and key; std::nullopt for a key it does not
/// know (the reference test lists those).
std::optional<std::string> meaning_of(IniKind kind, const std::string& section,
                                      const std::string& key);
/// Every (kind, "section.key") meaning_of knows, to find meanings of keys that are gone.
std::vector<std::pair<IniKind, std::string>> known_meanings();

/// docs/ini-reference.md: a table per section (key, default, range, unit, meaning).
std::string ini_reference_markdown(const std::vector<KeyDoc>& keys);

}  // namespace spinpdr::reference
