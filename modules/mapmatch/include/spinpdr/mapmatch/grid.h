#pragma once
#include <mrpt/maps/COccupancyGridMap2D.h>

#include <cstdint>
#include <string>
#include <vector>

#include "spinpdr/core/track.h"

namespace spinpdr::mapmatch {

/// An occupancy grid reduced to one byte per cell (1: a walker cannot be there), so that the
/// particle filter's inner loop reads plain memory instead of MRPT's log-odds cells.
struct OccupancyBitmap {
  int width = 0, height = 0;            ///< cells
  double x_min_m = 0.0, y_min_m = 0.0;  ///< the outer corner of cell (0, 0)
  double resolution_m = 1.0;            ///< cell side
  std::vector<std::uint8_t> blocked;    ///< row-major, y up: cell (cx, cy) at cy * width + cx

  bool blocked_cell(int cx, int cy) const {
    return cx < 0 || cy < 0 || cx >= width || cy >= height ||
           blocked[static_cast<std::size_t>(cy) * static_cast<std::size_t>(width) +
                   static_cast<std::size_t>(cx)] != 0;
  }
  /// Outside the grid counts as blocked: nobody walks off the map.
  bool blocked_at(double x_m, double y_m) const;
  std::size_t free_cells() const;
};

/// A cell is free when MRPT's probability of free space is above `free_threshold` (0.5 makes
/// unknown cells, which MRPT stores as 0.5, walls too).
OccupancyBitmap make_bitmap(const mrpt::maps::COccupancyGridMap2D& grid, double free_threshold);
/// make_bitmap(grid, free_threshold).free_cells() without building the bitmap.
std::size_t count_free_cells(const mrpt::maps::COccupancyGridMap2D& grid, double free_threshold);

/// True when the segment from (x0, y0) to (x1, y1) touches a blocked cell, the cells of both
/// end points included. Exact grid traversal (Amanatides & Woo 1987): every cell the segment
/// passes through is visited once, in order, so a one-cell wall cannot be jumped over
/// whatever the step length. Where the segment passes exactly through a cell corner both
/// side cells are tested, so that diagonal walls made of cells touching at their corners
/// are walls.
bool segment_blocked(const OccupancyBitmap& map, double x0_m, double y0_m, double x1_m,
                     double y1_m);

/// The number of consecutive pose pairs of `track` whose segment is blocked (a track point in
/// a wall counts for the segments on both sides of it).
std::size_t count_wall_crossings(const OccupancyBitmap& map, const core::Track& track);

}  // namespace spinpdr::mapmatch
