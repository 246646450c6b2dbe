#include "spinpdr/config/section.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <sstream>
#include <type_traits>

#include "spinpdr/config/shown_text.h"

namespace spinpdr::config {
namespace {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

std::string number_text(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

// A range as the reference shows it: "[0, 50]", ">= 0" when only one end is bounded.
template <typename T>
std::string range_text(T min, T max) {
  const bool low = min > std::numeric_limits<T>::lowest(),
             high = max < std::numeric_limits<T>::max();
  const auto text = [](T v) {
    if constexpr (std::is_floating_point_v<T>)
      return number_text(v);
    else
      return std::to_string(v);
  };
  if (low && high) return "[" + text(min) + ", " + text(max) + "]";
  if (low) return ">= " + text(min);
  if (high) return "<= " + text(max);
  return {};
}

thread_local KeyRecorder* active_recorder = nullptr;

}  // namespace

KeyRecorder::KeyRecorder() : outer_(active_recorder) {
  active_recorder = this;
}

KeyRecorder::~KeyRecorder() {
  active_recorder = outer_;
}

void KeyRecorder::add(KeyInfo info) {
  for (const auto& k : keys_)
    if (k.section == info.section && k.key == info.key) return;
  keys_.push_back(std::move(info));
}

void Section::record(const std::string& key, const std::string& kind,
                     const std::string& default_text, const std::string& range) const {
  if (active_recorder) active_recorder->add({name_, key, kind, default_text, range});
}

std::optional<double> parse_double(const std::string& text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE || !std::isfinite(v))
    return std::nullopt;
  return v;
}

std::optional<long long> parse_integer(const std::string& text) {
  if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) return std::nullopt;
  char* end = nullptr;
  errno = 0;
  const long long v = std::strtoll(text.c_str(), &end, 10);
  if (end != text.c_str() + text.size() || errno == ERANGE) return std::nullopt;
  return v;
}

Section::Section(const Ini& ini, std::string name) : ini_(ini), name_(std::move(name)) {}

const IniValue* Section::lookup(const std::string& key) {
  known_.insert(key);
  return ini_.find(name_, key);
}

void Section::fail(const IniValue& v, const std::string& key, const std::string& why) const {
  throw ConfigError(v.origin + ": [" + name_ + "] " + key + ": " + why);
}

bool Section::get(const std::string& key, double& value, double min, double max) {
  record(key, "number", number_text(value), range_text(min, max));
  const auto* v = lookup(key);
  if (!v) return false;
  const auto x = parse_double(v->text);
  if (!x) fail(*v, key, "'" + shown_text(v->text) + "' is not a number");
  if (*x < min || *x > max)
    fail(*v, key,
         shown_text(v->text) + " is outside [" + number_text(min) + ", " + number_text(max) + "]");
  value = *x;
  return true;
}

bool Section::get(const std::string& key, int& value, int min, int max) {
  record(key, "whole number", std::to_string(value), range_text(min, max));
  const auto* v = lookup(key);
  if (!v) return false;
  const auto x = parse_integer(v->text);
  if (!x) fail(*v, key, "'" + shown_text(v->text) + "' is not a whole number");
  if (*x < min || *x > max)
    fail(*v, key,
         shown_text(v->text) + " is outside [" + std::to_string(min) + ", " + std::to_string(max) +
             "]");
  value = static_cast<int>(*x);
  return true;
}

bool Section::get(const std::string& key, bool& value) {
  record(key, "boolean", value ? "true" : "false");
  const auto* v = lookup(key);
  if (!v) return false;
  std::string t = v->text;
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
  if (t == "true" || t == "yes" || t == "on" || t == "1") {
    value = true;
  } else if (t == "false" || t == "no" || t == "off" || t == "0") {
    value = false;
  } else {
    fail(*v, key,
         "'" + shown_text(v->text) + "' is not a boolean (true/false, yes/no, on/off, 1/0)");
  }
  return true;
}

bool Section::get(const std::string& key, std::string& value) {
  record(key, "text", value);
  const auto* v = lookup(key);
  if (!v) return false;
  value = v->text;
  return true;
}

bool Section::get_choice(const std::string& key, std::string& value,
                         const std::vector<std::string>& choices) {
  record(key, "one of", value, joined(choices, " | "));
  const auto* v = lookup(key);
  if (!v) return false;
  if (std::find(choices.begin(), choices.end(), v->text) == choices.end()) {
    const auto near = nearest_name(v->text, choices);
    fail(*v, key,
         "'" + shown_text(v->text) + "' is not one of " + joined(choices) +
             (near.empty() ? std::string() : " (did you mean '" + near + "'?)"));
  }
  value = v->text;
  return true;
}

bool Section::get_list(const std::string& key, std::vector<std::string>& value) {
  record(key, "list", joined(value));
  const auto* v = lookup(key);
  if (!v) return false;
  std::vector<std::string> items;
  if (!trim(v->text).empty()) {
    std::stringstream ss(v->text);
    std::string item;
    while (std::getline(ss, item, ',')) {
      item = trim(item);
      if (item.empty()) fail(*v, key, "empty item in the list '" + shown_text(v->text) + "'");
      items.push_back(item);
    }
    if (v->text.back() == ',')
      fail(*v, key, "empty item in the list '" + shown_text(v->text) + "'");
  }
  value = std::move(items);
  return true;
}

bool Section::get_list(const std::string& key, std::vector<double>& value) {
  std::vector<std::string> shown;
  for (const double x : value) shown.push_back(number_text(x));
  record(key, "list of numbers", joined(shown));
  std::vector<std::string> items;
  if (!get_list(key, items)) return false;
  std::vector<double> numbers;
  for (const auto& item : items) {
    const auto x = parse_double(item);
    if (!x) fail(*ini_.find(name_, key), key, "'" + shown_text(item) + "' is not a number");
    numbers.push_back(*x);
  }
  value = std::move(numbers);
  return true;
}

bool Section::get_path(const std::string& key, std::string& value) {
  record(key, "path", value);
  const auto* v = lookup(key);
  if (!v) return false;
  if (v->text.empty()) fail(*v, key, "empty path");
  const std::filesystem::path p(v->text);
  value = p.is_absolute() ? p.string() : (std::filesystem::path(v->base_dir) / p).string();
  return true;
}

void Section::finish() const {
  const std::vector<std::string> known(known_.begin(), known_.end());
  for (const auto& key : ini_.keys(name_)) {
    if (known_.count(key)) continue;
    const auto* v = ini_.find(name_, key);
    const auto near = nearest_name(key, known);
    throw ConfigError(v->origin + ": unknown key '" + shown_text(key) + "' in [" + name_ + "]" +
                      (near.empty() ? "" : " (did you mean '" + near + "'?)"));
  }
}

}  // namespace spinpdr::config
