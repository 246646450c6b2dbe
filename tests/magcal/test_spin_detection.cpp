#include "spinpdr/magcal/spin_detection.h"

#include <gtest/gtest.h>

#include <limits>

#include "spinpdr/config/ini.h"
#include "synthetic.h"

namespace spinpdr::magcal {
namespace {

using test::RateSegment;

// A phone gyro: 0.6 deg/s white noise per 100 Hz sample and a 0.3 deg/s bias.
constexpr double kNoise_radps = 0.01;
constexpr double kBias_radps = 0.005;

test::RateSeries profile(const std::vector<RateSegment>& segments, std::uint64_t seed = 1) {
  return test::rate_series(segments, 100.0, kNoise_radps, kBias_radps, seed);
}

void expect_no_spin(const SpinDetectionResult& r, const std::string& fragment) {
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error.rfind("no spin found", 0), 0u) << r.error;
  EXPECT_NE(r.error.find(fragment), std::string::npos) << r.error;
}

TEST(DetectSpin, FindsThreeTurnsBeforeWalking) {
  // Truth: the spin runs from the start of the ramp up (5 s) to the end of the ramp down
  // (14.5 s) with exactly 3 turns. The edges sit within 0.2 s (the raw rate passes the
  // 10 deg/s edge level 0.04 s into a 0.5 s ramp), and the turns within 0.05: the ramp parts
  // lost at the edges are 0.2 deg each, the bias adds 0.3 deg/s * 9.5 s = 2.9 deg (0.008 turns)
  // and the noise 0.6 deg/s * 0.01 s * sqrt(950) = 0.2 deg.
  for (const double peak_dps : {120.0, -120.0}) {
    SCOPED_TRACE("peak " + std::to_string(peak_dps));
    const auto p = profile(test::spin_then_walk(3.0, peak_dps));
    const auto r = detect_spin(p.t_s, p.rate_radps, {});
    ASSERT_TRUE(r.ok()) << r.error;
    const auto& w = *r.spin;
    EXPECT_NEAR(w.start_s, 5.0, 0.2);
    EXPECT_NEAR(w.end_s, 5.0 + test::spin_duration_s(), 0.2);
    EXPECT_NEAR(w.turns, 3.0, 0.05);
    EXPECT_EQ(w.direction,
              peak_dps > 0 ? SpinDirection::counter_clockwise : SpinDirection::clockwise);
    // 1080 deg over 9.5 s; the edges' 0.2 s and the turn error's 0.05 turns allow 4 deg/s.
    EXPECT_NEAR(w.mean_rate_dps, 1080.0 / 9.5, 4.0);
    EXPECT_FALSE(w.overridden);
    EXPECT_TRUE(w.rate_known);
    EXPECT_DOUBLE_EQ(w.origin_s, p.t_s.front());
    EXPECT_DOUBLE_EQ(p.t_s[w.first_index] - p.t_s.front(), w.start_s);
    EXPECT_DOUBLE_EQ(p.t_s[w.end_index - 1] - p.t_s.front(), w.end_s);
  }
}

TEST(DetectSpin, FindsNothingInWalkingOnly) {
  // Sway of +-30 deg/s and a 90 deg corner at 90 deg/s: the corner exceeds 45 deg/s, but only
  // for about 0.6 s and a quarter turn.
  const auto p = profile(
      {{20.0, 0.0, 0.0, 30.0, 0.9}, {1.0, 90.0, 90.0, 30.0, 0.9}, {20.0, 0.0, 0.0, 30.0, 0.9}});
  expect_no_spin(detect_spin(p.t_s, p.rate_radps, {}), "(needs 1.50 turns and 2.0 s)");
  const auto walk = profile({{30.0, 0.0, 0.0, 30.0, 0.9}});
  expect_no_spin(detect_spin(walk.t_s, walk.rate_radps, {}), "never reaches 45 deg/s");
}

TEST(DetectSpin, RejectsASpinWithTooFewTurns) {
  const auto p = profile(test::spin_then_walk(1.0));
  expect_no_spin(detect_spin(p.t_s, p.rate_radps, {}), "the largest turn has 1.0");
  SpinDetectionParams one_turn;
  one_turn.min_turns = 0.9;
  const auto r = detect_spin(p.t_s, p.rate_radps, one_turn);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_NEAR(r.spin->turns, 1.0, 0.05);
}

TEST(DetectSpin, ChoosesTheFirstQualifyingWindow) {
  // A short fast turn (1 s at 180 deg/s: half a turn), then a 2-turn spin, then a 4-turn one.
  const auto p = profile({{3.0, 0.0, 0.0},
                          {1.0, 180.0, 180.0},
                          {3.0, 0.0, 0.0},
                          {6.0, -120.0, -120.0},
                          {3.0, 0.0, 0.0},
                          {12.0, 120.0, 120.0},
                          {2.0, 0.0, 0.0}});
  const auto r = detect_spin(p.t_s, p.rate_radps, {});
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_NEAR(r.spin->start_s, 7.0, 0.2);
  EXPECT_NEAR(r.spin->end_s, 13.0, 0.2);
  EXPECT_NEAR(r.spin->turns, 2.0, 0.05);
  EXPECT_EQ(r.spin->direction, SpinDirection::clockwise);
}

TEST(DetectSpin, KeepsOneWindowWhenTheSpinSlowsDownBriefly) {
  // 120 deg/s, a second at 25 deg/s (below the threshold, above the edge level), 120 deg/s.
  const auto p = profile({{2.0, 0.0, 0.0},
                          {5.0, 120.0, 120.0},
                          {1.0, 25.0, 25.0},
                          {5.0, 120.0, 120.0},
                          {2.0, 0.0, 0.0}});
  const auto r = detect_spin(p.t_s, p.rate_radps, {});
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_NEAR(r.spin->start_s, 2.0, 0.2);
  EXPECT_NEAR(r.spin->end_s, 13.0, 0.2);
  EXPECT_NEAR(r.spin->turns, (1200.0 + 25.0) / 360.0, 0.05);
}

TEST(DetectSpin, HandlesUnevenSampling) {
  auto p = profile(test::spin_then_walk());
  // Keep a pseudo-random 60% of the samples: gaps of 10 to 50 ms.
  std::mt19937_64 rng(4);
  std::bernoulli_distribution keep(0.6);
  std::vector<double> t, rate;
  for (std::size_t i = 0; i < p.t_s.size(); ++i)
    if (i == 0 || keep(rng)) {
      t.push_back(p.t_s[i]);
      rate.push_back(p.rate_radps[i]);
    }
  const auto r = detect_spin(t, rate, {});
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_NEAR(r.spin->start_s, 5.0, 0.2);
  EXPECT_NEAR(r.spin->end_s, 14.5, 0.2);
  EXPECT_NEAR(r.spin->turns, 3.0, 0.05);
}

TEST(DetectSpin, OverrideTakesTheGivenWindow) {
  const auto p = profile(test::spin_then_walk());
  SpinDetectionParams params;
  params.start_s = 6.0;
  params.end_s = 9.0;
  const auto r = detect_spin(p.t_s, p.rate_radps, params);
  ASSERT_TRUE(r.ok()) << r.error;
  EXPECT_TRUE(r.spin->overridden);
  EXPECT_NEAR(r.spin->start_s, 6.0, 1e-6);
  EXPECT_NEAR(r.spin->end_s, 9.0, 1e-6);
  EXPECT_NEAR(r.spin->turns, 1.0, 0.01);  // 3 s at 120 deg/s
  EXPECT_EQ(r.spin->end_index - r.spin->first_index, 301u);

  // Without rates (no gyro) the window still stands, with no turn figures.
  const auto blind = detect_spin(p.t_s, {}, params);
  ASSERT_TRUE(blind.ok()) << blind.error;
  EXPECT_FALSE(blind.spin->rate_known);
  EXPECT_EQ(blind.spin->turns, 0.0);
  // Detection itself needs the rates.
  EXPECT_NE(detect_spin(p.t_s, {}, {}).error.find("but 0 rates"), std::string::npos);
}

TEST(DetectSpin, OverrideErrors) {
  const auto p = profile(test::spin_then_walk());
  SpinDetectionParams late;
  late.start_s = 30.0;
  late.end_s = 60.0;
  auto r = detect_spin(p.t_s, p.rate_radps, late);
  EXPECT_NE(r.error.find("ends after the last sample (37.50 s)"), std::string::npos) << r.error;
  SpinDetectionParams half;
  half.start_s = 3.0;
  r = detect_spin(p.t_s, p.rate_radps, half);
  EXPECT_NE(r.error.find("start_s and end_s go together"), std::string::npos) << r.error;
  SpinDetectionParams reversed;
  reversed.start_s = 9.0;
  reversed.end_s = 6.0;
  r = detect_spin(p.t_s, p.rate_radps, reversed);
  EXPECT_NE(r.error.find("needs 0 <= start_s < end_s"), std::string::npos) << r.error;
}

TEST(DetectSpin, RejectsBadSeries) {
  const std::vector<double> t = {0.0, 0.01, 0.02, 0.03};
  EXPECT_NE(detect_spin(t, {0.0, 0.0, 0.0}, {}).error.find("4 times but 3 rates"),
            std::string::npos);
  EXPECT_NE(detect_spin({0.0, 0.01, 0.01, 0.03}, {0, 0, 0, 0}, {})
                .error.find("not increasing at sample 2"),
            std::string::npos);
  EXPECT_NE(detect_spin(t, {0, std::numeric_limits<double>::quiet_NaN(), 0, 0}, {})
                .error.find("rate 1 is not finite"),
            std::string::npos);
  EXPECT_NE(detect_spin({0.0}, {0.0}, {}).error.find("at least 2 samples"), std::string::npos);
}

TEST(SpinDetectionParams, DefaultsWithoutTheSection) {
  const auto p = SpinDetectionParams::load(config::Ini::parse("[input]\n", "run.ini", "/d"));
  const SpinDetectionParams defaults;
  EXPECT_FALSE(p.start_s.has_value());
  EXPECT_FALSE(p.end_s.has_value());
  EXPECT_EQ(p.min_rate_dps, defaults.min_rate_dps);
  EXPECT_EQ(p.min_turns, 1.5);
  EXPECT_EQ(p.min_coverage_deg, 270.0);
}

TEST(SpinDetectionParams, LoadsEveryKey) {
  const auto ini = config::Ini::parse(
      "[spin_calibration]\nstart_s = 4.5\nend_s = 15\nmin_rate_dps = 60\nedge_rate_dps = 5\n"
      "min_turns = 2\nmin_duration_s = 3\nsmoothing_s = 0.25\nmin_coverage_deg = 300\n"
      "max_residual_pct = 10\n",
      "run.ini", "/d");
  const auto p = SpinDetectionParams::load(ini);
  EXPECT_EQ(p.start_s, 4.5);
  EXPECT_EQ(p.end_s, 15.0);
  EXPECT_EQ(p.min_rate_dps, 60.0);
  EXPECT_EQ(p.edge_rate_dps, 5.0);
  EXPECT_EQ(p.min_turns, 2.0);
  EXPECT_EQ(p.min_duration_s, 3.0);
  EXPECT_EQ(p.smoothing_s, 0.25);
  EXPECT_EQ(p.fit_params().min_coverage_deg, 300.0);
  EXPECT_EQ(p.fit_params().max_residual_pct, 10.0);
}

void expect_config_error(const std::string& text, const std::string& fragment) {
  const auto ini = config::Ini::parse(text, "run.ini", "/d");
  try {
    (void)SpinDetectionParams::load(ini);
    ADD_FAILURE() << "no ConfigError; expected: " << fragment;
  } catch (const config::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}

TEST(SpinDetectionParams, RejectsBadConfiguration) {
  expect_config_error("[spin_calibration]\nmin_turn = 2\n", "run.ini:2");  // unknown, a typo
  expect_config_error("[spin_calibration]\nmin_turn = 2\n", "min_turns");  // the suggestion
  expect_config_error("[spin_calibration]\nstart_s = 3\n",
                      "run.ini:2: [spin_calibration] start_s and end_s go together: end_s is "
                      "missing");
  expect_config_error("[spin_calibration]\nend_s = 3\n", "start_s is missing");
  expect_config_error("[spin_calibration]\nstart_s = 9\nend_s = 6\n",
                      "run.ini:3: [spin_calibration] end_s 6 must be after start_s 9");
  expect_config_error("[spin_calibration]\nmin_coverage_deg = 400\n", "outside [0, 360]");
  expect_config_error("[spin_calibration]\nstart_s = -1\nend_s = 3\n", "outside");
  expect_config_error("[spin_calibration]\nmin_rate_dps = 20\nedge_rate_dps = 30\n",
                      "edge_rate_dps 30.0 exceeds min_rate_dps 20.0");
}

}  // namespace
}  // namespace spinpdr::magcal
