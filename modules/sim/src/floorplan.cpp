#include "spinpdr/sim/floorplan.h"

#include <mrpt/io/CFileGZInputStream.h>
#include <mrpt/serialization/CArchive.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <stdexcept>

#include "spinpdr/core/errors.h"

namespace spinpdr::sim {
namespace {

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

}  // namespace

mrpt::maps::COccupancyGridMap2D load_occupancy_grid(const std::string& path) {
  if (!std::filesystem::exists(path)) throw core::IoError(path, "no such file");
  try {
    if (ends_with(path, ".yaml") || ends_with(path, ".yml"))
      return mrpt::maps::COccupancyGridMap2D::FromROSMapServerYAML(path);
    mrpt::io::CFileGZInputStream in;
    if (!in.open(path)) throw core::IoError(path, "cannot be opened");
    mrpt::maps::COccupancyGridMap2D grid;
    mrpt::serialization::archiveFrom(in) >> grid;
    return grid;
  } catch (const core::IoError&) {
    throw;
  } catch (const std::exception& e) {
    throw core::IoError(path, "not an occupancy grid (.gridmap[.gz] or ROS .yaml): " +
                                  core::brief_message(e.what()));
  }
}

void distance_transform_1d(const std::vector<double>& f, std::vector<double>& d) {
  const int n = static_cast<int>(f.size());
  d.assign(n, 0.0);
  if (n == 0) return;
  std::vector<int> v(n);
  std::vector<double> z(n + 1);
  int k = 0;
  v[0] = 0;
  z[0] = -std::numeric_limits<double>::infinity();
  z[1] = std::numeric_limits<double>::infinity();
  const auto meet = [&](int q, int p) {
    return ((f[q] + double(q) * q) - (f[p] + double(p) * p)) / (2.0 * q - 2.0 * p);
  };
  for (int q = 1; q < n; ++q) {
    double s = meet(q, v[k]);
    while (s <= z[k]) s = meet(q, v[--k]);
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = std::numeric_limits<double>::infinity();
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    d[q] = double(q - v[k]) * (q - v[k]) + f[v[k]];
  }
}

ClearanceMap::ClearanceMap(const mrpt::maps::COccupancyGridMap2D& grid, double free_threshold)
    : nx_(static_cast<int>(grid.getSizeX()) + 2),
      ny_(static_cast<int>(grid.getSizeY()) + 2),
      res_m_(grid.getResolution()) {
  // One ring of non-free cells around the grid stands for the unmapped outside.
  x0_m_ = grid.getXMin() - res_m_;
  y0_m_ = grid.getYMin() - res_m_;
  constexpr double kFar = 1e20;
  std::vector<double> sq(static_cast<std::size_t>(nx_) * ny_);
  for (int cy = 0; cy < ny_; ++cy)
    for (int cx = 0; cx < nx_; ++cx) {
      const bool inside = cx > 0 && cy > 0 && cx < nx_ - 1 && cy < ny_ - 1;
      const bool free = inside && grid.getCell(cx - 1, cy - 1) > free_threshold;
      sq[cy * nx_ + cx] = free ? kFar : 0.0;
    }
  std::vector<double> f, d;
  for (int cy = 0; cy < ny_; ++cy) {  // rows, then columns
    f.assign(sq.begin() + cy * nx_, sq.begin() + (cy + 1) * nx_);
    distance_transform_1d(f, d);
    std::copy(d.begin(), d.end(), sq.begin() + cy * nx_);
  }
  clearance_m_.resize(sq.size());
  f.resize(ny_);
  for (int cx = 0; cx < nx_; ++cx) {
    for (int cy = 0; cy < ny_; ++cy) f[cy] = sq[cy * nx_ + cx];
    distance_transform_1d(f, d);
    // Centre-to-centre distance less half a cell diagonal: a lower bound on the distance from
    // this cell's centre to the nearest point of a non-free cell (0 for a non-free cell).
    for (int cy = 0; cy < ny_; ++cy)
      clearance_m_[cy * nx_ + cx] =
          static_cast<float>(std::max(0.0, (std::sqrt(d[cy]) - std::sqrt(0.5)) * res_m_));
  }
}

int ClearanceMap::index_x(double x_m) const {
  return static_cast<int>(std::floor((x_m - x0_m_) / res_m_));
}
int ClearanceMap::index_y(double y_m) const {
  return static_cast<int>(std::floor((y_m - y0_m_) / res_m_));
}

double ClearanceMap::at(double x_m, double y_m) const {
  const int cx = index_x(x_m), cy = index_y(y_m);
  if (cx < 0 || cy < 0 || cx >= nx_ || cy >= ny_) return 0.0;
  return clearance_m_[cy * nx_ + cx];
}

double min_clearance_along(const SmoothPath& path, const ClearanceMap& map, double step_m) {
  double worst = std::numeric_limits<double>::infinity();
  const int n = static_cast<int>(std::ceil(path.length_m() / step_m));
  for (int i = 0; i <= n; ++i) {
    const auto p = path.at(std::min(i * step_m, path.length_m())).p_m;
    worst = std::min(worst, map.at(p.x(), p.y()));
  }
  return worst;
}

}  // namespace spinpdr::sim
