#include "spinpdr/mapmatch/grid.h"

#include <cmath>
#include <limits>

namespace spinpdr::mapmatch {

bool OccupancyBitmap::blocked_at(double x_m, double y_m) const {
  const double u = (x_m - x_min_m) / resolution_m, v = (y_m - y_min_m) / resolution_m;
  if (!(u >= 0.0 && v >= 0.0 && u < width && v < height)) return true;  // NaN is blocked too
  return blocked_cell(static_cast<int>(u), static_cast<int>(v));
}

std::size_t OccupancyBitmap::free_cells() const {
  std::size_t n = 0;
  for (const auto b : blocked) n += b == 0;
  return n;
}

namespace {

bool cell_free(const mrpt::maps::COccupancyGridMap2D& grid, int cx, int cy, double free_threshold) {
  return grid.getCell(static_cast<unsigned>(cx), static_cast<unsigned>(cy)) > free_threshold;
}

}  // namespace

OccupancyBitmap make_bitmap(const mrpt::maps::COccupancyGridMap2D& grid, double free_threshold) {
  OccupancyBitmap m;
  m.width = static_cast<int>(grid.getSizeX());
  m.height = static_cast<int>(grid.getSizeY());
  m.x_min_m = grid.getXMin();
  m.y_min_m = grid.getYMin();
  m.resolution_m = grid.getResolution();
  m.blocked.resize(static_cast<std::size_t>(m.width) * static_cast<std::size_t>(m.height));
  for (int cy = 0; cy < m.height; ++cy)
    for (int cx = 0; cx < m.width; ++cx)
      m.blocked[static_cast<std::size_t>(cy) * static_cast<std::size_t>(m.width) +
                static_cast<std::size_t>(cx)] = cell_free(grid, cx, cy, free_threshold) ? 0 : 1;
  return m;
}

std::size_t count_free_cells(const mrpt::maps::COccupancyGridMap2D& grid, double free_threshold) {
  std::size_t n = 0;
  const int width = static_cast<int>(grid.getSizeX()), height = static_cast<int>(grid.getSizeY());
  for (int cy = 0; cy < height; ++cy)
    for (int cx = 0; cx < width; ++cx) n += cell_free(grid, cx, cy, free_threshold);
  return n;
}

bool segment_blocked(const OccupancyBitmap& map, double x0_m, double y0_m, double x1_m,
                     double y1_m) {
  // In cell units, so that cell (cx, cy) is the square [cx, cx+1) x [cy, cy+1).
  const double inv = 1.0 / map.resolution_m;
  const double u0 = (x0_m - map.x_min_m) * inv, v0 = (y0_m - map.y_min_m) * inv;
  const double u1 = (x1_m - map.x_min_m) * inv, v1 = (y1_m - map.y_min_m) * inv;
  const double lim_u = map.width, lim_v = map.height;
  // Both end points inside the grid (the grid is convex, so then is the whole segment); this
  // also rejects NaN.
  if (!(u0 >= 0.0 && v0 >= 0.0 && u0 < lim_u && v0 < lim_v && u1 >= 0.0 && v1 >= 0.0 &&
        u1 < lim_u && v1 < lim_v))
    return true;
  int cx = static_cast<int>(u0), cy = static_cast<int>(v0);
  const int ex = static_cast<int>(u1), ey = static_cast<int>(v1);
  const std::uint8_t* cells = map.blocked.data();
  const int w = map.width;
  if (cells[cy * w + cx]) return true;
  const double du = u1 - u0, dv = v1 - v0;
  const int sx = du > 0.0 ? 1 : -1, sy = dv > 0.0 ? 1 : -1;
  constexpr double inf = std::numeric_limits<double>::infinity();
  // Parameter t in [0, 1] along the segment at which the next vertical / horizontal cell
  // boundary is crossed, and the t between successive boundaries.
  const double t_dx = du != 0.0 ? std::abs(1.0 / du) : inf;
  const double t_dy = dv != 0.0 ? std::abs(1.0 / dv) : inf;
  double t_x = du > 0.0 ? (cx + 1 - u0) * t_dx : du < 0.0 ? (u0 - cx) * t_dx : inf;
  double t_y = dv > 0.0 ? (cy + 1 - v0) * t_dy : dv < 0.0 ? (v0 - cy) * t_dy : inf;
  // Each boundary crossing moves one cell towards the end cell; the number of crossings is
  // known, which keeps rounding in t from running past the end.
  int remaining = std::abs(ex - cx) + std::abs(ey - cy);
  while (remaining > 0) {
    // Once a coordinate has reached its end cell only the other one may move, whatever
    // rounding says about t.
    const bool x_done = cx == ex, y_done = cy == ey;
    if (!x_done && !y_done && t_x == t_y) {
      // Through a corner: the two side cells touch the segment at one point.
      if (cells[cy * w + cx + sx] || cells[(cy + sy) * w + cx]) return true;
      cx += sx;
      cy += sy;
      t_x += t_dx;
      t_y += t_dy;
      remaining -= 2;
    } else if (y_done || (!x_done && t_x < t_y)) {
      cx += sx;
      t_x += t_dx;
      --remaining;
    } else {
      cy += sy;
      t_y += t_dy;
      --remaining;
    }
    if (cells[cy * w + cx]) return true;
  }
  return false;
}

std::size_t count_wall_crossings(const OccupancyBitmap& map, const core::Track& track) {
  std::size_t n = 0;
  for (std::size_t i = 1; i < track.size(); ++i)
    n += segment_blocked(map, track[i - 1].pose.x(), track[i - 1].pose.y(), track[i].pose.x(),
                         track[i].pose.y());
  return n;
}

}  // namespace spinpdr::mapmatch
