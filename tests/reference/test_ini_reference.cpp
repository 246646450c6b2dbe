// docs/ini-reference.md and the meanings in it, checked against the loaders themselves.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "spinpdr/config/section.h"
#include "spinpdr/io/import.h"
#include "spinpdr/mapmatch/params.h"
#include "spinpdr/pdr/fused.h"
#include "spinpdr/pdr/step_length.h"
#include "spinpdr/pipeline/run_config.h"
#include "spinpdr/reference/ini_reference.h"
#include "spinpdr/render/options.h"
#include "spinpdr/sim/scenario.h"

namespace spinpdr::reference {
namespace {

const char kRegenerate[] = "build/bin/spinpdr keys --markdown > docs/ini-reference.md";

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::ostringstream o;
  o << in.rdbuf();
  return o.str();
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

std::string where(const KeyDoc& k) {
  return kind_name(k.kind) + " [" + k.key.section + "] " + k.key.key;
}

// The key as ini_keys() recorded it; fails the test (and returns null) when it has none.
const KeyDoc* find_key(const std::vector<KeyDoc>& keys, IniKind kind, const std::string& section,
                       const std::string& key) {
  for (const auto& k : keys)
    if (k.kind == kind && k.key.section == section && k.key.key == key) return &k;
  ADD_FAILURE() << "no key " << kind_name(kind) << " [" << section << "] " << key;
  return nullptr;
}

// As config::Section shows a number (an ostream's default format).
std::string shown(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const auto& i : items) out += (out.empty() ? "" : ", ") + i;
  return out;
}

TEST(IniKeys, TheReferenceIsCurrent) {
  const std::string path = std::string(SPINPDR_SOURCE_DIR) + "/docs/ini-reference.md";
  const std::string committed = read_file(path);
  ASSERT_FALSE(committed.empty()) << path << " is missing or empty; write it with\n  "
                                  << kRegenerate;
  const std::string current = ini_reference_markdown(ini_keys());
  if (committed == current) return;
  // The first line that differs, rather than two files of 300 lines.
  const auto a = lines_of(committed), b = lines_of(current);
  std::size_t i = 0;
  while (i < a.size() && i < b.size() && a[i] == b[i]) ++i;
  ADD_FAILURE() << path << " is stale: regenerate it with\n  " << kRegenerate
                << "\nfirst difference at line " << i + 1
                << ":\n  file: " << (i < a.size() ? a[i] : "(end of file)")
                << "\n  code: " << (i < b.size() ? b[i] : "(end of file)");
}

TEST(IniKeys, EveryKeyHasAMeaning) {
  const auto keys = ini_keys();
  std::string missing;
  int n = 0;
  for (const auto& k : keys)
    if (k.meaning.empty()) missing += "\n  " + where(k), ++n;
  EXPECT_EQ(n, 0) << n << " of " << keys.size()
                  << " keys have no meaning (modules/reference/src/meanings_*.cpp):" << missing;
}

TEST(IniKeys, NoMeaningForAKeyThatIsGone) {
  std::set<std::pair<IniKind, std::string>> known;
  for (const auto& k : ini_keys()) known.insert({k.kind, k.key.section + "." + k.key.key});
  std::string gone;
  for (const auto& m : known_meanings())
    if (!known.count(m)) gone += "\n  " + kind_name(m.first) + " " + m.second;
  EXPECT_TRUE(gone.empty()) << "meanings of keys no loader asks for:" << gone;
}

TEST(IniKeys, EachKeyIsListedOnce) {
  std::set<std::string> seen;
  std::string twice;
  for (const auto& k : ini_keys())
    if (!seen.insert(where(k)).second) twice += "\n  " + where(k);
  EXPECT_TRUE(twice.empty()) << "keys listed more than once:" << twice;
}

// One line each in a table cell: no line breaks, no run-on paragraphs.
TEST(IniKeys, MeaningsAreOneShortLine) {
  for (const auto& k : ini_keys()) {
    EXPECT_EQ(k.meaning.find('\n'), std::string::npos) << where(k);
    std::istringstream words(k.meaning);
    int n = 0;
    for (std::string w; words >> w;) ++n;
    EXPECT_LE(n, 30) << where(k) << ": " << k.meaning;
  }
}

TEST(IniKeys, DefaultsAreTheOptionsStructs) {
  const auto keys = ini_keys();
  const auto expect_default = [&](IniKind kind, const std::string& section, const std::string& key,
                                  const std::string& expected) {
    if (const auto* k = find_key(keys, kind, section, key)) {
      EXPECT_EQ(k->key.default_text, expected) << where(*k);
    }
  };
  expect_default(IniKind::run, "step_length", "k", shown(pdr::StepLengthParams{}.k));
  expect_default(IniKind::run, "step_length", "k", "0.052");
  expect_default(IniKind::run, "fused", "turn_holdoff_s", shown(pdr::FusedParams{}.turn_holdoff_s));
  expect_default(IniKind::run, "particle_filter", "particles",
                 std::to_string(mapmatch::FilterParams{}.particles));
  std::vector<std::string> algorithms;
  for (const auto a : pipeline::HeadingParams{}.algorithms) algorithms.push_back(name(a));
  expect_default(IniKind::run, "heading", "algorithms", joined(algorithms));
  expect_default(IniKind::run, "heading", "algorithms", "spincal, magnetic");
  expect_default(IniKind::run, "render", "width_px",
                 std::to_string(render::RenderOptions{}.width_px));
  expect_default(IniKind::run, "render", "figures", joined(render::RenderOptions{}.figures));
  expect_default(IniKind::import, "ipin", "max_gap_s", shown(io::IpinImportOptions{}.max_gap_s));
  // The minimal INIs ini_keys() loads set these: a recorder that kept the file's value instead
  // of the struct's would show r.rawlog, t, "ax, ay, az" and "0, 0, 10, 0".
  expect_default(IniKind::run, "input", "rawlog", pipeline::InputParams{}.rawlog);
  expect_default(IniKind::import, "csv", "time_column", "");
  expect_default(IniKind::import, "csv", "acc_columns",
                 joined(io::CsvImportOptions{}.acc.columns.refs));
  expect_default(IniKind::scenario, "route", "waypoints_m", "");
  EXPECT_TRUE(sim::RouteParams{}.waypoints_m.empty());
}

// The same for a file that sets the key: the default is what the struct held when asked.
TEST(IniKeys, ARecordedDefaultIsNotTheFilesValue) {
  config::KeyRecorder recorder;
  pdr::StepLengthParams::load(config::Ini::parse("[step_length]\nk = 0.1\n", "run.ini", "."));
  bool found = false;
  for (const auto& k : recorder.keys())
    if (k.section == "step_length" && k.key == "k") {
      found = true;
      EXPECT_EQ(k.default_text, shown(pdr::StepLengthParams{}.k));
    }
  EXPECT_TRUE(found);
}

TEST(IniKeys, UnitsComeFromTheKeySuffix) {
  EXPECT_EQ(unit_of("lowpass_hz"), "Hz");
  EXPECT_EQ(unit_of("min_peak_mps2"), "m/s^2");
  EXPECT_EQ(unit_of("k"), "");
  EXPECT_EQ(unit_of("_s"), "");  // a suffix alone is no unit
  // The longest suffix wins: these end in "_s" or "_per_m" too.
  EXPECT_EQ(unit_of("min_rate_dps"), "deg/s");
  EXPECT_EQ(unit_of("heading_noise_deg_per_sqrt_s"), "deg/sqrt(s)");
  EXPECT_EQ(unit_of("gyro_bias_walk_degps_per_sqrt_s"), "deg/s/sqrt(s)");
  EXPECT_EQ(unit_of("bounce_mps2_per_m"), "m/s^2 per m");
  EXPECT_EQ(unit_of("random_moment_Am2"), "A m^2");
}

}  // namespace
}  // namespace spinpdr::reference
