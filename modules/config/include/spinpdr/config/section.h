#pragma once
#include <limits>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "spinpdr/config/ini.h"

namespace spinpdr::config {

/// An option's choices: the name an INI file spells and the value it stands for.
template <typename E>
using Choices = std::vector<std::pair<std::string, E>>;

/// The name of `value` among `choices`; throws std::logic_error when it has none.
template <typename E>
const std::string& choice_name(const Choices<E>& choices, E value) {
  for (const auto& [name, v] : choices)
    if (v == value) return name;
  throw std::logic_error("choice_name: a value without a name");
}

/// One key as a Section asked for it: the INI key reference is written from these, so that
/// its defaults and ranges are the code's own.
struct KeyInfo {
  std::string section, key;
  std::string kind;          ///< "number", "whole number", "boolean", "text", "path", "list",
                             ///< "list of numbers" or "one of"
  std::string default_text;  ///< the value the options struct held when asked (its default)
  std::string range;         ///< "[0, 50]", "auto | none | factory", or empty
};

/// While one lives, every Section::get on this thread is recorded, first ask of a key only.
/// Load options from an INI without the keys to see every key with its default.
class KeyRecorder {
 public:
  KeyRecorder();
  ~KeyRecorder();
  KeyRecorder(const KeyRecorder&) = delete;
  KeyRecorder& operator=(const KeyRecorder&) = delete;
  const std::vector<KeyInfo>& keys() const { return keys_; }
  void add(KeyInfo info);

 private:
  KeyRecorder* outer_;
  std::vector<KeyInfo> keys_;
};

/// Typed, validated reading of one INI section into an options struct. Each get() leaves the
/// target untouched when the key is absent (so that defaults stay in the struct), converts
/// the whole value or throws ConfigError with "file:line: [section] key: ...", and records the
/// key as known; finish() then rejects every key of the section that no get() asked for.
///
///   Section s(ini, "step_detection");
///   s.get("lowpass_hz", p.lowpass_hz, 0.1, 50.0);
///   s.finish();
class Section {
 public:
  Section(const Ini& ini, std::string name);

  bool present() const { return ini_.has_section(name_); }
  const std::string& name() const { return name_; }

  bool get(const std::string& key, double& value,
           double min = -std::numeric_limits<double>::infinity(),
           double max = std::numeric_limits<double>::infinity());
  bool get(const std::string& key, int& value, int min = std::numeric_limits<int>::min(),
           int max = std::numeric_limits<int>::max());
  bool get(const std::string& key, bool& value);
  bool get(const std::string& key, std::string& value);
  /// One of `choices`, exactly.
  bool get_choice(const std::string& key, std::string& value,
                  const std::vector<std::string>& choices);
  /// One of `choices` by name, exactly; `value` gets what it stands for.
  template <typename E>
  bool get_choice(const std::string& key, E& value, const Choices<E>& choices) {
    std::vector<std::string> names;
    for (const auto& c : choices) names.push_back(c.first);
    std::string name = choice_name(choices, value);  // the default, as the recorder shows it
    if (!get_choice(key, name, names)) return false;
    for (const auto& [n, v] : choices)
      if (n == name) value = v;
    return true;
  }
  /// A comma-separated list; empty items are errors.
  bool get_list(const std::string& key, std::vector<std::string>& value);
  /// A comma-separated list of numbers.
  bool get_list(const std::string& key, std::vector<double>& value);
  /// A path, made absolute against the INI file's folder when relative.
  bool get_path(const std::string& key, std::string& value);

  /// Throws for the first key that no get() asked for, with the nearest known key.
  void finish() const;

 private:
  const IniValue* lookup(const std::string& key);
  void record(const std::string& key, const std::string& kind, const std::string& default_text,
              const std::string& range = {}) const;
  [[noreturn]] void fail(const IniValue& v, const std::string& key, const std::string& why) const;

  const Ini& ini_;
  std::string name_;
  std::set<std::string> known_;
};

/// Strict number parsing: the whole text, finite. nullopt otherwise.
std::optional<double> parse_double(const std::string& text);
std::optional<long long> parse_integer(const std::string& text);

}  // namespace spinpdr::config
