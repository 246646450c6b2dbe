#include "spinpdr/sim/route.h"

#include <cmath>
#include <stdexcept>

#include "spinpdr/sim/floorplan.h"

namespace spinpdr::sim {
namespace {

// Closes and repeats the point list as the route asks.
std::vector<Eigen::Vector2d> expand(std::vector<Eigen::Vector2d> pts, bool closed, int laps) {
  if (closed && (pts.back() - pts.front()).norm() > 1e-9) pts.push_back(pts.front());
  const std::vector<Eigen::Vector2d> lap(pts.begin() + 1, pts.end());
  for (int k = 1; k < laps; ++k) pts.insert(pts.end(), lap.begin(), lap.end());
  return pts;
}

double polyline_length(const std::vector<Eigen::Vector2d>& pts) {
  double sum = 0.0;
  for (std::size_t k = 1; k < pts.size(); ++k) sum += (pts[k] - pts[k - 1]).norm();
  return sum;
}

SmoothPath rounded(const std::vector<Eigen::Vector2d>& pts, double radius_m) {
  try {
    return SmoothPath(pts, std::vector<double>(pts.size() >= 2 ? pts.size() - 2 : 0, radius_m));
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("[route] ") + e.what() +
                             " (points counted from 0 after closing and laps; a smaller "
                             "corner_radius_m may fit)");
  }
}

SmoothPath waypoint_route(const RouteParams& r) {
  auto pts = expand(r.waypoints_m, r.closed, r.laps);
  SmoothPath path = rounded(pts, r.corner_radius_m);
  if (!r.length_m) return path;
  // Rounding shortens the polyline by an amount that depends on the turns and radii only, so
  // scaling the points about the start by c gives length c * polyline - deficit.
  const double poly = polyline_length(pts);
  const double c = (*r.length_m + poly - path.length_m()) / poly;
  if (!(c > 0.0)) throw std::runtime_error("[route] length_m is too short for these corners");
  for (auto& p : pts) p = pts.front() + c * (p - pts.front());
  return rounded(pts, r.corner_radius_m);
}

SmoothPath map_route(const RouteParams& r) {
  const auto grid = load_occupancy_grid(r.map_path);
  const ClearanceMap clearance(grid, r.planner.free_threshold);
  const auto stops = expand(r.stops_m, r.closed, r.laps);
  try {
    return smooth_in_free_space(clearance, plan_polyline(clearance, stops, r.planner), r.planner);
  } catch (const std::invalid_argument& e) {
    throw std::runtime_error(std::string("[route] planned path: ") + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("[route] ") + r.map_path + ": " + e.what());
  }
}

}  // namespace

SmoothPath build_route(const RouteParams& route) {
  return route.map_path.empty() ? waypoint_route(route) : map_route(route);
}

std::vector<Dipole> place_random_dipoles(const SmoothPath& path, const AnomalyParams& params,
                                         Rng& rng) {
  std::vector<Dipole> out;
  const Eigen::Vector2d start = path.at(0.0).p_m;
  const auto far_enough = [&](const Eigen::Vector2d& q) {
    if ((q - start).norm() < params.keep_clear_of_start_m) return false;
    for (double s = 0.0; s <= path.length_m(); s += 0.25)
      if ((path.at(s).p_m - q).norm() < params.random_offset_min_m - 1e-9) return false;
    return true;
  };
  for (int k = 0; k < params.random_count; ++k) {
    for (int attempt = 0; attempt < 200; ++attempt) {
      const PathPoint pp = path.at(rng.uniform() * path.length_m());
      const double side = rng.uniform() < 0.5 ? -1.0 : 1.0;
      const double offset =
          params.random_offset_min_m +
          rng.uniform() * (params.random_offset_max_m - params.random_offset_min_m);
      const double height =
          params.random_height_min_m +
          rng.uniform() * (params.random_height_max_m - params.random_height_min_m);
      const double mx = rng.normal(), my = rng.normal(), mz = rng.normal();
      const double magnitude = params.random_moment_Am2 * (0.5 + rng.uniform());
      const Eigen::Vector2d q =
          pp.p_m + side * offset * Eigen::Vector2d(-std::sin(pp.psi_rad), std::cos(pp.psi_rad));
      if (!far_enough(q)) continue;
      const Eigen::Vector3d m(mx, my, mz);
      out.push_back({{q.x(), q.y(), height}, magnitude * m.normalized()});
      break;
    }
  }
  return out;
}

}  // namespace spinpdr::sim
