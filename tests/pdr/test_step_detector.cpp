#include "spinpdr/pdr/step_detector.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <vector>

#include "spinpdr/pdr/step_length.h"

namespace spinpdr::pdr {
namespace {

// |a| = g + amp sin(2 pi f t) for `seconds`, after 2 s of standing; returns the steps.
std::vector<StepEvent> detect(double amp_mps2, double f_hz, double seconds,
                              const StepDetectionParams& p = {}) {
  StepDetector d(p, 100.0);
  std::vector<StepEvent> steps;
  for (int i = 0; i < static_cast<int>((2.0 + seconds) * 100.0); ++i) {
    const double t = i / 100.0;
    const double a = 9.81 + (t < 2.0 ? 0.0 : amp_mps2 * std::sin(2.0 * M_PI * f_hz * (t - 2.0)));
    if (auto s = d.update(t, a)) steps.push_back(*s);
  }
  return steps;
}

TEST(StepDetector, OnePeakPerCycleAboveTheThreshold) {
  // 1.8 Hz for 10 s: 18 cycles; at 1.8 Hz the 5 Hz low-pass keeps ~98% of a 3 m/s^2 swing.
  const auto steps = detect(3.0, 1.8, 10.0);
  ASSERT_EQ(steps.size(), 18u);
  for (std::size_t i = 1; i < steps.size(); ++i) {
    EXPECT_NEAR(steps[i].t_s - steps[i - 1].t_s, 1.0 / 1.8, 0.011);  // one sample of jitter
    EXPECT_NEAR(steps[i].peak_mps2, 9.81 + 3.0 * 0.98, 0.1);
    EXPECT_NEAR(steps[i].valley_mps2, 9.81 - 3.0 * 0.98, 0.1);
  }
}

TEST(StepDetector, PeaksBelowTheThresholdAreNotSteps) {
  EXPECT_TRUE(detect(1.0, 1.8, 10.0).empty());  // peaks at 10.8 < 11 m/s^2
}

TEST(StepDetector, MinimumIntervalDropsPeaksThatComeTooSoon) {
  // 3 Hz peaks are 0.333 s apart: the 0.4 s rule keeps every other one.
  const auto steps = detect(3.0, 3.0, 10.0);
  EXPECT_EQ(steps.size(), 15u);
  StepDetectionParams loose;
  loose.min_interval_s = 0.3;
  EXPECT_EQ(detect(3.0, 3.0, 10.0, loose).size(), 30u);
}

TEST(StepDetector, AdaptiveThresholdFindsLowPeaksThatThePaperMisses) {
  // A hand-held phone: peaks of 10.8 m/s^2, under the paper's 11.
  StepDetectionParams adaptive;
  adaptive.method = StepMethod::adaptive;
  EXPECT_TRUE(detect(1.0, 1.8, 10.0).empty());
  // 18 cycles; the running level needs about a window (2 s) to settle from standing, which
  // may cost the first step or two.
  const auto steps = detect(1.0, 1.8, 10.0, adaptive);
  EXPECT_GE(steps.size(), 16u);
  EXPECT_LE(steps.size(), 18u);
}

TEST(StepDetector, AdaptiveIgnoresRipplesBelowTheProminence) {
  StepDetectionParams adaptive;
  adaptive.method = StepMethod::adaptive;
  EXPECT_TRUE(detect(0.3, 1.8, 10.0, adaptive).empty());    // 0.6 m/s^2 peak-to-valley < 1.0
  EXPECT_EQ(detect(3.0, 3.0, 10.0, adaptive).size(), 15u);  // and keeps the 0.4 s rule
}

// Steps of peak-to-valley `range` every `period_s` from t0_s for `count` steps.
void add_steps(std::vector<StepEvent>& v, double t0_s, double period_s, int count,
               std::initializer_list<double> ranges) {
  const std::vector<double> r(ranges);
  for (int k = 0; k < count; ++k) {
    const double range = r[static_cast<std::size_t>(k) % r.size()];
    v.push_back({t0_s + period_s * k, 9.0 + range, 9.0});
  }
}

TEST(StandingSteps, TheWeakPeaksOfAStandAndNoWalkingStep) {
  // 40 walking steps (ranges 2.5-3.5 m/s^2, median 3), a 30 s stand with 8 weak peaks
  // (0.7-1.2, under 0.4 x 3 = 1.2) 3 s apart, and 40 more walking steps. The stand's first and
  // last peaks are 3 s from the walking ones, beyond the 2 s window.
  std::vector<StepEvent> steps;
  add_steps(steps, 0.0, 0.5, 40, {2.5, 3.0, 3.5});
  add_steps(steps, 22.5, 3.0, 8, {0.7, 1.1, 0.9});
  add_steps(steps, 46.5, 0.5, 40, {3.5, 2.5, 3.0});
  const auto standing = standing_steps(steps, 2.0, 0.4);
  ASSERT_EQ(standing.size(), steps.size());
  for (std::size_t i = 0; i < steps.size(); ++i)
    EXPECT_EQ(standing[i], i >= 40 && i < 48) << "step " << i << " at " << steps[i].t_s << " s";
}

TEST(StandingSteps, OneStrongPeakAmongWeakOnesIsStillStanding) {
  // A median, not a mean: a 4 m/s^2 jolt within 2 s of two weak peaks is part of the stand.
  std::vector<StepEvent> steps;
  add_steps(steps, 0.0, 0.5, 40, {3.0});
  add_steps(steps, 25.0, 1.0, 3, {0.8, 4.0, 0.8});
  add_steps(steps, 35.0, 0.5, 40, {3.0});
  const auto standing = standing_steps(steps, 2.0, 0.4);
  EXPECT_TRUE(standing[40] && standing[41] && standing[42]);
  EXPECT_EQ(std::count(standing.begin(), standing.end(), true), 3);
}

TEST(StandingSteps, AGentleWalkerLosesNothingAndRatioZeroKeepsAll) {
  // The limit follows the walk's own median: uniformly weak steps are walking.
  std::vector<StepEvent> steps;
  add_steps(steps, 0.0, 0.6, 100, {0.8, 1.0, 0.9});
  const auto gentle = standing_steps(steps, 2.0, 0.4);
  EXPECT_EQ(std::count(gentle.begin(), gentle.end(), true), 0);
  add_steps(steps, 70.0, 3.0, 5, {0.1});
  const auto none = standing_steps(steps, 2.0, 0.0);
  EXPECT_EQ(std::count(none.begin(), none.end(), true), 0);
  EXPECT_TRUE(standing_steps({}, 2.0, 0.4).empty());
}

TEST(StepLength, LinearAndWeinbergModels) {
  EXPECT_DOUBLE_EQ(linear_step_length_m(15.0, 7.0, 0.052), 0.416);
  EXPECT_DOUBLE_EQ(weinberg_step_length_m(13.81, 5.81, 0.5), 0.5 * std::pow(8.0, 0.25));
  EXPECT_EQ(linear_step_length_m(7.0, 9.0, 0.052), 0.0);  // never negative
  StepLengthParams w;
  w.model = StepModel::weinberg;
  EXPECT_DOUBLE_EQ(step_length_m(w, {0.0, 13.81, 5.81}), 0.42 * std::pow(8.0, 0.25));
  const auto bad = config::Ini::parse("[step_length]\nmodel = wienberg\n", "r.ini", ".");
  EXPECT_THROW(StepLengthParams::load(bad), config::ConfigError);
}

}  // namespace
}  // namespace spinpdr::pdr
