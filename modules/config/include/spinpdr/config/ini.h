#pragma once
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace spinpdr::config {

/// A configuration problem; what() is one line that starts with "file:line:" where there is one.
class ConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One key's value with where it came from, for messages.
struct IniValue {
  std::string text;      ///< trimmed, inline comment removed, quotes removed
  std::string origin;    ///< "walk.ini:12", or "--set" for a command-line override
  int line = 0;          ///< 0 when not from the file
  std::string base_dir;  ///< relative paths in the value are relative to this folder
};

/// A strictly parsed INI file. MRPT's CConfigFile reads "1.2abc" as 1.2, "abc" as 0, keeps
/// "; comment" inside string values and opens a missing file without complaint; this one
/// keeps every value's origin so that the typed readers (Section) can reject all of that with
/// "file:line" messages, and so that unknown keys and sections can be reported.
///
/// Syntax: `[section]` headers; `key = value`; whole-line comments starting with ';' or '#';
/// an inline comment starts at a ';' or '#' that follows white space; a value in double quotes
/// keeps ';' and '#'. A key outside any section, a repeated key or section, and a line of any
/// other shape are errors.
class Ini {
 public:
  /// Reads and parses a file. Errors: missing or unreadable file, syntax errors.
  static Ini load(const std::string& path);
  /// Parses text; `name` appears in messages, `base_dir` anchors relative paths.
  static Ini parse(const std::string& text, const std::string& name, const std::string& base_dir);

  /// Adds or replaces a value (for overrides such as --set section.key=value). Relative paths
  /// in it are relative to `base_dir`, by default the current directory. `line` (0: none) is
  /// the value's line in this INI's file, and the line of the section when set() creates it,
  /// so that messages about an override written in the file (a batch's [run.NAME]) name it.
  void set(const std::string& section, const std::string& key, const std::string& text,
           const std::string& origin, const std::string& base_dir = ".", int line = 0);
  /// Drops a section and its keys (no-op when absent): a batch INI keeps its own sections out
  /// of the run INIs it makes.
  void remove_section(const std::string& section);

  bool has_section(const std::string& section) const;
  /// Section names in order of first appearance.
  const std::vector<std::string>& sections() const { return order_; }
  /// Keys of a section in file order (empty for an absent section).
  std::vector<std::string> keys(const std::string& section) const;
  /// The value, or nullptr when the key is absent.
  const IniValue* find(const std::string& section, const std::string& key) const;
  /// Where a section starts ("walk.ini:7"), or the file name when it has no line.
  std::string section_origin(const std::string& section) const;

  const std::string& name() const { return name_; }
  const std::string& base_dir() const { return base_dir_; }

  /// Throws for the first section not in `known`, naming its line and the nearest known name.
  void check_sections(const std::vector<std::string>& known) const;

 private:
  struct SectionData {
    int line = 0;
    std::vector<std::string> key_order;
    std::map<std::string, IniValue> values;
  };
  std::string name_;
  std::string base_dir_;
  std::vector<std::string> order_;
  std::map<std::string, SectionData> sections_;
};

/// The candidate nearest to `word` by edit distance when it is close enough to be a likely
/// typo (at most a third of the word's length, at least 1); else the shortest candidate that
/// starts with `word` (at least 3 letters: "min_rate" for "min_rate_dps"); else the candidate
/// whose name without its last "_part" is that close ("min_rte" for "min_rate_dps", also at
/// least 3 letters); else empty. Characters that show as nothing (visible_text in
/// shown_text.h) count in none of these comparisons.
std::string nearest_name(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace spinpdr::config
