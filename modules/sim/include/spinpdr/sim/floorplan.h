#pragma once
#include <mrpt/maps/COccupancyGridMap2D.h>

#include <Eigen/Core>

#include <string>
#include <vector>

#include "spinpdr/sim/path.h"

namespace spinpdr::sim {

/// Reads an occupancy grid: MRPT's serialised COccupancyGridMap2D (.gridmap, .gridmap.gz, gzip
/// or plain) or a ROS map_server YAML with its image. Throws core::IoError naming the file.
mrpt::maps::COccupancyGridMap2D load_occupancy_grid(const std::string& path);

/// Squared Euclidean distance transform of one row (Felzenszwalb and Huttenlocher): d[q] =
/// min over p of (q - p)^2 + f[p]. `f` holds 0 at sites and a large value elsewhere.
void distance_transform_1d(const std::vector<double>& f, std::vector<double>& d);

/// Distance from every cell centre to the nearest cell that is not free [m], exact Euclidean.
/// A cell is free when its probability of being free exceeds `free_threshold`; unknown cells
/// (0.5) and everything outside the grid count as not free, so a walker never leaves the
/// mapped space.
class ClearanceMap {
 public:
  ClearanceMap(const mrpt::maps::COccupancyGridMap2D& grid, double free_threshold);
  /// Clearance of the cell holding (x, y) [m]; 0 outside the grid.
  double at(double x_m, double y_m) const;
  double resolution_m() const { return res_m_; }
  int size_x() const { return nx_; }
  int size_y() const { return ny_; }
  double cell_x(int cx) const { return x0_m_ + (cx + 0.5) * res_m_; }
  double cell_y(int cy) const { return y0_m_ + (cy + 0.5) * res_m_; }
  int index_x(double x_m) const;
  int index_y(double y_m) const;
  double at_cell(int cx, int cy) const { return clearance_m_[cy * nx_ + cx]; }

 private:
  int nx_ = 0, ny_ = 0;
  double x0_m_ = 0.0, y0_m_ = 0.0, res_m_ = 1.0;
  std::vector<float> clearance_m_;
};

/// Route planning through a floor plan ([route] with map = ...).
struct PlannerParams {
  double clearance_m = 0.5;            ///< no point of the path closer to a non-free cell
  double preferred_clearance_m = 1.2;  ///< cells closer than this cost more (stay central)
  double corner_radius_m = 1.5;        ///< largest corner radius of the smoothed path
  double free_threshold = 0.6;         ///< probability of free above which a cell is free
};

/// A* on the 8-connected grid between consecutive stops, through cells with at least
/// clearance_m, with a cost that grows as the clearance drops below preferred_clearance_m;
/// each leg is then shortened to the fewest straight segments that keep clearance_m. The
/// stops stay vertices. Throws std::runtime_error for a stop in a wall or an unreachable one.
/// A stop where the route doubles back (out and back along one corridor) makes a turn the
/// smoothing rejects; put a second stop beside it.
std::vector<Eigen::Vector2d> plan_polyline(const ClearanceMap& map,
                                           const std::vector<Eigen::Vector2d>& stops,
                                           const PlannerParams& params);

/// The polyline with rounded corners, each radius as large as fits (up to corner_radius_m)
/// and halved (down to 0.3 m) until the smooth path keeps at least half of clearance_m at
/// every point.
/// Throws std::runtime_error when no radius does.
SmoothPath smooth_in_free_space(const ClearanceMap& map,
                                const std::vector<Eigen::Vector2d>& polyline,
                                const PlannerParams& params);

/// Smallest clearance along a path, sampled every step_m.
double min_clearance_along(const SmoothPath& path, const ClearanceMap& map, double step_m);

}  // namespace spinpdr::sim
