#include <gtest/gtest.h>

#include "spinpdr/config/ini.h"
#include "spinpdr/render/options.h"
#include "spinpdr/render/ticks.h"

namespace spinpdr::render {
namespace {

TEST(NiceNumber, RoundsToOneTwoFiveTimesAPowerOfTen) {
  EXPECT_DOUBLE_EQ(nice_number(1.4, true), 1.0);
  EXPECT_DOUBLE_EQ(nice_number(2.9, true), 2.0);
  EXPECT_DOUBLE_EQ(nice_number(6.9, true), 5.0);
  EXPECT_DOUBLE_EQ(nice_number(7.1, true), 10.0);
  EXPECT_DOUBLE_EQ(nice_number(0.029, true), 0.02);
  EXPECT_DOUBLE_EQ(nice_number(0.031, true), 0.05);
  EXPECT_DOUBLE_EQ(nice_number(1.1, false), 2.0);
  EXPECT_DOUBLE_EQ(nice_number(2.0, false), 2.0);
  EXPECT_DOUBLE_EQ(nice_number(340.0, false), 500.0);
}

TEST(NiceTicks, CoverTheRangeAtANiceSpacing) {
  const auto t = nice_ticks(0.0, 10.0, 8);
  EXPECT_DOUBLE_EQ(t.spacing, 1.0);
  ASSERT_EQ(t.values.size(), 11u);
  EXPECT_DOUBLE_EQ(t.values.front(), 0.0);
  EXPECT_DOUBLE_EQ(t.values.back(), 10.0);
  const auto u = nice_ticks(-3.7, 41.2, 5);
  EXPECT_DOUBLE_EQ(u.spacing, 10.0);
  EXPECT_EQ(u.values, (std::vector<double>{0.0, 10.0, 20.0, 30.0, 40.0}));
  // Ticks counted by index: 0.1 steps do not drift (0.30000000000000004 and the like).
  const auto v = nice_ticks(0.0, 0.5, 6);
  ASSERT_EQ(v.values.size(), 6u);
  EXPECT_DOUBLE_EQ(v.values[3], 0.3);
}

TEST(NiceTicks, DegenerateRangeWidens) {
  const auto t = nice_ticks(5.0, 5.0, 5);
  EXPECT_GE(t.values.size(), 2u);
  double lo = 0.3, hi = 9.2;
  widen_to_ticks(lo, hi, 8);
  EXPECT_DOUBLE_EQ(lo, 0.0);
  EXPECT_DOUBLE_EQ(hi, 10.0);
}

TEST(RenderOptions, LoadsTheRenderSection) {
  const auto ini = config::Ini::parse(
      "[render]\nwidth_px = 640\nheight_px = 480\nfigures = map, spin\nstep_window_s = 5\n",
      "r.ini", ".");
  const auto o = RenderOptions::load(ini);
  EXPECT_EQ(o.width_px, 640);
  EXPECT_EQ(o.height_px, 480);
  EXPECT_TRUE(o.enabled("map"));
  EXPECT_TRUE(o.enabled("spin"));
  EXPECT_FALSE(o.enabled("heading"));
  EXPECT_DOUBLE_EQ(o.step_window_s, 5.0);
  const auto defaults = RenderOptions::load(config::Ini::parse("", "empty.ini", "."));
  EXPECT_EQ(defaults.figures.size(), known_figures().size());
}

// What loading `text` as a [render] INI says: its error message, or "no error".
std::string load_message(const std::string& text) {
  try {
    RenderOptions::load(config::Ini::parse(text, "r.ini", "."));
  } catch (const config::ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(RenderOptions, RejectsUnknownKeysFiguresAndSizes) {
  EXPECT_NE(load_message("[render]\nwidht_px = 640\n").find("r.ini:2"), std::string::npos);
  EXPECT_NE(load_message("[render]\nwidht_px = 640\n").find("width_px"), std::string::npos);
  const auto fig = load_message("[render]\nfigures = map, hedaing\n");
  EXPECT_NE(fig.find("r.ini:2"), std::string::npos) << fig;
  EXPECT_NE(fig.find("did you mean 'heading'"), std::string::npos) << fig;
  EXPECT_NE(load_message("[render]\nwidth_px = 10\n").find("r.ini:2"), std::string::npos);
}

TEST(RenderOptions, AlgorithmsChooseTheTracksDerivedOnesFollow) {
  const auto all = RenderOptions::load(config::Ini::parse("", "empty.ini", "."));
  EXPECT_TRUE(all.draws("magnetic"));
  EXPECT_TRUE(all.draws("someone_elses"));
  const auto o = RenderOptions::load(
      config::Ini::parse("[render]\nalgorithms = spincal, fused\n", "r.ini", "."));
  EXPECT_TRUE(o.draws("spincal"));
  EXPECT_TRUE(o.draws("spincal_pf_smooth"));
  EXPECT_TRUE(o.draws("fused"));
  EXPECT_FALSE(o.draws("magnetic"));
  EXPECT_FALSE(o.draws("spincal3d"));  // a longer name, not one derived from spincal
  EXPECT_FALSE(o.draws("someone_elses"));
}

TEST(RenderOptions, RejectsUnknownAlgorithmsNamingFileAndLine) {
  const auto typo = load_message("[render]\nwidth_px = 640\nalgorithms = spincal, madgwik\n");
  EXPECT_NE(typo.find("r.ini:3: [render] algorithms: unknown algorithm 'madgwik'"),
            std::string::npos)
      << typo;
  EXPECT_NE(typo.find("did you mean 'madgwick'"), std::string::npos) << typo;
  EXPECT_NE(load_message("[render]\nalgorithms =\n").find("r.ini:2"), std::string::npos);
  EXPECT_NE(load_message("[render]\nalgorithms = spincal,\n").find("r.ini:2"), std::string::npos);
}

}  // namespace
}  // namespace spinpdr::render
