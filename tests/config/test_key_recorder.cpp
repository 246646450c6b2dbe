// config::KeyRecorder: what every Section::get asked for, with the default it held.
#include <gtest/gtest.h>

#include "spinpdr/config/section.h"

namespace spinpdr::config {
namespace {

enum class Mode { fast, exact };

struct Options {
  double rate_hz = 100.0;
  int taps = 7;
  bool enabled = true;
  std::string label = "IMU";
  Mode mode = Mode::exact;
  std::vector<std::string> names = {"a", "b"};
  std::vector<double> gains = {0.5, 2.0};
};

Options load(const Ini& ini) {
  Options o;
  Section s(ini, "opts");
  s.get("rate_hz", o.rate_hz, 0.0, 1000.0);
  s.get("taps", o.taps, 1, std::numeric_limits<int>::max());
  s.get("enabled", o.enabled);
  s.get("label", o.label);
  s.get_choice("mode", o.mode, Choices<Mode>{{"fast", Mode::fast}, {"exact", Mode::exact}});
  s.get_list("names", o.names);
  s.get_list("gains", o.gains);
  s.get("rate_hz", o.rate_hz);  // asked twice: recorded once
  s.finish();
  return o;
}

TEST(KeyRecorder, RecordsEveryKeyWithTheDefaultItHeld) {
  KeyRecorder r;
  // The file sets two keys: the recorder still shows the struct's defaults.
  load(Ini::parse("[opts]\nrate_hz = 50\nmode = fast\n", "x.ini", "."));
  const auto& k = r.keys();
  ASSERT_EQ(k.size(), 7u);
  const auto row = [&](std::size_t i) {
    return k[i].section + "." + k[i].key + " " + k[i].kind + " '" + k[i].default_text + "' " +
           k[i].range;
  };
  EXPECT_EQ(row(0), "opts.rate_hz number '100' [0, 1000]");
  EXPECT_EQ(row(1), "opts.taps whole number '7' >= 1");
  EXPECT_EQ(row(2), "opts.enabled boolean 'true' ");
  EXPECT_EQ(row(3), "opts.label text 'IMU' ");
  EXPECT_EQ(row(4), "opts.mode one of 'exact' fast | exact");
  EXPECT_EQ(row(5), "opts.names list 'a, b' ");
  EXPECT_EQ(row(6), "opts.gains list of numbers '0.5, 2' ");
}

TEST(KeyRecorder, RecordsOnlyWhileItLivesAndNests) {
  const Ini ini = Ini::parse("", "x.ini", ".");
  load(ini);  // nobody listening: nothing happens
  KeyRecorder outer;
  {
    KeyRecorder inner;
    load(ini);
    EXPECT_EQ(inner.keys().size(), 7u);
  }
  EXPECT_TRUE(outer.keys().empty());  // the inner one took them
  load(ini);
  EXPECT_EQ(outer.keys().size(), 7u);
}

}  // namespace
}  // namespace spinpdr::config
