#include "spinpdr/config/shown_text.h"

#include <gtest/gtest.h>

namespace spinpdr::config {
namespace {

TEST(ShownText, KeepsPrintableTextAndUtf8) {
  EXPECT_EQ(shown_text("lowpass_hz = 5"), "lowpass_hz = 5");
  EXPECT_EQ(shown_text("C:\\data\\walk.rawlog"), "C:\\data\\walk.rawlog");
  EXPECT_EQ(shown_text("90\xC2\xB0 K\xC3\xB6ln"),
            "90\xC2\xB0 K\xC3\xB6ln");  // degree sign, o umlaut
}

TEST(ShownText, EscapesAsciiControlCharacters) {
  EXPECT_EQ(shown_text("a\tb\r\n"), "a\\tb\\r\\n");
  EXPECT_EQ(shown_text(std::string("x\0y\x1B\x7F", 5)), "x\\x00y\\x1B\\x7F");
}

TEST(ShownText, EscapesInvisibleCodePoints) {
  EXPECT_EQ(shown_text("\xEF\xBB\xBF[input]"), "\\ufeff[input]");  // byte-order mark
  EXPECT_EQ(shown_text("low\xC2\xA0pass"), "low\\u00a0pass");      // no-break space
  EXPECT_EQ(shown_text("low\xE2\x80\x8Bpass"), "low\\u200bpass");  // zero-width space
  EXPECT_EQ(shown_text("a\xE2\x80\xAF"
                       "b"),
            "a\\u202fb");  // narrow no-break space
  EXPECT_EQ(shown_text("a\xE3\x80\x80"
                       "b"),
            "a\\u3000b");  // ideographic space
  EXPECT_EQ(shown_text("a\xE2\x80\x8F"
                       "b"),
            "a\\u200fb");                                    // right-to-left mark
  EXPECT_EQ(shown_text("\xC2\x85"), "\\u0085");              // C1 next line
  EXPECT_EQ(shown_text("\xF3\xA0\x80\x81"), "\\U000e0001");  // language tag
}

TEST(ShownText, EscapesBytesThatAreNotUtf8) {
  EXPECT_EQ(shown_text("caf\xE9"), "caf\\xE9");              // Latin-1
  EXPECT_EQ(shown_text("\xC0\xAF"), "\\xC0\\xAF");           // overlong '/'
  EXPECT_EQ(shown_text("\xED\xA0\x80"), "\\xED\\xA0\\x80");  // a surrogate
  EXPECT_EQ(shown_text("\xE2\x80"), "\\xE2\\x80");           // cut short
}

TEST(ShownText, CutsLongTextAtACharacterBoundary) {
  EXPECT_EQ(shown_text("abcdef", 4), "abcd...");
  EXPECT_EQ(shown_text("abc\xC3\xB6", 4), "abc...");
  EXPECT_EQ(shown_text("abcd", 4), "abcd");
  EXPECT_EQ(shown_text(std::string(1000, 'x')).size(), 203u);
}

TEST(VisibleText, DropsWhatShownTextEscapesAsInvisible) {
  EXPECT_EQ(visible_text("\xEF\xBB\xBFlow\xE2\x80\x8Bpass\t_hz\xC2\xA0"), "lowpass_hz");
  EXPECT_EQ(visible_text("90\xC2\xB0 caf\xE9"), "90\xC2\xB0 caf\xE9");
}

TEST(ChoiceHint, SuggestsANearNameOrListsThemAll) {
  const std::vector<std::string> names = {"spincal", "madgwick", "mahony"};
  EXPECT_EQ(choice_hint("madgwik", names), " (did you mean 'madgwick'?)");
  EXPECT_EQ(choice_hint("kalman", names), " (valid: spincal, madgwick, mahony)");
}

TEST(ShownText, ListsAreJoinedAndListedAsASentence) {
  EXPECT_EQ(joined({}), "");
  EXPECT_EQ(joined({"a", "b", "c"}), "a, b, c");
  EXPECT_EQ(joined({"a", "b"}, " | "), "a | b");
  EXPECT_EQ(listed({}), "");
  EXPECT_EQ(listed({"spincal"}), "spincal");
  EXPECT_EQ(listed({"spincal", "magnetic"}), "spincal and magnetic");
  EXPECT_EQ(listed({"a", "b", "c"}), "a, b and c");
}

}  // namespace
}  // namespace spinpdr::config
