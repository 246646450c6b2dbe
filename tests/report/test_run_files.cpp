// The report's readers of a run's files: thinning keeps every k-th row and the last.
#include <gtest/gtest.h>

#include <string>

#include "run_files.h"
#include "spinpdr/io/text_files.h"
#include "test_support.h"

namespace spinpdr::report::detail {
namespace {

std::string numbered_rows(int n) {
  std::string s = "# t psi\n";
  for (int i = 0; i < n; ++i) s += std::to_string(i) + " " + std::to_string(0.5 * i) + "\n";
  return s;
}

TEST(RunFiles, ThinnedColumnsKeepEveryKthRowAndTheLast) {
  test::TempDir dir;
  test::write_bytes(dir.file("h.txt"), numbered_rows(1001));
  const auto c = read_columns_thinned(dir.file("h.txt"), 2, 100);
  // 1001 rows, at most 100: every 11th (0, 11, ..., 990) is 91 rows, and the last one.
  ASSERT_EQ(c[0].size(), 92u);
  EXPECT_EQ(c[0][1], 11.0);
  EXPECT_EQ(c[0].back(), 1000.0);
  EXPECT_EQ(c[1].back(), 500.0);
  // Under the bound nothing is dropped, and the last row is not repeated.
  EXPECT_EQ(read_columns_thinned(dir.file("h.txt"), 2, 5000)[0].size(), 1001u);
}

TEST(RunFiles, ThinnedTrackKeepsItsEnds) {
  test::TempDir dir;
  core::Track t;
  for (int i = 0; i < 250; ++i) t.push_back({1.0 * i, {0.1 * i, 0.0, 0.0}});
  io::write_track(dir.file("t.txt"), t);
  const auto thin = read_track_thinned(dir.file("t.txt"), 100);
  ASSERT_EQ(thin.size(), 84u);  // every 3rd of 250: 0, 3, ..., 249, the last among them
  EXPECT_EQ(thin.front().t_s, 0.0);
  EXPECT_EQ(thin.back().t_s, 249.0);
  EXPECT_EQ(read_track_thinned(dir.file("t.txt"), 250).size(), 250u);
}

TEST(RunFiles, PdrTracksAreDrawnFromTheParticleFiltersStartAndItsOwnTracksAsTheyAre) {
  const core::Track t = {{0.0, {0.0, 0.0, 0.0}}, {1.0, {1.0, 0.0, 0.0}}};
  eval::RunMetrics m;
  m.particle["map_start"] = {{"x_m", 8.0}, {"y_m", 0.8}, {"heading_offset_deg", 90.0}};
  const auto pdr = placed_for_map(m, "spincal", t);
  EXPECT_NEAR(pdr.front().pose.x(), 8.0, 1e-12);
  EXPECT_NEAR(pdr.back().pose.x(), 8.0, 1e-12);  // turned a quarter left: one metre north
  EXPECT_NEAR(pdr.back().pose.y(), 1.8, 1e-12);
  for (const char* in_map : {"spincal_pf", "spincal_pf_smooth"})
    EXPECT_EQ(placed_for_map(m, in_map, t).back().pose.x(), 1.0) << in_map;
  EXPECT_EQ(placed_for_map(eval::RunMetrics{}, "spincal", t).back().pose.x(), 1.0);
}

// The map figure's focus: the reference and the two best by waypoint p75 (waypoints), else by
// ATE (ground truth); the configured list when given; every track without either.
TEST(RunFiles, TheMapIsFittedToTheReferenceAndTheTwoBest) {
  eval::RunMetrics m;
  const auto add = [&](const char* name, double p75, double ate) {
    eval::AlgorithmMetrics a;
    a.waypoint_p75_m = p75;
    a.ate_rmse_m = ate;
    m.algorithms.emplace_back(name, a);
  };
  add("spincal", 60.0, 9.0);
  add("magnetic", 61.0, 1.0);
  add("fused", 11.0, 5.0);
  add("smoothed", 8.2, 6.0);
  add("gridded", 9.9, 7.0);
  add("truth", 0.0, 0.0);  // a yardstick, never ranked
  m.heading_reference = "spincal";
  const auto all = [](const std::string&) { return true; };
  EXPECT_TRUE(map_focus(m, {}, all).algorithms.empty());  // neither waypoints nor truth
  m.waypoints = "w.txt";
  auto f = map_focus(m, {}, all);
  EXPECT_EQ(f.algorithms, (std::vector<std::string>{"spincal", "smoothed", "gridded"}));
  EXPECT_EQ(f.best, "smoothed");
  EXPECT_EQ(f.metric, "waypoint p75");
  m.waypoints.reset();
  m.ground_truth = "gt.txt";
  f = map_focus(m, {}, all);
  EXPECT_EQ(f.algorithms, (std::vector<std::string>{"spincal", "magnetic", "fused"}));
  EXPECT_EQ(f.metric, "ATE");
  // [render] algorithms leaves magnetic out: it is not ranked either.
  f = map_focus(m, {}, [](const std::string& n) { return n != "magnetic"; });
  EXPECT_EQ(f.algorithms, (std::vector<std::string>{"spincal", "fused", "smoothed"}));
  EXPECT_EQ(map_focus(m, {"gridded"}, all).algorithms, std::vector<std::string>{"gridded"});
  // [render] map_algorithms: the best among those listed, the only tracks drawn.
  EXPECT_EQ(map_focus(m, {"gridded"}, all).best, "gridded");
  EXPECT_EQ(map_focus(m, {"gridded", "fused"}, all).best, "fused");
}

TEST(RunFiles, TheReferenceIsTheOneMetricsJsonNamesWhenItGaveATrack) {
  eval::RunMetrics m;
  for (const char* name : {"magnetic", "spincal", "fused"})
    m.algorithms.emplace_back(name, eval::AlgorithmMetrics{});
  m.algorithms[0].second.heading_vs_reference_rad = 0.0;  // not what decides
  EXPECT_EQ(reference_algorithm(m), "");                  // no reference named
  m.heading_reference = "spincal";
  EXPECT_EQ(reference_algorithm(m), "spincal");
  m.algorithms[1].second.ok = false;  // a failed reference gives no heading to compare with
  EXPECT_EQ(reference_algorithm(m), "");
  m.heading_reference = "gridded";  // named but not in the run
  EXPECT_EQ(reference_algorithm(m), "");
}

}  // namespace
}  // namespace spinpdr::report::detail
