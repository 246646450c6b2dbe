// Closure only for loops: [evaluation] closed, the ground truth's or waypoints' ends, and
// [input] true_distance_m for a walk whose length is known without truth.
#include "spinpdr/pipeline/closed_walk.h"

#include <gtest/gtest.h>

#include <cmath>

#include "spinpdr/config/ini.h"
#include "spinpdr/io/text_files.h"
#include "spinpdr/pipeline/run.h"
#include "spinpdr/sim/scenario.h"
#include "spinpdr/study/simulation.h"
#include "test_support.h"

namespace spinpdr::pipeline {
namespace {

const std::string kSource = SPINPDR_SOURCE_DIR;
// The simulated chest mount, with demo.ini's step constant for the simulated walker.
const std::string kChest = "[sensor]\nup_axis = +x\nforward_axis = +z\n[step_length]\nk = 0.091\n";

TEST(ClosedWalk, TheIniDecidesWhenItSaysSo) {
  EXPECT_TRUE(judge_closed(ClosedWalk::yes, {}).closed);
  EXPECT_FALSE(judge_closed(ClosedWalk::no, {0.0, 0.0}).closed);
  EXPECT_EQ(judge_closed(ClosedWalk::no, {}).why, "[evaluation] closed = false");
}

TEST(ClosedWalk, AutoTakesTheTruthElseTheWaypointsWithinTwoMetres) {
  EXPECT_TRUE(judge_closed(ClosedWalk::automatic, {2.0, std::nullopt}).closed);
  EXPECT_FALSE(judge_closed(ClosedWalk::automatic, {2.01, std::nullopt}).closed);
  // The ground truth, a track of the whole walk, wins over the surveyed points.
  const auto v = judge_closed(ClosedWalk::automatic, {25.0, 0.0});
  EXPECT_FALSE(v.closed);
  EXPECT_EQ(v.why, "the ground truth ends 25.0 m from its start");
  EXPECT_TRUE(judge_closed(ClosedWalk::automatic, {std::nullopt, 0.3}).closed);
  // Without either, nothing says the walk came back: not a loop.
  const auto none = judge_closed(ClosedWalk::automatic, {});
  EXPECT_FALSE(none.closed);
  EXPECT_NE(none.why.find("closed = true"), std::string::npos) << none.why;
}

RunOutcome run_ini(const test::TempDir& dir, const std::string& body) {
  test::write_bytes(dir.file("run.ini"), body);
  return run(RunConfig::load(config::Ini::load(dir.file("run.ini"))), dir.file("out"));
}

TEST(ClosedWalk, TheSimulatedLoopIsClosedAndHasItsClosure) {
  test::TempDir dir;
  const auto m = run_ini(dir, "[input]\nrawlog = " + kSource + "/rawlogs/paper_loop150.rawlog\n" +
                                  kChest + "[heading]\nalgorithms = spincal\n")
                     .metrics;
  EXPECT_TRUE(m.closed) << m.closed_why;
  EXPECT_EQ(m.closed_why.find("the ground truth ends 0.0 m"), 0u) << m.closed_why;
  const auto* a = eval::find(m.algorithms, "spincal");
  ASSERT_TRUE(a && a->closure_error_m && a->closure_pct);
  EXPECT_LT(*a->closure_pct, 2.0);  // the paper's method on its own experiment
}

TEST(ClosedWalk, AnOpenSimulatedWalkHasNoClosureButItsFinalAndDistanceErrors) {
  test::TempDir dir;
  auto scenario = sim::load_scenario_file(kSource + "/config_ini/scenarios/paper_loop150.ini");
  scenario.route.closed = false;  // ends at the route's last point, (0, 25)
  const auto sim = study::write_simulation(scenario, dir.file("open"), {1, "IMU"});
  const std::string input = "[input]\nrawlog = " + sim.files.rawlog +
                            "\nground_truth = " + sim.files.ground_truth + "\n" + kChest;
  const auto m = run_ini(dir, input + "[heading]\nalgorithms = spincal, magnetic\n").metrics;
  // The route is scaled to its 150 m, so (0, 25) moves further out; the spin before the walk
  // stays on the start.
  const auto truth = io::read_track(sim.files.ground_truth);
  const double gap_m = std::hypot(truth.back().pose.x() - truth.front().pose.x(),
                                  truth.back().pose.y() - truth.front().pose.y());
  ASSERT_GT(gap_m, 20.0);
  EXPECT_FALSE(m.closed);
  EXPECT_EQ(m.closed_why.find("the ground truth ends "), 0u) << m.closed_why;
  for (const auto& [name, a] : m.algorithms) {
    EXPECT_FALSE(a.closure_error_m) << name;
    EXPECT_FALSE(a.closure_pct) << name;
    ASSERT_TRUE(a.final_error_m && a.distance_error_pct) << name;
    // Both walk the truth's steps: the distance is the step model's, whatever the heading.
    EXPECT_LT(std::abs(*a.distance_error_pct), 5.0) << name;
  }
  // The user may still say it is a loop (and get a closure that is the distance walked off).
  const auto forced =
      run_ini(dir, input + "[heading]\nalgorithms = spincal\n[evaluation]\nclosed = true\n")
          .metrics;
  EXPECT_TRUE(forced.closed);
  const auto* a = eval::find(forced.algorithms, "spincal");
  ASSERT_TRUE(a && a->closure_error_m);
  EXPECT_NEAR(*a->closure_error_m, gap_m, 0.05 * gap_m);  // the paper's method: a few %
}

TEST(ClosedWalk, TheXsensWalkIsNoLoopAndATrueDistanceGivesItsDistanceError) {
  test::TempDir dir;
  const std::string input =
      "[input]\nrawlog = " + kSource + "/rawlogs/xsens_k_calibration_test1.rawlog\n";
  const std::string rest = kChest + "[heading]\nalgorithms = magnetic\n";
  const auto plain = run_ini(dir, input + rest).metrics;
  EXPECT_FALSE(plain.closed);
  EXPECT_EQ(plain.closed_why.find("no ground truth or waypoints"), 0u) << plain.closed_why;
  const auto* a = eval::find(plain.algorithms, "magnetic");
  ASSERT_TRUE(a && a->ok && a->distance_m);
  EXPECT_FALSE(a->closure_error_m);
  EXPECT_FALSE(a->distance_error_pct);  // nothing to compare the distance with
  EXPECT_FALSE(plain.walked_distance_m);

  const auto known = run_ini(dir, input + "true_distance_m = 20\n" + rest).metrics;
  ASSERT_TRUE(known.walked_distance_m);
  EXPECT_EQ(*known.walked_distance_m, 20.0);
  EXPECT_EQ(known.walked_distance_source, "true_distance_m");
  const auto* k = eval::find(known.algorithms, "magnetic");
  ASSERT_TRUE(k && k->distance_error_pct);
  EXPECT_NEAR(*k->distance_error_pct, 100.0 * (*a->distance_m - 20.0) / 20.0, 1e-9);
  EXPECT_FALSE(k->closure_error_m);  // a known length does not make a loop
}

}  // namespace
}  // namespace spinpdr::pipeline
