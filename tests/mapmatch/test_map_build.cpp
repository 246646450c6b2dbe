// Grids built from MRPT simplemaps with MRPT's map building, and grids written as ROS
// map_server maps that read back cell for cell; share/maps/ holds what `spinpdr map` makes.
#include <gtest/gtest.h>
#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/maps/CSimpleMap.h>
#include <mrpt/serialization/CArchive.h>

#include <cmath>
#include <filesystem>

#include "spinpdr/core/errors.h"
#include "spinpdr/mapmatch/grid.h"
#include "spinpdr/mapmatch/map_file.h"
#include "test_support.h"

namespace spinpdr::mapmatch {
namespace {

const std::string kBuilding = "/usr/share/mrpt/datasets/malaga-cs-fac-building.simplemap.gz";
const std::string kCommitted =
    std::string(SPINPDR_SOURCE_DIR) + "/share/maps/malaga-cs-fac-building.yaml";

#define SKIP_WITHOUT(path) \
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " missing (Debian mrpt-common)"

void expect_same_cells(const OccupancyBitmap& a, const OccupancyBitmap& b) {
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  EXPECT_EQ(a.x_min_m, b.x_min_m);
  EXPECT_EQ(a.y_min_m, b.y_min_m);
  EXPECT_EQ(a.resolution_m, b.resolution_m);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.blocked.size(); ++i) differ += a.blocked[i] != b.blocked[i];
  EXPECT_EQ(differ, 0u) << "cells that changed between free and blocked";
}

TEST(MapBuild, TheMalagaBuildingFromItsLaserScansIsFreeWhereTheRobotStood) {
  SKIP_WITHOUT(kBuilding);
  const auto grid = build_grid_from_simplemap(kBuilding, 0.05);
  const auto map = make_bitmap(grid, 0.5);
  EXPECT_FLOAT_EQ(grid.getResolution(), 0.05f);
  // A floor of corridors around a courtyard, some 50 x 60 m: a good share of free space and
  // thousands of wall cells, most of the grid unseen.
  EXPECT_GT(map.free_cells(), 100000u);
  std::size_t walls = 0;
  for (unsigned cy = 0; cy < grid.getSizeY(); ++cy)
    for (unsigned cx = 0; cx < grid.getSizeX(); ++cx) walls += grid.getCell(cx, cy) < 0.5f;
  EXPECT_GT(walls, 1000u);
  // The robot stood at every pose of the simplemap, so the grid must be free there: a grid in
  // the wrong place or frame would put them in walls or unknown space.
  mrpt::maps::CSimpleMap sm;
  mrpt::io::CFileGZInputStream in(kBuilding);
  mrpt::serialization::archiveFrom(in) >> sm;
  ASSERT_GT(sm.size(), 50u);
  for (std::size_t i = 0; i < sm.size(); ++i) {
    const auto [pose, frame] = sm.get(i);
    const auto p = pose->getMeanVal();
    EXPECT_FALSE(map.blocked_at(p.x(), p.y())) << "pose " << i << " at " << p.x() << ", " << p.y();
  }
}

TEST(MapBuild, LoadMapBuildsASimplemapAtFiveCentimetres) {
  SKIP_WITHOUT(kBuilding);
  expect_same_cells(make_bitmap(load_map(kBuilding), 0.5),
                    make_bitmap(build_grid_from_simplemap(kBuilding, kSimplemapResolution_m), 0.5));
}

// Every probability MRPT's log-odds cells can hold, 0.5 and its two neighbours among them.
mrpt::maps::COccupancyGridMap2D probability_sweep() {
  mrpt::maps::COccupancyGridMap2D grid(-3.2f, 3.2f, -1.0f, 1.6f, 0.1f);
  for (unsigned cy = 0; cy < grid.getSizeY(); ++cy)
    for (unsigned cx = 0; cx < grid.getSizeX(); ++cx)
      grid.setCell(cx, cy,
                   static_cast<float>(cx + cy * grid.getSizeX()) /
                       static_cast<float>(grid.getSizeX() * grid.getSizeY() - 1));
  grid.setCell(0, 0, 0.5f);
  return grid;
}

TEST(MapBuild, AYamlMapReadsBackEveryCell) {
  test::TempDir dir;
  const auto grid = probability_sweep();
  save_map_yaml(grid, dir.file("sweep.yaml"));
  ASSERT_TRUE(std::filesystem::exists(dir.file("sweep.png")));
  const auto back = load_map(dir.file("sweep.yaml"));
  // Free or blocked at the particle filter's default threshold, exactly; and at any threshold
  // to within the image's 1/255 steps and MRPT's scale-mode clamp to [0.01, 0.99].
  expect_same_cells(make_bitmap(grid, 0.5), make_bitmap(back, 0.5));
  double worst = 0.0;
  for (unsigned cy = 0; cy < grid.getSizeY(); ++cy)
    for (unsigned cx = 0; cx < grid.getSizeX(); ++cx) {
      const double p = std::clamp(grid.getCell(cx, cy), 0.01f, 0.99f);
      worst = std::max(worst, std::abs(p - back.getCell(cx, cy)));
    }
  // Half a grey step plus half of MRPT's log-odds step where it is coarsest (near 0 and 1).
  EXPECT_LT(worst, 0.02);
  EXPECT_FLOAT_EQ(back.getCell(0, 0), 0.5f);
}

TEST(MapBuild, TheCampusGridmapSurvivesTheYamlRoundTrip) {
  const std::string campus = "/usr/share/mrpt/datasets/2006-MalagaCampus.gridmap.gz";
  SKIP_WITHOUT(campus);
  test::TempDir dir;
  const auto grid = load_map(campus);
  save_map_yaml(grid, dir.file("campus.yaml"), campus);
  expect_same_cells(make_bitmap(grid, 0.5), make_bitmap(load_map(dir.file("campus.yaml")), 0.5));
}

TEST(MapBuild, TheCommittedBuildingMapIsWhatSpinpdrMapBuilds) {
  SKIP_WITHOUT(kBuilding);
  ASSERT_TRUE(std::filesystem::exists(kCommitted)) << kCommitted;
  expect_same_cells(make_bitmap(load_map(kCommitted), 0.5),
                    make_bitmap(build_grid_from_simplemap(kBuilding, 0.05), 0.5));
}

TEST(MapBuild, BadOutputsAreRefusedAndLeaveNothing) {
  test::TempDir dir;
  const auto grid = probability_sweep();
  auto expect_error = [&](const std::string& out, const std::string& protect,
                          const std::string& what) {
    try {
      save_map_yaml(grid, out, protect);
      ADD_FAILURE() << "no error for " << out;
    } catch (const core::IoError& e) {
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
    }
  };
  expect_error(dir.file("plan.yml"), "", "needs a name ending in .yaml");
  save_map_yaml(grid, dir.file("plan.yaml"));
  const auto before = test::read_bytes(dir.file("plan.png"));
  expect_error(dir.file("plan.yaml"), dir.file("plan.yaml"), "is the source map");
  expect_error(dir.file("plan.yaml"), dir.file("plan.png"), "is the source map");
  EXPECT_EQ(test::read_bytes(dir.file("plan.png")), before);
  expect_error(dir.file("no/such/folder/plan.yaml"), "", "cannot be written");
  std::filesystem::create_directory(dir.file("taken.yaml"));
  expect_error(dir.file("taken.yaml"), "", "cannot be moved into place: Is a directory");
  std::filesystem::remove(dir.file("taken.yaml"));
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.path())) {
    ++files;
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
  }
  EXPECT_EQ(files, 2u);  // plan.yaml and plan.png
}

TEST(MapBuild, BadSimplemapsAreOneLineErrorsNamingThem) {
  test::TempDir dir;
  test::write_bytes(dir.file("junk.simplemap"), "not a simplemap");
  for (const auto& [path, what] :
       {std::pair{dir.file("none.simplemap.gz"), "no such map file"},
        std::pair{dir.file("junk.simplemap"), "not an MRPT simplemap"}}) {
    try {
      build_grid_from_simplemap(path, 0.05);
      ADD_FAILURE() << "no error for " << path;
    } catch (const core::IoError& e) {
      EXPECT_EQ(std::string(e.what()).rfind(path, 0), 0u) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace spinpdr::mapmatch
