#include "spinpdr/config/ini.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "spinpdr/config/shown_text.h"

namespace spinpdr::config {
namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r") - a + 1);
}

// The value part of "key = value": quotes keep comment characters, otherwise a ';' or '#'
// after white space starts a comment.
std::string parse_value(const std::string& raw, const std::string& where) {
  const std::string v = trim(raw);
  if (!v.empty() && v[0] == '"') {
    const auto close = v.find('"', 1);
    if (close == std::string::npos) throw ConfigError(where + ": unterminated quoted value");
    const std::string rest = trim(v.substr(close + 1));
    if (!rest.empty() && rest[0] != ';' && rest[0] != '#')
      throw ConfigError(where + ": text after the closing quote: '" + shown_text(rest) + "'");
    return v.substr(1, close - 1);
  }
  for (std::size_t i = 1; i < v.size(); ++i) {
    if ((v[i] == ';' || v[i] == '#') && (v[i - 1] == ' ' || v[i - 1] == '\t'))
      return trim(v.substr(0, i));
  }
  if (!v.empty() && (v[0] == ';' || v[0] == '#')) return {};
  return v;
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t subst = prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1);
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, subst});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

}  // namespace

std::string nearest_name(const std::string& typed, const std::vector<std::string>& candidates) {
  // A stray zero-width or no-break space (pasted from a web page) is no part of the name.
  const std::string word = visible_text(typed);
  const auto close_enough = [&](const std::string& a, std::size_t& best_d) {
    const std::size_t d = edit_distance(word, visible_text(a));
    if (d >= best_d) return false;
    best_d = d;
    return true;
  };
  const std::size_t limit = std::max<std::size_t>(1, word.size() / 3) + 1;
  std::string best;
  std::size_t best_d = limit;
  for (const auto& c : candidates)
    if (close_enough(c, best_d)) best = c;
  if (!best.empty()) return best;
  // Keys carry their unit ("min_rate_dps"), which people leave out or misspell: the word may
  // be the start of a key, or close to a key without its last "_unit" part. Two letters
  // start too much to mean anything.
  if (word.size() < 3) return best;
  for (const auto& c : candidates)
    if (visible_text(c).rfind(word, 0) == 0 && (best.empty() || c.size() < best.size())) best = c;
  if (!best.empty()) return best;
  best_d = limit;
  for (const auto& c : candidates) {
    const auto cut = c.rfind('_');
    if (cut != std::string::npos && cut > 0 && close_enough(c.substr(0, cut), best_d)) best = c;
  }
  return best;
}

Ini Ini::load(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(path, ec)) throw ConfigError(path + ": no such file");
  if (fs::is_directory(path, ec)) throw ConfigError(path + ": is a directory, not an INI file");
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot be opened: " + std::strerror(errno));
  std::stringstream text;
  text << in.rdbuf();
  const auto dir = fs::absolute(fs::path(path), ec).parent_path().string();
  return parse(text.str(), path, dir);
}

Ini Ini::parse(const std::string& text, const std::string& name, const std::string& base_dir) {
  Ini ini;
  ini.name_ = name;
  ini.base_dir_ = base_dir;
  // Windows editors start UTF-8 files with a byte-order mark; anywhere else it stays, so
  // that it is an error shown as \ufeff rather than silently part of a key.
  const bool bom = std::string_view(text).substr(0, kUtf8Bom.size()) == kUtf8Bom;
  std::istringstream in(bom ? text.substr(kUtf8Bom.size()) : text);
  std::string line, current;
  for (int n = 1; std::getline(in, line); ++n) {
    const std::string where = name + ":" + std::to_string(n);
    const std::string t = trim(line);
    if (t.empty() || t[0] == ';' || t[0] == '#') continue;
    if (t[0] == '[') {
      const auto close = t.find(']');
      const std::string rest = close == std::string::npos ? "" : trim(t.substr(close + 1));
      if (close == std::string::npos || (!rest.empty() && rest[0] != ';' && rest[0] != '#'))
        throw ConfigError(where + ": malformed section header '" + shown_text(t) + "'");
      current = trim(t.substr(1, close - 1));
      if (current.empty()) throw ConfigError(where + ": empty section name");
      if (ini.sections_.count(current))
        throw ConfigError(where + ": section [" + shown_text(current) +
                          "] appears twice (first at line " +
                          std::to_string(ini.sections_[current].line) + ")");
      ini.sections_[current].line = n;
      ini.order_.push_back(current);
      continue;
    }
    const auto eq = t.find('=');
    if (eq == std::string::npos)
      throw ConfigError(where + ": expected 'key = value' or '[section]', found '" + shown_text(t) +
                        "'");
    const std::string key = trim(t.substr(0, eq));
    if (key.empty()) throw ConfigError(where + ": missing key before '='");
    if (current.empty())
      throw ConfigError(where + ": key '" + shown_text(key) + "' outside of any [section]");
    auto& sec = ini.sections_[current];
    if (sec.values.count(key))
      throw ConfigError(where + ": key '" + shown_text(key) + "' repeated in [" +
                        shown_text(current) + "] (first at " + sec.values[key].origin + ")");
    sec.values[key] = IniValue{parse_value(t.substr(eq + 1), where), where, n, base_dir};
    sec.key_order.push_back(key);
  }
  return ini;
}

void Ini::set(const std::string& section, const std::string& key, const std::string& text,
              const std::string& origin, const std::string& base_dir, int line) {
  if (!sections_.count(section)) {
    order_.push_back(section);
    sections_[section].line = line;
  }
  auto& sec = sections_[section];
  if (!sec.values.count(key)) sec.key_order.push_back(key);
  sec.values[key] = IniValue{text, origin, line, base_dir};
}

void Ini::remove_section(const std::string& section) {
  if (sections_.erase(section) == 0) return;
  order_.erase(std::find(order_.begin(), order_.end(), section));
}

bool Ini::has_section(const std::string& section) const {
  return sections_.count(section) > 0;
}

std::vector<std::string> Ini::keys(const std::string& section) const {
  const auto it = sections_.find(section);
  return it == sections_.end() ? std::vector<std::string>{} : it->second.key_order;
}

const IniValue* Ini::find(const std::string& section, const std::string& key) const {
  const auto it = sections_.find(section);
  if (it == sections_.end()) return nullptr;
  const auto v = it->second.values.find(key);
  return v == it->second.values.end() ? nullptr : &v->second;
}

std::string Ini::section_origin(const std::string& section) const {
  const auto it = sections_.find(section);
  if (it == sections_.end() || it->second.line == 0) return name_;
  return name_ + ":" + std::to_string(it->second.line);
}

void Ini::check_sections(const std::vector<std::string>& known) const {
  for (const auto& s : order_) {
    if (std::find(known.begin(), known.end(), s) != known.end()) continue;
    const auto near = nearest_name(s, known);
    throw ConfigError(section_origin(s) + ": unknown section [" + shown_text(s) + "]" +
                      (near.empty() ? "" : " (did you mean [" + near + "]?)"));
  }
}

}  // namespace spinpdr::config
