#include "spinpdr/config/ini.h"

#include <gtest/gtest.h>

#include "spinpdr/config/section.h"
#include "test_support.h"

namespace spinpdr::config {
namespace {

// Runs `body`, expecting a ConfigError whose message contains `fragment`.
template <typename F>
void expect_error(F&& body, const std::string& fragment) {
  try {
    body();
    ADD_FAILURE() << "no ConfigError; expected one containing: " << fragment;
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
}

const char* kRun =
    "; a run\n"
    "[input]\n"
    "rawlog = walk.rawlog          ; relative to this INI\n"
    "label = \"a;b # c\"  # quoted keeps comment characters\n"
    "[sensor]\n"
    "up_axis = +x\n"
    "rate_hz = 100\n"
    "k = 0.052\n"
    "flag = yes\n"
    "algorithms = spincal, magnetic\n"
    "window_s = 1.5, 9\n";

TEST(Ini, ParsesValuesStrippingInlineCommentsButNotQuotedOnes) {
  const auto ini = Ini::parse(kRun, "run.ini", "/data");
  ASSERT_TRUE(ini.has_section("input"));
  EXPECT_EQ(ini.find("input", "rawlog")->text, "walk.rawlog");
  EXPECT_EQ(ini.find("input", "rawlog")->origin, "run.ini:3");
  EXPECT_EQ(ini.find("input", "label")->text, "a;b # c");
  EXPECT_EQ(ini.sections(), (std::vector<std::string>{"input", "sensor"}));
  EXPECT_EQ(ini.find("input", "missing"), nullptr);
}

TEST(Section, ReadsTypedValuesAndResolvesPathsAgainstTheIniFolder) {
  const auto ini = Ini::parse(kRun, "run.ini", "/data");
  Section in(ini, "input");
  std::string rawlog, label;
  EXPECT_TRUE(in.get_path("rawlog", rawlog));
  EXPECT_EQ(rawlog, "/data/walk.rawlog");
  EXPECT_TRUE(in.get("label", label));
  in.finish();

  Section s(ini, "sensor");
  double rate = 0, k = 0, absent = 7;
  int rate_i = 0;
  bool flag = false;
  std::string axis;
  std::vector<std::string> algos;
  std::vector<double> window;
  EXPECT_TRUE(s.get("rate_hz", rate, 1, 1000));
  EXPECT_TRUE(s.get("rate_hz", rate_i));
  EXPECT_TRUE(s.get("k", k));
  EXPECT_FALSE(s.get("absent", absent));
  EXPECT_TRUE(s.get("flag", flag));
  EXPECT_TRUE(s.get_choice("up_axis", axis, {"+x", "-x", "+y"}));
  EXPECT_TRUE(s.get_list("algorithms", algos));
  EXPECT_TRUE(s.get_list("window_s", window));
  s.finish();
  EXPECT_EQ(rate, 100.0);
  EXPECT_EQ(rate_i, 100);
  EXPECT_EQ(k, 0.052);
  EXPECT_EQ(absent, 7.0) << "an absent key must leave the default alone";
  EXPECT_TRUE(flag);
  EXPECT_EQ(algos, (std::vector<std::string>{"spincal", "magnetic"}));
  EXPECT_EQ(window, (std::vector<double>{1.5, 9.0}));
}

TEST(Section, RejectsWhatCConfigFileWouldSilentlyAccept) {
  const auto ini = Ini::parse(
      "[s]\na = 1.2abc\nb = abc\nc =\nd = nan\ne = 3.5\nf = maybe\ng = 1e999\nh = a,,b\n", "x.ini",
      ".");
  Section s(ini, "s");
  double v = 0;
  int i = 0;
  bool b = false;
  std::vector<std::string> list;
  expect_error([&] { s.get("a", v); }, "x.ini:2: [s] a: '1.2abc' is not a number");
  expect_error([&] { s.get("b", v); }, "x.ini:3: [s] b: 'abc' is not a number");
  expect_error([&] { s.get("c", v); }, "x.ini:4: [s] c: '' is not a number");
  expect_error([&] { s.get("d", v); }, "'nan' is not a number");
  expect_error([&] { s.get("e", i); }, "'3.5' is not a whole number");
  expect_error([&] { s.get("e", v, 0.0, 1.0); }, "3.5 is outside [0, 1]");
  expect_error([&] { s.get("f", b); }, "'maybe' is not a boolean");
  expect_error([&] { s.get("g", v); }, "'1e999' is not a number");
  expect_error([&] { s.get_list("h", list); }, "empty item");
}

TEST(Section, UnknownKeyNamesItsLineAndTheNearestKnownKey) {
  const auto ini = Ini::parse("[step_detection]\nlowpas_hz = 5\n", "run.ini", ".");
  Section s(ini, "step_detection");
  double hz = 5, peak = 11;
  s.get("lowpass_hz", hz);
  s.get("min_peak_mps2", peak);
  expect_error([&] { s.finish(); },
               "run.ini:2: unknown key 'lowpas_hz' in [step_detection] (did you mean "
               "'lowpass_hz'?)");
}

TEST(Ini, UnknownSectionNamesItsLineAndTheNearestKnownSection) {
  const auto ini = Ini::parse("[input]\n[sensr]\n", "run.ini", ".");
  expect_error(
      [&] {
        ini.check_sections({"input", "sensor", "heading"});
      },
      "run.ini:2: unknown section [sensr] (did you mean [sensor]?)");
  EXPECT_NO_THROW(ini.check_sections({"input", "sensr"}));
}

TEST(Ini, SyntaxErrorsNameFileAndLine) {
  expect_error([] { Ini::parse("[a]\nno equals here\n", "f.ini", "."); },
               "f.ini:2: expected 'key = value'");
  expect_error([] { Ini::parse("k = 1\n", "f.ini", "."); }, "f.ini:1: key 'k' outside");
  expect_error([] { Ini::parse("[a]\nk = 1\nk = 2\n", "f.ini", "."); },
               "f.ini:3: key 'k' repeated in [a] (first at f.ini:2)");
  expect_error([] { Ini::parse("[a]\n[a]\n", "f.ini", "."); },
               "f.ini:2: section [a] appears twice");
  expect_error([] { Ini::parse("[a\n", "f.ini", "."); }, "f.ini:1: malformed section header");
  expect_error([] { Ini::parse("[a]\nk = \"open\n", "f.ini", "."); }, "unterminated");
}

TEST(Ini, MissingFileAndDirectoryAreErrors) {
  test::TempDir dir;
  expect_error([&] { Ini::load(dir.file("none.ini")); }, "none.ini: no such file");
  expect_error([&] { Ini::load(dir.path().string()); }, "is a directory");
  test::write_bytes(dir.file("ok.ini"), "[input]\nrawlog = a.rawlog\n");
  const auto ini = Ini::load(dir.file("ok.ini"));
  Section s(ini, "input");
  std::string p;
  s.get_path("rawlog", p);
  EXPECT_EQ(p, (dir.path() / "a.rawlog").string());
}

// Windows editors save UTF-8 with a byte-order mark: at the start it is no part of the text.
TEST(Ini, LoadsAFileThatStartsWithAByteOrderMark) {
  test::TempDir dir;
  test::write_bytes(dir.file("bom.ini"), "\xEF\xBB\xBF[input]\r\nrawlog = a.rawlog\r\n");
  const auto ini = Ini::load(dir.file("bom.ini"));
  EXPECT_EQ(ini.sections(), (std::vector<std::string>{"input"}));
  ASSERT_NE(ini.find("input", "rawlog"), nullptr);
  EXPECT_EQ(ini.find("input", "rawlog")->text, "a.rawlog");
}

// Anywhere else a byte-order mark is not dropped: it is an error, and the message shows it.
TEST(Ini, AByteOrderMarkInsideTheFileIsAnErrorThatShowsIt) {
  expect_error([] { Ini::parse("[a]\nk = 1\n\xEF\xBB\xBF[input]\n", "f.ini", "."); },
               "f.ini:3: expected 'key = value' or '[section]', found '\\ufeff[input]'");
  const auto ini = Ini::parse("[a]\n\xEF\xBB\xBFk = 1\n", "f.ini", ".");
  Section s(ini, "a");
  int k = 0;
  s.get("k", k);
  expect_error([&] { s.finish(); }, "f.ini:2: unknown key '\\ufeffk' in [a] (did you mean 'k'?)");
}

TEST(Section, InvisibleCharactersInAKeyOrValueAreShownEscaped) {
  const auto ini = Ini::parse(
      "[step_detection]\nlowpass\xE2\x80\x8B_hz = 5\nmin\xC2\xA0peak_mps2 = 11\n"
      "[step_length]\nk = 0.05\t\xC2\xA0\n",
      "run.ini", ".");
  Section s(ini, "step_detection");
  double hz = 5, peak = 11, k = 0;
  s.get("lowpass_hz", hz);
  s.get("min_peak_mps2", peak);
  expect_error([&] { s.finish(); },
               "run.ini:2: unknown key 'lowpass\\u200b_hz' in [step_detection] (did you mean "
               "'lowpass_hz'?)");
  Section l(ini, "step_length");
  expect_error([&] { l.get("k", k); },
               "run.ini:5: [step_length] k: '0.05\\t\\u00a0' is not a number");
}

TEST(Ini, OverridesReplaceValuesAndCarryTheirOrigin) {
  auto ini = Ini::parse("[step_length]\nk = 0.052\n", "run.ini", "/data");
  ini.set("step_length", "k", "0.1x", "--set");
  Section s(ini, "step_length");
  double k = 0;
  expect_error([&] { s.get("k", k); }, "--set: [step_length] k: '0.1x' is not a number");
  ini.set("input", "rawlog", "rel.rawlog", "--set", "/cwd");
  Section in(ini, "input");
  std::string p;
  in.get_path("rawlog", p);
  EXPECT_EQ(p, "/cwd/rel.rawlog");
}

TEST(Ini, OverridesFromTheFileNameTheirLineAndSectionsCanBeDropped) {
  auto ini = Ini::parse("[batch]\nruns = a\n[input]\nrawlog = x.rawlog\n", "b.ini", "/data");
  ini.set("sensr", "up_axis", "+x", "b.ini:7", "/data", 7);
  EXPECT_EQ(ini.section_origin("sensr"), "b.ini:7");
  EXPECT_EQ(ini.find("sensr", "up_axis")->line, 7);
  expect_error(
      [&] {
        ini.check_sections({"batch", "input", "sensor"});
      },
      "b.ini:7: unknown section [sensr] (did you mean [sensor]?)");
  ini.set("input", "rawlog", "y.rawlog", "b.ini:8", "/data", 8);
  EXPECT_EQ(ini.section_origin("input"), "b.ini:3");  // an existing section keeps its line
  ini.remove_section("batch");
  ini.remove_section("absent");
  EXPECT_FALSE(ini.has_section("batch"));
  EXPECT_EQ(ini.sections(), (std::vector<std::string>{"input", "sensr"}));
  EXPECT_EQ(ini.find("input", "rawlog")->text, "y.rawlog");
}

TEST(NearestName, IgnoresCharactersThatShowAsNothing) {
  EXPECT_EQ(nearest_name("\xEF\xBB\xBFk", {"k", "kk"}), "k");
  EXPECT_EQ(nearest_name("ax", {"t",
                                "\xEF\xBB\xBF"
                                "ax"}),
            "\xEF\xBB\xBF"
            "ax");
  EXPECT_EQ(nearest_name("min\xC2\xA0peak", {"min_peak_mps2", "lowpass_hz"}), "min_peak_mps2");
}

TEST(NearestName, SuggestsOnlyCloseNames) {
  EXPECT_EQ(nearest_name("lowpas_hz", {"lowpass_hz", "k"}), "lowpass_hz");
  EXPECT_EQ(nearest_name("zzz", {"lowpass_hz", "k"}), "");
}

TEST(NearestName, SuggestsTheKeyAWordStartsOrWhoseUnitItLeftOut) {
  const std::vector<std::string> keys = {"min_rate_dps", "min_duration_s", "min_turns"};
  EXPECT_EQ(nearest_name("min_rate", keys), "min_rate_dps");      // the unit left out
  EXPECT_EQ(nearest_name("min_dur", keys), "min_duration_s");     // a prefix
  EXPECT_EQ(nearest_name("min_rte", keys), "min_rate_dps");       // a typo, no unit
  EXPECT_EQ(nearest_name("min_rate_deg", keys), "min_rate_dps");  // the wrong unit
  // A word that starts a key names the shortest one it starts.
  EXPECT_EQ(nearest_name("min_t", keys), "min_turns");
  EXPECT_EQ(nearest_name("mi", keys), "");  // too short to be taken as a prefix
  EXPECT_EQ(nearest_name("max_rate", {"lowpass_hz"}), "");
}

}  // namespace
}  // namespace spinpdr::config
