// Exact grid traversal: the segment test against an exact reference (segment-box
// intersection for every blocked cell), one-pixel walls in every orientation, the map edge.
#include "spinpdr/mapmatch/grid.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace spinpdr::mapmatch {
namespace {

// An all-free w x h grid of 1 m cells with its corner at the origin (cell units = metres).
OccupancyBitmap empty_map(int w, int h) {
  OccupancyBitmap m;
  m.width = w;
  m.height = h;
  m.resolution_m = 1.0;
  m.blocked.assign(static_cast<std::size_t>(w * h), 0);
  return m;
}

void block(OccupancyBitmap& m, int cx, int cy) {
  m.blocked[static_cast<std::size_t>(cy * m.width + cx)] = 1;
}

// Liang-Barsky: does the segment meet the closed square [cx, cx+1] x [cy, cy+1]?
bool meets_cell(double x0, double y0, double x1, double y1, int cx, int cy) {
  double t0 = 0.0, t1 = 1.0;
  const double dx = x1 - x0, dy = y1 - y0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {x0 - cx, cx + 1 - x0, y0 - cy, cy + 1 - y0};
  for (int k = 0; k < 4; ++k) {
    if (p[k] == 0.0) {
      if (q[k] < 0.0) return false;
    } else {
      const double r = q[k] / p[k];
      if (p[k] < 0.0)
        t0 = std::max(t0, r);
      else
        t1 = std::min(t1, r);
    }
  }
  return t0 <= t1;
}

bool reference_blocked(const OccupancyBitmap& m, double x0, double y0, double x1, double y1) {
  for (int cy = 0; cy < m.height; ++cy)
    for (int cx = 0; cx < m.width; ++cx)
      if (m.blocked_cell(cx, cy) && meets_cell(x0, y0, x1, y1, cx, cy)) return true;
  return false;
}

TEST(SegmentBlocked, FreeSegmentsInAnEmptyMapAreFree) {
  const auto m = empty_map(10, 10);
  EXPECT_FALSE(segment_blocked(m, 0.5, 0.5, 9.5, 9.5));
  EXPECT_FALSE(segment_blocked(m, 9.5, 0.2, 0.1, 9.9));
  EXPECT_FALSE(segment_blocked(m, 3.3, 3.3, 3.3, 3.3));  // zero length
  EXPECT_FALSE(segment_blocked(m, 2.0, 2.0, 7.0, 7.0));  // exactly through corners
}

TEST(SegmentBlocked, OutsideTheMapAndNaNAreBlocked) {
  const auto m = empty_map(10, 10);
  EXPECT_TRUE(segment_blocked(m, 5.0, 5.0, 10.5, 5.0));
  EXPECT_TRUE(segment_blocked(m, -0.1, 5.0, 5.0, 5.0));
  EXPECT_TRUE(segment_blocked(m, 5.0, 5.0, std::nan(""), 5.0));
}

TEST(SegmentBlocked, AOneCellWallCannotBeJumpedWhateverTheStep) {
  auto m = empty_map(20, 5);
  for (int y = 0; y < 5; ++y) block(m, 10, y);
  // End points far on both sides: an end-point test would call these free.
  EXPECT_TRUE(segment_blocked(m, 9.9, 2.5, 11.1, 2.5));
  EXPECT_TRUE(segment_blocked(m, 1.0, 0.5, 19.0, 4.5));
  EXPECT_FALSE(segment_blocked(m, 1.0, 0.5, 9.99, 4.5));
}

TEST(SegmentBlocked, OnePixelDiagonalWallsStopEveryCrossing) {
  // Cells touching only at their corners, in both diagonal directions: a ray that slips
  // between two cells of the wall passes exactly through their shared corner.
  for (const bool rising : {true, false}) {
    auto m = empty_map(12, 12);
    for (int k = 0; k < 12; ++k) block(m, k, rising ? k : 11 - k);
    for (int k = 1; k < 11; ++k) {
      const double c = k;  // the corner between wall cells k-1 and k
      const double cy = rising ? c : 12 - c;
      // Perpendicular to the wall, exactly through the corner, and a hair beside it.
      for (const double off : {0.0, 1e-9, -1e-9, 0.3}) {
        const double dx = 0.6, dy = rising ? -0.6 : 0.6;
        EXPECT_TRUE(segment_blocked(m, c - dx + off, cy - dy, c + dx + off, cy + dy))
            << "rising " << rising << " k " << k << " off " << off;
      }
    }
  }
}

TEST(SegmentBlocked, MatchesAnExactReferenceOnRandomWalls) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> coord(0.0, 16.0);
  std::bernoulli_distribution wall(0.08);
  int blocked = 0, free = 0;
  for (int map_i = 0; map_i < 20; ++map_i) {
    auto m = empty_map(16, 16);
    for (int cy = 0; cy < 16; ++cy)
      for (int cx = 0; cx < 16; ++cx)
        if (wall(gen)) block(m, cx, cy);
    for (int s = 0; s < 500; ++s) {
      const double x0 = coord(gen), y0 = coord(gen);
      // Steps of up to a few cells, like a walker's step on a fine grid.
      const double x1 = std::clamp(x0 + (coord(gen) - 8.0) / 2.0, 0.0, 15.999);
      const double y1 = std::clamp(y0 + (coord(gen) - 8.0) / 2.0, 0.0, 15.999);
      const bool expected = reference_blocked(m, x0, y0, x1, y1);
      ASSERT_EQ(segment_blocked(m, x0, y0, x1, y1), expected)
          << x0 << ' ' << y0 << " -> " << x1 << ' ' << y1;
      (expected ? blocked : free)++;
    }
  }
  // Both answers were exercised many times.
  EXPECT_GT(blocked, 1000);
  EXPECT_GT(free, 1000);
}

TEST(SegmentBlocked, UsesTheMapsOriginAndResolution) {
  auto m = empty_map(10, 10);
  m.x_min_m = -2.0;
  m.y_min_m = 3.0;
  m.resolution_m = 0.1;
  block(m, 5, 5);  // x in [-1.5, -1.4), y in [3.5, 3.6)
  EXPECT_TRUE(m.blocked_at(-1.45, 3.55));
  EXPECT_FALSE(m.blocked_at(-1.55, 3.55));
  EXPECT_TRUE(segment_blocked(m, -1.9, 3.55, -1.1, 3.55));
  EXPECT_FALSE(segment_blocked(m, -1.9, 3.65, -1.1, 3.65));
}

TEST(CountWallCrossings, CountsEverySegmentThroughAWall) {
  auto m = empty_map(20, 5);
  for (int y = 0; y < 5; ++y) block(m, 10, y);
  core::Track t;
  for (const double x : {2.0, 8.0, 12.0, 14.0, 9.0, 5.0}) t.push_back({0.0, {x, 2.5, 0.0}});
  EXPECT_EQ(count_wall_crossings(m, t), 2u);
}

TEST(MakeBitmap, FreeIsAboveTheThresholdAndUnknownIsBlocked) {
  mrpt::maps::COccupancyGridMap2D g(0.0f, 1.0f, 0.0f, 1.0f, 0.25f);  // 4 x 4, all unknown
  g.setCell(1, 2, 1.0f);
  g.setCell(2, 2, 0.0f);
  const auto m = make_bitmap(g, 0.5);
  ASSERT_EQ(m.width, 4);
  ASSERT_EQ(m.height, 4);
  EXPECT_FALSE(m.blocked_cell(1, 2));
  EXPECT_TRUE(m.blocked_cell(2, 2));
  EXPECT_TRUE(m.blocked_cell(0, 0));  // unknown (0.5)
  EXPECT_EQ(m.free_cells(), 1u);
  EXPECT_FALSE(m.blocked_at(g.idx2x(1), g.idx2y(2)));
}

TEST(CountFreeCells, AgreesWithTheBitmapAtEveryThreshold) {
  mrpt::maps::COccupancyGridMap2D g(0.0f, 2.0f, 0.0f, 1.0f, 0.25f);  // 8 x 4, all unknown
  for (unsigned c = 0; c < 8; ++c) g.setCell(c, c % 4, static_cast<float>(c) / 7.0f);
  for (const double threshold : {0.0, 0.3, 0.5, 0.9, 1.0}) {
    SCOPED_TRACE(threshold);
    EXPECT_EQ(count_free_cells(g, threshold), make_bitmap(g, threshold).free_cells());
  }
  EXPECT_EQ(count_free_cells(g, 0.5), 4u);  // 4/7 .. 7/7; unknown (0.5) is not above 0.5
}

}  // namespace
}  // namespace spinpdr::mapmatch
