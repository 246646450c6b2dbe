#pragma once
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace spinpdr::config {

/// The UTF-8 byte-order mark that Windows editors write at the start of a text file.
inline constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

/// `text` as an error message should quote it: characters that look like nothing or like a
/// plain space are written as escapes, so that a stray one in a file is seen. ASCII control
/// characters become \t, \r, \n or \xNN; bytes that are not UTF-8 become \xNN; code points
/// that print as nothing or as a blank (no-break and other Unicode spaces, zero-width
/// characters, the byte-order mark, direction marks, C1 controls) become \uXXXX (e.g. \u00a0,
/// \u200b, \ufeff). Other UTF-8 ("deg", accents) is kept. Longer text than `max_bytes` is cut
/// at a character boundary and ends in "...".
std::string shown_text(std::string_view text, std::size_t max_bytes = 200);

/// `text` without the characters shown_text() escapes as invisible (ASCII controls and the
/// \u code points), for comparing names that a stray one should not make unrecognisable.
std::string visible_text(std::string_view text);

/// `items` with `separator` between them: "a, b, c".
std::string joined(const std::vector<std::string>& items, std::string_view separator = ", ");

/// `items` as a sentence lists them: "a", "a and b", "a, b and c".
std::string listed(const std::vector<std::string>& items);

/// The end of an "unknown NAME" message: " (did you mean 'X'?)" when a name in `names` is near
/// `word` (nearest_name), otherwise the list " (valid: a, b, c)".
std::string choice_hint(const std::string& word, const std::vector<std::string>& names);

}  // namespace spinpdr::config
