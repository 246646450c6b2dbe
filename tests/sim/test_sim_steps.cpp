// The paper's step detector (5 Hz low-pass of |a|, peaks above 11 m/s^2 at least 0.4 s apart;
// written in sim_test_util.cpp) must find every simulated step of the chest scenarios, and
// the peak-to-valley of |a| must grow with the step length, as the linear model L = k (max -
// min) assumes. Prints the k that fits the walker.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <utility>

#include "sim_test_util.h"

namespace spinpdr::sim {
namespace {

struct StepCheck {
  std::size_t detected = 0, matched = 0, extra = 0;
  std::vector<double> lengths, peak_to_valleys;
  double lo = 1e9, hi = -1e9;  // filtered |a| while walking
};

// Each true step must have one detection within [-0.05, +0.15] s (the 5 Hz filter delays
// the peak by about 50 ms); a detection matching nothing is an extra step.
StepCheck check(const std::vector<double>& t, const std::vector<double>& norm, double rate_hz,
                const std::vector<core::TrueStep>& truth, double walk_start, double walk_end) {
  StepCheck c;
  const auto found = test::detect_steps(t, norm, rate_hz);
  c.detected = found.size();
  std::size_t j = 0;
  double last_matched_t = -1e9;
  for (const auto& d : found) {
    while (j < truth.size() && truth[j].t_s < d.t_s - 0.15) ++j;
    if (j < truth.size() && d.t_s - truth[j].t_s >= -0.05 && d.t_s - truth[j].t_s <= 0.15) {
      ++c.matched;
      // k pairs: not the starting and the closing half steps (torso travel half a foot step).
      if (d.t_s - last_matched_t < 1.0 && j > 0 && j + 1 < truth.size()) {
        c.lengths.push_back(*truth[j].length_m);
        c.peak_to_valleys.push_back(d.peak_to_valley_mps2);
      }
      last_matched_t = d.t_s;
      ++j;
    } else {
      ++c.extra;
    }
  }
  const auto f = test::lowpass_5hz(norm, rate_hz);
  for (std::size_t i = 0; i < t.size(); ++i)
    if (t[i] > walk_start + 2.0 && t[i] < walk_end - 2.0)
      c.lo = std::min(c.lo, f[i]), c.hi = std::max(c.hi, f[i]);
  return c;
}

double mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s / v.size();
}

void expect_realistic(const StepCheck& c, std::size_t true_steps, const std::string& name) {
  EXPECT_EQ(c.matched, true_steps) << name;
  EXPECT_EQ(c.extra, 0u) << name;
  // A real chest-worn Xsens walk (shared datasets): |a| 6.7 .. 15.5 after the filter,
  // peak-to-valley 5.5 .. 8.5 m/s^2 per 0.7 m step; over thousands of steps the extremes
  // reach a little further.
  EXPECT_GT(c.lo, 5.0) << name;
  EXPECT_LT(c.hi, 17.0) << name;
  const double mL = mean(c.lengths), mP = mean(c.peak_to_valleys);
  EXPECT_GT(mP, 5.5) << name;
  EXPECT_LT(mP, 9.0) << name;
  double cov = 0, vl = 0, vp = 0;
  for (std::size_t i = 0; i < c.lengths.size(); ++i) {
    cov += (c.lengths[i] - mL) * (c.peak_to_valleys[i] - mP);
    vl += (c.lengths[i] - mL) * (c.lengths[i] - mL);
    vp += (c.peak_to_valleys[i] - mP) * (c.peak_to_valleys[i] - mP);
  }
  const double corr = cov / std::sqrt(vl * vp);
  // Proportional: the regression slope of (max - min) on L is close to 1 / k (no intercept).
  const double slope = cov / vl;
  EXPECT_GT(corr, 0.7) << name << ": peak-to-valley must grow with the step length";
  EXPECT_NEAR(slope * mL / mP, 1.0, 0.25) << name << ": not proportional to the step length";
  std::cout << "[ k-fit    ] " << name << ": " << c.matched << "/" << true_steps << " steps found, "
            << c.extra << " extra; k = mean L / mean (max - min) = " << mL / mP << " (mean L " << mL
            << " m, mean max-min " << mP << " m/s^2, corr " << corr << "); walking |a| " << c.lo
            << " .. " << c.hi << "\n";
}

void check_run(const std::string& name) {
  const auto& run = test::simulated(name);
  std::vector<double> t, norm;
  for (const auto& s : run.samples) t.push_back(s.t_s), norm.push_back(s.acc_mps2.norm());
  const auto c = check(t, norm, run.meta["rate_hz"], run.steps, run.meta["walk_start_s"],
                       run.meta["walk_end_s"]);
  expect_realistic(c, run.steps.size(), name);
}

TEST(PaperStepDetector, FindsEveryStepOfThePaperLoop) {
  check_run("paper_loop150");
}

TEST(PaperStepDetector, FindsEveryStepWithAPhoneJitterAndDrops) {
  check_run("indoor_disturbed");
}

TEST(PaperStepDetector, FindsEveryStepOfTheFloorPlanWalk) {
  const auto map = test::load("office_floorplan").route.map_path;
  if (!std::filesystem::exists(map))
    GTEST_SKIP() << map << " not found (Debian package mrpt-common): floor-plan walk not checked";
  check_run("office_floorplan");
}

// The simulated |a| against time, generated in memory (no files).
std::pair<std::vector<double>, std::vector<double>> acc_norms(const Scenario& sc,
                                                              const World& world) {
  ImuErrorModel errors = make_error_model(sc);
  std::vector<double> t, norm;
  generate_samples(sc, world, errors, [&](const SimSample& s) {
    t.push_back(s.imu.t_s);
    norm.push_back(s.imu.acc_mps2.norm());
  });
  return {t, norm};
}

TEST(PaperStepDetector, FindsEveryStepOfTheOneHourWalk) {
  // Generated in memory (no files) to keep the test quick.
  const Scenario sc = test::load("long_1h");
  const World world = build_world(sc);
  const auto [t, norm] = acc_norms(sc, world);
  std::vector<core::TrueStep> truth;
  for (const auto& s : world.walker->steps()) truth.push_back({s.t_s, s.length_m});
  EXPECT_NEAR(t.back() - t.front(), 3600.0, 30.0);
  const auto c =
      check(t, norm, sc.rate_hz, truth, world.walker->walk_start_s(), world.walker->walk_end_s());
  expect_realistic(c, truth.size(), "long_1h");
}

TEST(PaperStepDetector, FindsEveryStepOfTheStartStopWalk) {
  // Six bouts with 4 s stands: every bout is a whole walk of its own (a starting and a
  // closing half step), the bouts add up to the route, and the person stands in between.
  const Scenario sc = test::load("start_stop");
  const World world = build_world(sc);
  const Walker& w = *world.walker;
  ASSERT_EQ(w.bouts().size(), 6u);
  EXPECT_NEAR(w.walk_distance_m(), world.walker->path().length_m(), 1e-9);
  for (std::size_t k = 1; k < w.bouts().size(); ++k) {
    EXPECT_NEAR(w.bouts()[k].start_s() - w.bouts()[k - 1].end_s(), 4.0, 1e-9);
    const double a = w.bouts()[k - 1].end_s() + 1.0, b = w.bouts()[k].start_s() - 1.0;
    EXPECT_EQ(w.gait_at(a).s_m.v, w.gait_at(b).s_m.v) << "bout " << k;  // standing
    EXPECT_EQ(w.gait_at(a).s_m.d, 0.0);
  }
  const auto [t, norm] = acc_norms(sc, world);
  std::vector<core::TrueStep> truth;
  for (const auto& s : w.steps()) truth.push_back({s.t_s, s.length_m});
  // Detection only: expect_realistic's k pairs leave out the walk's two half steps, not the
  // ten more between bouts.
  const auto c = check(t, norm, sc.rate_hz, truth, w.walk_start_s(), w.walk_end_s());
  EXPECT_EQ(c.matched, truth.size());
  EXPECT_EQ(c.extra, 0u);
}

}  // namespace
}  // namespace spinpdr::sim
