// spincal3d, fused, smoothed, gridded and live on the IPIN 2023 Track 3 training trials
// (../shared/datasets): issue 5's goal, what the first pass finds on them, which steps
// smoothed leaves out, and issue 6's goals.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "spinpdr/config/ini.h"
#include "spinpdr/io/text_files.h"
#include "spinpdr/pdr/step_length.h"
#include "spinpdr/pipeline/step_fit.h"
#include "spinpdr/stats/order.h"
#include "spinpdr/study/loo.h"
#include "spinpdr/study/study.h"
#include "test_support.h"

namespace spinpdr::study {
namespace {

const std::string kIpinIni = std::string(SPINPDR_SOURCE_DIR) + "/config_ini/real/ipin2023.ini";

// The six trials, imported and run once for every test here (about 1 s in a Release build).
class RealIpin : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const auto data = test::shared_datasets_dir();
    if (data.empty()) return;
    files_ = files_in(data + "/ipin2023-t3", ".txt");
    if (files_.size() != 6u) return;
    dir_ = std::make_unique<test::TempDir>();
    for (const auto& f : files_)
      runs_.push_back(import_and_run(io::ImportFormat::kIpin, f, shared_run_sections(kIpinIni),
                                     dir_->file("w")));
  }
  static void TearDownTestSuite() {
    runs_.clear();
    dir_.reset();
  }
  void SetUp() override {
    if (test::shared_datasets_dir().empty())
      GTEST_SKIP() << "../shared/datasets not found beside the source tree";
    ASSERT_EQ(files_.size(), 6u) << test::shared_datasets_dir() + "/ipin2023-t3";
  }
  static std::vector<std::string> files_;
  static std::unique_ptr<test::TempDir> dir_;
  static std::vector<RecordingRun> runs_;
};
std::vector<std::string> RealIpin::files_;
std::unique_ptr<test::TempDir> RealIpin::dir_;
std::vector<RecordingRun> RealIpin::runs_;

// Each one-floor trial has a barometer; none of them changes floor by it.
TEST_F(RealIpin, TheBarometerSeesNoFloorChangeOnTheOneFloorTrials) {
  for (const auto& r : runs_) {
    ASSERT_TRUE(r.metrics.floors) << r.name << ": no pressure file read";
    EXPECT_GT(r.metrics.floors->samples, 900u) << r.name;
    EXPECT_TRUE(r.metrics.floors->changes.empty())
        << r.name << ": " << eval::to_json(*r.metrics.floors).dump();
    EXPECT_EQ(r.metrics.floors->waypoints_agree, true) << r.name;
  }
}

TEST_F(RealIpin, Spincal3dOrFusedHasTheBestClosureOnAtLeastFourOfSixTrials) {
  // Among the eight algorithms of the issue (smoothed, gridded and live came later and are
  // left out) ...
  const auto eight = closure_table(runs_, {"smoothed", "gridded", "live"});
  EXPECT_GE(eight.best_count({"spincal3d", "fused"}), 4) << to_markdown(eight);
  // ... and among all, with smoothed, gridded and live among the methods beyond the paper.
  const auto all = closure_table(runs_);
  EXPECT_GE(all.best_count({"spincal3d", "fused", "smoothed", "gridded", "live"}), 4)
      << to_markdown(all);
  for (const auto& r : runs_) {
    const auto& c = r.metrics.calibration_3d;
    // Every trial starts with the phone tumbled in the hand: the 3-D fit uses that motion.
    EXPECT_EQ(c["source"], "motion") << r.name;
    // Walking starts after the tumble and the standing that follows (the first waypoint is
    // passed 60-62 s into every trial).
    const double walk_s = r.metrics.walk_start_s - r.metrics.t0_s;
    EXPECT_GT(walk_s, 55.0) << r.name;
    EXPECT_LT(walk_s, 64.0) << r.name;
    const auto* fused = eval::find(r.metrics.algorithms, "fused");
    ASSERT_TRUE(fused) << r.name;
    EXPECT_TRUE(fused->ok) << r.name;
  }
  // Trial 01/1 re-calibrates its magnetometer 7 s in (|h| drops from 50 to 20 uT): the fit
  // starts after it.
  const auto& first = runs_.front().metrics.calibration_3d;
  ASSERT_TRUE(first["jump_s"].is_number());
  EXPECT_NEAR(first["jump_s"].get<double>(), 7.0, 0.5);
  EXPECT_GT(first["window_s"][0].get<double>(), first["jump_s"].get<double>());
}

TEST_F(RealIpin, SmoothedLeavesOutStepsOnlyWhereThePersonStood) {
  // Every trial stands 30-43 s at its turnaround, where two successive waypoints are the same
  // surveyed point; the detector finds 48 steps more than 1 s inside them. smoothed's track must
  // leave out steps only there (within 1 s: the points are clicked by hand), and a fair share of
  // them.
  std::size_t dropped_in_all = 0;
  for (const auto& r : runs_) {
    const auto* m = eval::find(r.metrics.algorithms, "smoothed");
    ASSERT_TRUE(m && m->ok) << r.name;
    ASSERT_TRUE(r.metrics.waypoints) << r.name;
    const auto waypoints = io::read_waypoints(*r.metrics.waypoints);
    std::vector<std::pair<double, double>> stands;
    for (std::size_t k = 1; k < waypoints.size(); ++k)
      if (waypoints[k].x_m == waypoints[k - 1].x_m && waypoints[k].y_m == waypoints[k - 1].y_m)
        stands.emplace_back(waypoints[k - 1].t_s - 1.0, waypoints[k].t_s + 1.0);
    EXPECT_FALSE(stands.empty()) << r.name;
    const std::string out_dir = dir_->file("w") + "/out/" + r.name;  // import_and_run's
    const auto track = io::read_track(out_dir + "/track_smoothed.txt");
    std::size_t next = 1, dropped = 0;  // track[0] is the walk's start, not a step
    for (const auto& step : r.steps) {
      const double t_s = step.t_s;
      if (next < track.size() && std::abs(track[next].t_s - t_s) < 1e-6) {
        ++next;
        continue;
      }
      ++dropped;
      bool standing = false;
      for (const auto& [from, to] : stands) standing = standing || (t_s >= from && t_s <= to);
      EXPECT_TRUE(standing) << r.name << ": the step at " << t_s << " s was left out";
    }
    EXPECT_EQ(next, track.size()) << r.name << ": the track has a pose at no step";
    EXPECT_EQ(m->standing_steps_dropped, std::optional<std::size_t>(dropped)) << r.name;
    dropped_in_all += dropped;
  }
  // [smoothed] standing_ratio = 0.4 drops 18 of the 48; a quarter is the least we accept.
  EXPECT_GE(dropped_in_all, 12u);
}

TEST_F(RealIpin, TheIniStepConstantsAreFitStepsOnTheStepsOfTheWaypointPaths) {
  std::vector<pipeline::StepFit> fits;
  for (const auto& r : runs_) {
    ASSERT_TRUE(r.step_fit) << r.name;
    // Each trial has steps at its turnaround stand or after its last waypoint: 6-26 a trial.
    EXPECT_GE(r.step_fit->steps_off_path, 3u) << r.name;
    EXPECT_EQ(r.step_fit->steps + r.step_fit->steps_off_path, r.steps.size()) << r.name;
    fits.push_back(*r.step_fit);
  }
  const auto pooled = pipeline::pool(fits);
  // The INI gives them to 4 decimals, as fit-steps prints them.
  const auto ini = pdr::StepLengthParams::load(config::Ini::load(kIpinIni));
  EXPECT_NEAR(ini.weinberg_k, pooled.weinberg_k, 5e-5);
  EXPECT_NEAR(ini.k, pooled.k, 5e-5);
}

// The goals for the best method, with the step constant fitted on the other five
// trials (as bench/ipin_loo prints them for docs/accuracy.md): medians of closure at most 3 %, of
// the waypoint p75 at most 3.5 m and of the aligned p75 at most 2 m. gridded meets them
// (measured 1.44 %, 3.02 m, 1.01 m); smoothed, the best before it, meets only the last (4.05 %,
// 4.29 m, 1.90 m).
TEST_F(RealIpin, GriddedMeetsTheGoalsWithTheStepConstantOfTheOtherTrials) {
  test::TempDir work;
  const auto loo = ipin_leave_one_out(files_, shared_run_sections(kIpinIni), work.path().string());
  ASSERT_EQ(loo.runs.size(), 6u);
  std::vector<double> closure, p75, aligned;
  for (const auto& r : loo.runs) {
    const auto* m = eval::find(r.metrics.algorithms, "gridded");
    ASSERT_TRUE(m && m->ok && m->closure_pct && m->waypoint_p75_m && m->waypoint_aligned_p75_m)
        << r.name;
    closure.push_back(*m->closure_pct);
    p75.push_back(*m->waypoint_p75_m);
    aligned.push_back(*m->waypoint_aligned_p75_m);
  }
  EXPECT_LE(*stats::median(closure), 3.0);
  EXPECT_LE(*stats::median(p75), 3.5);
  EXPECT_LE(*stats::median(aligned), 2.0);
}

// live, the causal method, with the step constant fitted on the other five trials: its medians
// of closure, waypoint p75 and aligned p75 (measured 2.65 %, 3.07 m, 1.97 m) are below those of
// fused (7.12 %, 7.29 m, 2.28 m) and spincal3d (8.51 %, 9.16 m, 3.00 m), the causal methods
// before it, and it closes better than both on at least 4 of the 6 trials (docs/accuracy.md).
TEST_F(RealIpin, LiveIsTheBestCausalMethodWithTheStepConstantOfTheOtherTrials) {
  test::TempDir work;
  const auto loo = ipin_leave_one_out(files_, shared_run_sections(kIpinIni), work.path().string());
  ASSERT_EQ(loo.runs.size(), 6u);
  const std::vector<std::string> names = {"live", "fused", "spincal3d"};
  std::map<std::string, std::vector<double>> closure, p75, aligned;
  int live_best = 0;
  for (const auto& r : loo.runs) {
    std::map<std::string, double> run_closure;
    for (const auto& n : names) {
      const auto* m = eval::find(r.metrics.algorithms, n);
      ASSERT_TRUE(m && m->ok && m->closure_pct && m->waypoint_p75_m && m->waypoint_aligned_p75_m)
          << r.name << ": " << n;
      closure[n].push_back(*m->closure_pct);
      p75[n].push_back(*m->waypoint_p75_m);
      aligned[n].push_back(*m->waypoint_aligned_p75_m);
      run_closure[n] = *m->closure_pct;
    }
    live_best += run_closure["live"] < std::min(run_closure["fused"], run_closure["spincal3d"]);
  }
  for (const std::string other : {"fused", "spincal3d"}) {
    EXPECT_LT(*stats::median(closure["live"]), *stats::median(closure[other])) << other;
    EXPECT_LT(*stats::median(p75["live"]), *stats::median(p75[other])) << other;
    EXPECT_LT(*stats::median(aligned["live"]), *stats::median(aligned[other])) << other;
  }
  EXPECT_GE(live_best, 4);
}

}  // namespace
}  // namespace spinpdr::study

namespace spinpdr::study {
namespace {

// Every method with a magnetometer input gives a track on every trial with the shipped INI.
TEST_F(RealIpin, EveryMagnetometerMethodGivesATrackOnEveryTrial) {
  for (const auto& r : runs_)
    for (const auto& [name, a] : r.metrics.algorithms) {
      EXPECT_TRUE(a.ok) << r.name << ": " << name << ": " << a.error.value_or("");
      // rotvec and heuristic read no magnetometer: they have no calibration to name.
      const bool gyro_only = name == "rotvec" || name == "heuristic";
      EXPECT_EQ(a.calibration.has_value(), !gyro_only) << r.name << ": " << name;
    }
}

// The phones are held in front of the face, 33-62 deg from their screen normal (the shipped
// up_axis = +z): tilted, not wrong. No run is told to change its axes; each is told that the
// level methods it runs (spincal, magnetic) suffer from the tilt.
TEST_F(RealIpin, AHandHeldPhoneIsToldItIsTiltedNotThatItsAxesAreWrong) {
  for (const auto& r : runs_) {
    std::string all;
    for (const auto& w : r.metrics.warnings) all += w + "\n";
    EXPECT_EQ(all.find("write up_axis"), std::string::npos) << r.name << ":\n" << all;
    EXPECT_EQ(all.find("no up_axis fits"), std::string::npos) << r.name << ":\n" << all;
    EXPECT_NE(all.find("deg from up_axis = +z (a phone held in the hand?): spincal and magnetic"),
              std::string::npos)
        << r.name << ":\n"
        << all;
  }
}

// A fit rejected for its residual (here by a limit no real fit meets) leaves the run the
// sensor's own calibration or that fit, whichever keeps |h| steadier while walking; the trial
// keeps its re-calibration jump handling (the fit window starts after it).
TEST_F(RealIpin, ARejectedFitFallsBackToTheSteadierCalibration) {
  test::TempDir work;
  const auto r =
      import_and_run(io::ImportFormat::kIpin, files_.front(),
                     shared_run_sections(kIpinIni) + "[spincal3d]\nmax_residual_pct = 0.1\n",
                     work.path().string());
  const auto& c = r.metrics.calibration_3d;
  ASSERT_TRUE(c.contains("norm_spread_pct")) << c.dump(2);
  const auto& spread = c["norm_spread_pct"];
  ASSERT_TRUE(spread["factory"].is_number() && spread["rejected_fit"].is_number()) << c.dump(2);
  const bool fit_steadier = spread["rejected_fit"].get<double>() < spread["factory"].get<double>();
  EXPECT_EQ(c["source"], fit_steadier ? "rejected_fit" : "factory") << c.dump(2);
  EXPECT_NE(c["fallback_from"].get<std::string>().find("do not follow an ellipsoid"),
            std::string::npos)
      << c.dump(2);
  EXPECT_NEAR(c["jump_s"].get<double>(), 7.0, 0.5);  // as in the shipped run
  for (const char* a : {"spincal3d", "fused", "smoothed", "gridded"}) {
    const auto* m = eval::find(r.metrics.algorithms, a);
    ASSERT_TRUE(m && m->ok) << a;
    EXPECT_EQ(m->calibration, c["source"].get<std::string>()) << a;
  }
  std::string all;
  for (const auto& w : r.metrics.warnings) all += w + "\n";
  EXPECT_NE(all.find("3-D calibration: motion window: ellipsoid fit"), std::string::npos) << all;
}

}  // namespace
}  // namespace spinpdr::study

namespace spinpdr::study {
namespace {

// The shared walk over two floors by stairs (POSI floors -2, 0, -2, 0, -2): run as the six
// one-floor trials are, it says that its figures and metrics treat it as flat.
TEST(RealIpinFloors, AWalkOverTwoFloorsIsWarnedAbout) {
  const auto data = test::shared_datasets_dir();
  if (data.empty()) GTEST_SKIP() << "../shared/datasets not found beside the source tree";
  const auto files = files_in(data + "/ipin2023-t3-floors", ".txt");
  ASSERT_EQ(files.size(), 1u) << data + "/ipin2023-t3-floors";
  test::TempDir work;
  const auto r = import_and_run(io::ImportFormat::kIpin, files.front(),
                                shared_run_sections(kIpinIni), work.path().string());
  std::string all;
  for (const auto& w : r.metrics.warnings) all += w + "\n";
  EXPECT_NE(all.find("the waypoints lie on floors -2, 0 and the walk changes floor 4 times; the "
                     "barometer agrees: it sees 4 floor changes at "),
            std::string::npos)
      << all;
  ASSERT_TRUE(r.metrics.floors);
  EXPECT_EQ(r.metrics.floors->changes.size(), 4u);
  EXPECT_EQ(r.metrics.floors->waypoints_agree, true);
  EXPECT_TRUE(std::filesystem::exists(work.path() / "out" / r.name / "floors.txt"));
  // The one-floor trials get no such warning.
  const auto flat =
      import_and_run(io::ImportFormat::kIpin, files_in(data + "/ipin2023-t3", ".txt").front(),
                     shared_run_sections(kIpinIni), work.path().string() + "/flat");
  for (const auto& w : flat.metrics.warnings) EXPECT_EQ(w.find("floors"), std::string::npos) << w;
}

}  // namespace
}  // namespace spinpdr::study
