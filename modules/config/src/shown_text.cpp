#include "spinpdr/config/shown_text.h"

#include <algorithm>
#include <cstdio>

#include "spinpdr/config/ini.h"

namespace spinpdr::config {
namespace {

bool continuation(unsigned char c) {
  return (c & 0xC0) == 0x80;
}

// The length of the UTF-8 sequence at s[i] with its code point in `cp`; 0 when the bytes are
// not UTF-8 (overlong forms and surrogates included, as a decoder would reject them).
std::size_t utf8_at(std::string_view s, std::size_t i, char32_t& cp) {
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(s[i + k]); };
  const unsigned char lead = b(0);
  std::size_t n = 0;
  char32_t min = 0;
  if (lead >= 0xC2 && lead <= 0xDF) {
    n = 2, cp = lead & 0x1F, min = 0x80;
  } else if (lead >= 0xE0 && lead <= 0xEF) {
    n = 3, cp = lead & 0x0F, min = 0x800;
  } else if (lead >= 0xF0 && lead <= 0xF4) {
    n = 4, cp = lead & 0x07, min = 0x10000;
  } else {
    return 0;
  }
  if (i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if (!continuation(b(k))) return 0;
    cp = (cp << 6) | (b(k) & 0x3F);
  }
  if (cp < min || cp > 0x10FFFF || (cp >= 0xD800 && cp <= 0xDFFF)) return 0;
  return n;
}

// Code points that show as nothing or as an ordinary space, so that a message quoting them
// looks as if they were not there (or were a plain ' ').
bool invisible(char32_t c) {
  return (c >= 0x80 && c <= 0xA0) || c == 0xAD || c == 0x34F || c == 0x61C || c == 0x115F ||
         c == 0x1160 || c == 0x1680 || c == 0x17B4 || c == 0x17B5 || c == 0x180E ||
         (c >= 0x2000 && c <= 0x200F) || (c >= 0x2028 && c <= 0x202F) ||
         (c >= 0x205F && c <= 0x206F) || c == 0x3000 || c == 0x3164 ||
         (c >= 0xFE00 && c <= 0xFE0F) || c == 0xFEFF || c == 0xFFA0 ||
         (c >= 0xFFF0 && c <= 0xFFFB) || (c >= 0xE0000 && c <= 0xE0FFF);
}

std::string hex_escape(const char* format, unsigned value) {
  char buf[16];
  std::snprintf(buf, sizeof buf, format, value);
  return buf;
}

std::string ascii_escape(unsigned char c) {
  if (c == '\t') return "\\t";
  if (c == '\r') return "\\r";
  if (c == '\n') return "\\n";
  return hex_escape("\\x%02X", c);
}

}  // namespace

std::string shown_text(std::string_view text, std::size_t max_bytes) {
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const auto c = static_cast<unsigned char>(text[i]);
    char32_t cp = 0;
    const std::size_t n = c < 0x80 ? 1 : utf8_at(text, i, cp);
    if (i + std::max<std::size_t>(n, 1) > max_bytes) return out + "...";
    if (c < 0x80) {
      out += (c < 0x20 || c == 0x7F) ? ascii_escape(c) : std::string(1, static_cast<char>(c));
    } else if (n == 0) {
      out += hex_escape("\\x%02X", c);
    } else if (invisible(cp)) {
      out += hex_escape(cp > 0xFFFF ? "\\U%08x" : "\\u%04x", static_cast<unsigned>(cp));
    } else {
      out.append(text.substr(i, n));
    }
    i += std::max<std::size_t>(n, 1);
  }
  return out;
}

std::string visible_text(std::string_view text) {
  std::string out;
  for (std::size_t i = 0; i < text.size();) {
    char32_t cp = 0;
    const auto c = static_cast<unsigned char>(text[i]);
    const std::size_t n = c < 0x80 ? 1 : utf8_at(text, i, cp);
    const bool drop = c < 0x80 ? (c < 0x20 || c == 0x7F) : (n > 0 && invisible(cp));
    if (!drop) out.append(text.substr(i, std::max<std::size_t>(n, 1)));
    i += std::max<std::size_t>(n, 1);
  }
  return out;
}

std::string joined(const std::vector<std::string>& items, std::string_view separator) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (i > 0) out += separator;
    out += items[i];
  }
  return out;
}

std::string listed(const std::vector<std::string>& items) {
  std::string out;
  for (std::size_t i = 0; i < items.size(); ++i)
    out += (i == 0 ? "" : i + 1 == items.size() ? " and " : ", ") + items[i];
  return out;
}

std::string choice_hint(const std::string& word, const std::vector<std::string>& names) {
  const auto near = nearest_name(word, names);
  if (!near.empty()) return " (did you mean '" + near + "'?)";
  return " (valid: " + joined(names) + ")";
}

}  // namespace spinpdr::config
