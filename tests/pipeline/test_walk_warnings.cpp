// The warnings a user needs before trusting a run: wrong axes, no steps, steps or distance
// far off their truth.
#include "spinpdr/pipeline/walk_warnings.h"

#include <gtest/gtest.h>

#include "spinpdr/config/ini.h"
#include "spinpdr/pipeline/run.h"
#include "test_support.h"

namespace spinpdr::pipeline {
namespace {

const std::string kSource = SPINPDR_SOURCE_DIR;

TEST(StepWarnings, NoStepsIsSaidWithWhatToCheck) {
  StepFacts f;
  f.acc_samples = 1000;
  const auto w = step_warnings(f);
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("no steps detected"), std::string::npos) << w[0];
  EXPECT_NE(w[0].find("up_axis"), std::string::npos) << w[0];
  // Without an accelerometer the run already says why there are no steps.
  EXPECT_TRUE(step_warnings(StepFacts{}).empty());
}

TEST(StepWarnings, CountAndDistanceWarnOnlyBeyondTwentyPercent) {
  StepFacts f;
  f.acc_samples = 1000;
  f.detected = 120;
  f.true_steps = 100;
  f.estimated_distance_m = 120.0;
  f.walked_distance_m = 100.0;
  f.walked_distance_source = "ground_truth";
  EXPECT_TRUE(step_warnings(f).empty())
      << test::joined_lines(step_warnings(f));  // 20 % is not beyond
  f.detected = 79;
  f.estimated_distance_m = 121.0;
  const auto w = step_warnings(f);
  ASSERT_EQ(w.size(), 2u) << test::joined_lines(w);
  EXPECT_NE(w[0].find("79 steps detected against 100 true steps (-21 %)"), std::string::npos)
      << w[0];
  EXPECT_NE(w[1].find("121.0 m against 100.0 m walked (ground_truth, +21 %)"), std::string::npos)
      << w[1];
  EXPECT_NE(w[1].find("spinpdr fit-steps"), std::string::npos) << w[1];
}

TEST(StepWarnings, StepsLongerThanAWalkersAreCountedWithTheLongest) {
  StepFacts f;
  f.acc_samples = 1000;
  f.detected = 437;
  EXPECT_TRUE(step_warnings(f).empty()) << test::joined_lines(step_warnings(f));
  f.long_steps = 3;
  f.longest_step_m = 18.14;
  f.longest_step_after_s = 276.04;
  const auto w = step_warnings(f);
  ASSERT_EQ(w.size(), 1u) << test::joined_lines(w);
  EXPECT_EQ(w[0].rfind("3 of 437 steps are longer than 1.5 m, more than a walker's (the longest "
                       "18.1 m at 276.0 s)",
                       0),
            0u)
      << w[0];
}

TEST(FloorWarning, AWalkOverSeveralFloorsSaysWhichAndHowOften) {
  EXPECT_FALSE(floor_warning({}));
  EXPECT_FALSE(floor_warning({{0, 0, 0, 2}, {1, 5, 0, 2}}));
  const auto w = floor_warning({{0, 0, 0, -2}, {1, 5, 0, 0}, {2, 5, 5, -2}, {3, 0, 0, -2}});
  ASSERT_TRUE(w);
  EXPECT_EQ(w->rfind("the waypoints lie on floors -2, 0 and the walk changes floor 2 times", 0), 0u)
      << *w;
}

RunOutcome run_ini(const test::TempDir& dir, const std::string& body) {
  test::write_bytes(dir.file("run.ini"), body);
  return run(RunConfig::load(config::Ini::load(dir.file("run.ini"))), dir.file("out"));
}

TEST(RunWarnings, WrongUpAxisIsNamedWithTheLineToWrite) {
  test::TempDir dir;
  const auto out = run_ini(dir, "[input]\nrawlog = " + kSource +
                                    "/rawlogs/xsens_k_calibration_test1.rawlog\n"
                                    "[sensor]\nup_axis = +y\nforward_axis = +z\n"
                                    "[heading]\nalgorithms = magnetic\n");
  const std::string w = test::joined_lines(out.metrics.warnings);
  EXPECT_NE(w.find("gravity lies along +x"), std::string::npos) << w;
  EXPECT_NE(w.find("write up_axis = +x in [sensor]"), std::string::npos) << w;
  EXPECT_EQ(test::joined_lines(out.warnings), w);  // what the CLI prints is what metrics.json keeps

  // The right axes: no word about them.
  const auto right = run_ini(dir, "[input]\nrawlog = " + kSource +
                                      "/rawlogs/xsens_k_calibration_test1.rawlog\n"
                                      "[sensor]\nup_axis = +x\nforward_axis = +z\n"
                                      "[heading]\nalgorithms = magnetic\n");
  EXPECT_EQ(test::joined_lines(right.metrics.warnings).find("gravity"), std::string::npos)
      << test::joined_lines(right.metrics.warnings);
}

TEST(RunWarnings, ARunWithoutStepsSaysSo) {
  test::TempDir dir;
  // A peak threshold no chest walk reaches.
  const auto out = run_ini(dir, "[input]\nrawlog = " + kSource +
                                    "/rawlogs/xsens_k_calibration_test1.rawlog\n"
                                    "[sensor]\nup_axis = +x\nforward_axis = +z\n"
                                    "[step_detection]\nmin_peak_mps2 = 40\n"
                                    "[heading]\nalgorithms = magnetic\n");
  EXPECT_EQ(out.metrics.steps.detected, 0u);
  EXPECT_NE(test::joined_lines(out.metrics.warnings).find("no steps detected"), std::string::npos)
      << test::joined_lines(out.metrics.warnings);
}

TEST(RunWarnings, APoorSpinFitIsSaidAndTheFitStillUsed) {
  test::TempDir dir;
  // The simulated spin fits within 3.8 % of its radius: poor against a 5 % limit (above half
  // of it), fine against the default 20 %.
  const std::string body = "[input]\nrawlog = " + kSource +
                           "/rawlogs/paper_loop150.rawlog\n"
                           "[sensor]\nup_axis = +x\nforward_axis = +z\n"
                           "[heading]\nalgorithms = spincal\n";
  const auto strict = run_ini(dir, body + "[spin_calibration]\nmax_residual_pct = 5\n");
  const std::string w = test::joined_lines(strict.metrics.warnings);
  EXPECT_NE(w.find("the spin's ellipse fit is poor (residual 3.8 % of the radius; rejected "
                   "above 5.0 %)"),
            std::string::npos)
      << w;
  EXPECT_EQ(eval::find(strict.metrics.algorithms, "spincal")->calibration, "spin");
  EXPECT_EQ(test::joined_lines(run_ini(dir, body).metrics.warnings).find("poor"),
            std::string::npos);
}

}  // namespace
}  // namespace spinpdr::pipeline
