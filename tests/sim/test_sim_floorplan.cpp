// Floor-plan routes: distance transform, A* planning, smoothing, and the promise that a path
// never crosses an occupied cell, on a synthetic plan and on the real Malaga campus map.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "sim_test_util.h"
#include "spinpdr/core/errors.h"
#include "spinpdr/sim/floorplan.h"
#include "spinpdr/sim/route.h"
#include "test_support.h"

namespace spinpdr::sim {
namespace {

using mrpt::maps::COccupancyGridMap2D;
using V = Eigen::Vector2d;

// A 20 x 12 m room (0.1 m cells) with walls all round and a wall at x = 10 from the floor up
// to y = 9: the only way between the halves is the 3 m gap at the top.
COccupancyGridMap2D two_rooms() {
  COccupancyGridMap2D g(-1.0f, 21.0f, -1.0f, 13.0f, 0.1f);
  for (unsigned y = 0; y < g.getSizeY(); ++y)
    for (unsigned x = 0; x < g.getSizeX(); ++x) {
      const double px = g.idx2x(x), py = g.idx2y(y);
      const bool wall =
          px < 0 || px > 20 || py < 0 || py > 12 || (std::abs(px - 10) < 0.15 && py < 9);
      g.setCell(x, y, wall ? 0.0f : 1.0f);
    }
  return g;
}

// Every point of the path, every 2 cm (a quarter cell or less), lies in a free cell.
void expect_in_free_cells(const COccupancyGridMap2D& g, const SmoothPath& p, double threshold) {
  for (double s = 0.0; s <= p.length_m(); s += 0.02) {
    const auto q = p.at(s).p_m;
    ASSERT_GT(g.getPos(q.x(), q.y()), threshold) << "s = " << s << " at " << q.transpose();
  }
}

TEST(ClearanceMap, IsTheDistanceToTheNearestNonFreeCell) {
  const auto g = two_rooms();
  const ClearanceMap c(g, 0.6);
  EXPECT_EQ(c.at(10.0, 3.0), 0.0);  // inside the wall
  EXPECT_EQ(c.at(-5.0, 3.0), 0.0);  // outside the map
  // Brute force on a few cells.
  for (const V& q : {V(2.05, 3.05), V(9.05, 8.05), V(10.05, 10.95)}) {
    double best = 1e9;
    for (unsigned y = 0; y < g.getSizeY(); ++y)
      for (unsigned x = 0; x < g.getSizeX(); ++x)
        if (g.getCell(x, y) <= 0.6)
          best = std::min(best, std::hypot(g.idx2x(x) - q.x(), g.idx2y(y) - q.y()));
    EXPECT_NEAR(c.at(q.x(), q.y()), best - 0.1 * std::sqrt(0.5), 1e-4) << q.transpose();
  }
}

TEST(FloorPlanRoute, GoesThroughTheDoorAndNeverIntoAWall) {
  const auto g = two_rooms();
  const ClearanceMap c(g, 0.6);
  PlannerParams p;
  p.clearance_m = 0.5;
  const auto poly = plan_polyline(c, {V(3, 3), V(17, 3), V(17, 10.5), V(3, 3)}, p);
  const SmoothPath path = smooth_in_free_space(c, poly, p);
  expect_in_free_cells(g, path, 0.6);
  EXPECT_GE(min_clearance_along(path, c, 0.02), 0.25);
  double top = 0.0;
  for (double s = 0.0; s < path.length_m(); s += 0.1) top = std::max(top, path.at(s).p_m.y());
  EXPECT_GT(top, 9.0);  // it had to use the gap
  EXPECT_LT((path.at(path.length_m()).p_m - V(3, 3)).norm(), 1e-9);
}

TEST(FloorPlanRoute, ReportsStopsInWallsAndUnreachableStops) {
  auto g = two_rooms();
  PlannerParams p;
  const ClearanceMap c(g, 0.6);
  try {
    plan_polyline(c, {V(3, 3), V(10, 3)}, p);
    FAIL() << "a stop in a wall was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("(10, 3) is not in free space"), std::string::npos)
        << e.what();
  }
  for (unsigned y = 0; y < g.getSizeY(); ++y)  // close the gap
    for (unsigned x = 0; x < g.getSizeX(); ++x)
      if (std::abs(g.idx2x(x) - 10) < 0.15) g.setCell(x, y, 0.0f);
  const ClearanceMap closed(g, 0.6);
  try {
    plan_polyline(closed, {V(3, 3), V(17, 3)}, p);
    FAIL() << "an unreachable stop was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("no path from (3, 3) to (17, 3)"), std::string::npos)
        << e.what();
  }
}

TEST(FloorPlanRoute, ReadsRosMapServerYaml) {
  spinpdr::test::TempDir dir;
  const auto g = two_rooms();
  ASSERT_TRUE(g.saveAsBitmapFile(dir.file("rooms.png")));
  spinpdr::test::write_bytes(dir.file("rooms.yaml"),
                             "image: rooms.png\nresolution: 0.1\norigin: [-1.0, -1.0, 0.0]\n"
                             "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
  const auto back = load_occupancy_grid(dir.file("rooms.yaml"));
  EXPECT_EQ(back.getSizeX(), g.getSizeX());
  EXPECT_GT(back.getPos(5.0, 6.0), 0.6);
  EXPECT_LT(back.getPos(10.0, 3.0), 0.4);
  EXPECT_THROW(load_occupancy_grid(dir.file("none.gridmap.gz")), core::IoError);
  try {
    load_occupancy_grid(dir.file("rooms.yaml").substr(0, dir.file("rooms.yaml").size() - 4) +
                        "png");
    FAIL() << "a PNG was read as a gridmap";
  } catch (const core::IoError& e) {
    EXPECT_NE(std::string(e.what()).find("not an occupancy grid"), std::string::npos) << e.what();
  }
}

TEST(FloorPlanRoute, OfficeScenarioNeverCrossesAnOccupiedCellOfTheRealMap) {
  const Scenario sc = test::load("office_floorplan");
  if (!std::filesystem::exists(sc.route.map_path))
    GTEST_SKIP() << sc.route.map_path << " not found (Debian package mrpt-common): not checked";
  const auto grid = load_occupancy_grid(sc.route.map_path);
  const SmoothPath path = build_route(sc.route);
  EXPECT_GT(path.length_m(), 200.0);
  expect_in_free_cells(grid, path, sc.route.planner.free_threshold);
  const ClearanceMap c(grid, sc.route.planner.free_threshold);
  EXPECT_GE(min_clearance_along(path, c, 0.02), 0.5 * sc.route.planner.clearance_m);
  EXPECT_LT((path.at(path.length_m()).p_m - path.at(0.0).p_m).norm(), 1e-9);
}

}  // namespace
}  // namespace spinpdr::sim
