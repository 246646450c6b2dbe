// A run's floors (spinpdr/pipeline/floors.h) and the floor warning with a barometer, on the
// committed excerpt of the shared walk over two floors (every PRES and POSI record of it).
#include "spinpdr/pipeline/floors.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "spinpdr/io/import.h"
#include "spinpdr/io/text_files.h"
#include "spinpdr/pipeline/walk_warnings.h"
#include "test_support.h"

namespace spinpdr::pipeline {
namespace {

const std::string kExcerpt =
    std::string(SPINPDR_SOURCE_DIR) + "/tests/data/ipin_s7_trial52_floors_excerpt.txt";

struct TwoFloors {
  std::vector<core::Waypoint> waypoints;
  core::PressureSeries pressure;
  std::string rawlog;
};

TwoFloors import_excerpt(const test::TempDir& dir) {
  const auto r = io::run_import(io::ImportFormat::kIpin, kExcerpt, dir.file("walk.rawlog"), {});
  EXPECT_EQ(r.pressure_samples, 2471u);
  return {io::read_waypoints(dir.file("walk_waypoints.txt")),
          io::read_pressure(dir.file("walk_pressure.txt")), dir.file("walk.rawlog")};
}

TEST(RealFloors, TheBarometerFindsTheWaypointsFloorChanges) {
  test::TempDir dir;
  const auto walk = import_excerpt(dir);
  ASSERT_EQ(walk.waypoints.size(), 12u);
  const auto d = pdr::detect_floors(walk.pressure, pdr::FloorParams{});
  // POSI floors 0, -2, -2, -2, -2, 0, 0, -2, -2, -2, -2, 0: down two storeys and back, twice.
  std::vector<int> to;
  for (const auto& c : d.changes) to.push_back(c.to);
  ASSERT_EQ(to, (std::vector<int>{-2, 0, -2, 0}));
  // Each change lies between the two waypoints whose floors differ.
  std::vector<std::pair<double, double>> between;
  for (std::size_t i = 1; i < walk.waypoints.size(); ++i)
    if (walk.waypoints[i].floor != walk.waypoints[i - 1].floor)
      between.emplace_back(walk.waypoints[i - 1].t_s, walk.waypoints[i].t_s);
  ASSERT_EQ(between.size(), d.changes.size());
  for (std::size_t i = 0; i < between.size(); ++i) {
    EXPECT_GT(d.changes[i].t_s, between[i].first) << i;
    EXPECT_LT(d.changes[i].t_s, between[i].second) << i;
    // Two storeys of this building: 5.8 m by the barometer.
    EXPECT_NEAR(std::abs(d.changes[i].altitude_change_m), 5.8, 0.5) << i;
  }
  EXPECT_EQ(floors_agree(d.changes, walk.waypoints), true);
  // With a storey of 6 m each change is one floor: the waypoints' -2 and 0 then disagree.
  pdr::FloorParams tall;
  tall.storey_height_m = 6.0;
  EXPECT_EQ(floors_agree(pdr::detect_floors(walk.pressure, tall).changes, walk.waypoints), false);
}

TEST(RealFloors, ARunWritesFloorsTxtAndTheMetrics) {
  test::TempDir dir;
  const auto walk = import_excerpt(dir);
  RunConfig cfg;
  cfg.name = "walk";
  cfg.input.rawlog = walk.rawlog;
  cfg.input.find_side_files();
  ASSERT_EQ(cfg.input.pressure, dir.file("walk_pressure.txt"));
  const auto r = detect_run_floors(cfg, walk.pressure, dir.path().string(), &walk.waypoints);
  EXPECT_EQ(r.metrics.changes.size(), 4u);
  EXPECT_EQ(r.metrics.samples, 2471u);
  EXPECT_EQ(r.metrics.waypoints_agree, true);
  const auto j = eval::to_json(r.metrics);
  EXPECT_EQ(j["change_count"], 4);
  // floors.txt: a row per pressure sample, the floor as the detection has it.
  std::ifstream in(dir.file("floors.txt"));
  ASSERT_TRUE(in);
  std::string line;
  std::size_t rows = 0, below = 0;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream row(line);
    double t = 0, alt = 0;
    int floor = 1;
    ASSERT_TRUE(row >> t >> floor >> alt) << line;
    EXPECT_EQ(floor, pdr::floor_at(r.detection.changes, t)) << line;
    below += floor == -2;
    ++rows;
  }
  EXPECT_EQ(rows, 2471u);
  EXPECT_GT(below, 1000u);  // about half the walk on floor -2
  // Without waypoints: no verdict.
  EXPECT_FALSE(
      detect_run_floors(cfg, walk.pressure, dir.path().string(), nullptr).metrics.waypoints_agree);
}

pdr::FloorDetection changes_at(std::vector<std::pair<double, int>> at) {
  pdr::FloorDetection d;
  int from = 0;
  for (const auto& [t, to] : at) {
    d.changes.push_back({t, from, to, 3.0 * (to - from)});
    from = to;
  }
  return d;
}

TEST(FloorWarning, SaysWhetherTheBarometerAgreesWithTheWaypoints) {
  const std::vector<core::Waypoint> w = {{100, 0, 0, 0}, {110, 5, 0, 1}, {120, 0, 0, 0}};
  ASSERT_TRUE(floor_warning(w));  // the waypoints alone
  const auto both = changes_at({{105, 1}, {115, 0}});
  const auto a = floor_warning(w, &both, 90.0);
  ASSERT_TRUE(a);
  EXPECT_EQ(a->rfind("the waypoints lie on floors 0, 1 and the walk changes floor 2 times; the "
                     "barometer agrees: it sees 2 floor changes at 15.0, 25.0 s into the "
                     "recording (to floors +1, 0 from the start): every track",
                     0),
            0u)
      << *a;
  EXPECT_NE(a->find("shorter on the plan"), std::string::npos);
  const auto one = changes_at({{105, 1}});
  const auto d = floor_warning(w, &one, 90.0);
  ASSERT_TRUE(d);
  EXPECT_NE(d->find("; the barometer does not agree: it sees 1 floor change at 15.0 s"),
            std::string::npos)
      << *d;
  const pdr::FloorDetection none;
  EXPECT_NE(floor_warning(w, &none)->find("the barometer does not agree: it sees no floor change"),
            std::string::npos);
  // One floor by the waypoints (or none at all), changes by the barometer: said too.
  const std::vector<core::Waypoint> flat = {{100, 0, 0, 2}, {120, 0, 0, 2}};
  const auto b = floor_warning(flat, &both, 90.0);
  ASSERT_TRUE(b);
  EXPECT_EQ(b->rfind("the barometer sees 2 floor changes at 15.0, 25.0 s into the recording (to "
                     "floors +1, 0 from the start), though the waypoints lie on one floor: ",
                     0),
            0u)
      << *b;
  EXPECT_EQ(floor_warning({}, &both, 90.0)->rfind("the barometer sees 2 floor changes", 0), 0u);
  EXPECT_FALSE(floor_warning(flat, &none));
  EXPECT_FALSE(floor_warning({}, &none));
}

}  // namespace
}  // namespace spinpdr::pipeline
