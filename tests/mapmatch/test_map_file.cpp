// Map files: MRPT's serialised grids, ROS map_server YAML + image, and the INI + image form,
// with clear errors for the rest.
#include "spinpdr/mapmatch/map_file.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "spinpdr/core/errors.h"
#include "spinpdr/mapmatch/grid.h"
#include "test_support.h"

namespace spinpdr::mapmatch {
namespace {

// A 10 x 8 binary PGM, white with one black pixel at column 2, row 1 from the top.
void write_pgm(const std::string& path) {
  std::string pgm = "P5\n10 8\n255\n";
  for (int row = 0; row < 8; ++row)
    for (int col = 0; col < 10; ++col) pgm += static_cast<char>(row == 1 && col == 2 ? 0 : 255);
  test::write_bytes(path, pgm);
}

// The black pixel, 0.5 m cells, lower-left corner at (-1, -2): column 2 is x in [0, 0.5),
// row 1 from the top of 8 is the 7th from the bottom, y in [-2 + 6 * 0.5, ...) = [1, 1.5).
void expect_plan(const mrpt::maps::COccupancyGridMap2D& g) {
  const auto m = make_bitmap(g, 0.5);
  EXPECT_EQ(m.width, 10);
  EXPECT_EQ(m.height, 8);
  EXPECT_NEAR(m.resolution_m, 0.5, 1e-6);
  EXPECT_TRUE(m.blocked_at(0.25, 1.25));
  EXPECT_FALSE(m.blocked_at(0.75, 1.25));
  EXPECT_FALSE(m.blocked_at(0.25, 0.75));
  EXPECT_EQ(m.free_cells(), 79u);
}

TEST(LoadMap, ReadsARosMapServerYaml) {
  test::TempDir dir;
  write_pgm(dir.file("plan.pgm"));
  test::write_bytes(dir.file("plan.yaml"),
                    "image: plan.pgm\nresolution: 0.5\norigin: [-1.0, -2.0, 0.0]\nnegate: 0\n"
                    "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
  expect_plan(load_map(dir.file("plan.yaml")));
}

TEST(LoadMap, ReadsAnImageWithAnIni) {
  test::TempDir dir;
  write_pgm(dir.file("plan.pgm"));
  test::write_bytes(
      dir.file("plan.ini"),
      "[map]\nimage = plan.pgm\nresolution_m = 0.5\norigin_x_m = -1\norigin_y_m = -2\n");
  expect_plan(load_map(dir.file("plan.ini")));
}

TEST(LoadMap, ReadsMrptGridmapGz) {
  const std::string path = "/usr/share/mrpt/datasets/2006-MalagaCampus.gridmap.gz";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " missing (Debian mrpt-common)";
  const auto g = load_map(path);
  const auto m = make_bitmap(g, 0.5);
  EXPECT_NEAR(m.resolution_m, 0.08, 1e-4);
  // A real building: a good share of free cells, and walls.
  EXPECT_GT(m.free_cells(), 10000u);
  EXPECT_LT(m.free_cells(), m.blocked.size());
}

TEST(LoadMap, BadFilesAreOneLineErrorsNamingThem) {
  test::TempDir dir;
  auto expect_error = [](const std::string& path, const std::string& what) {
    try {
      load_map(path);
      ADD_FAILURE() << "no error for " << path;
    } catch (const std::exception& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(what), std::string::npos) << e.what();
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
    }
  };
  expect_error(dir.file("none.gridmap.gz"), "no such map file");
  test::write_bytes(dir.file("plan.png.txt"), "x");
  expect_error(dir.file("plan.png.txt"), "unknown map format");
  test::write_bytes(dir.file("junk.gridmap"), "not a grid");
  expect_error(dir.file("junk.gridmap"), "not an MRPT occupancy grid");
  test::write_bytes(dir.file("bad.ini"), "[map]\nimage = plan.pgm\nresolution = 0.5\n");
  expect_error(dir.file("bad.ini"), "resolution");
}

}  // namespace
}  // namespace spinpdr::mapmatch
