// Route planning through a floor plan: A* with a clearance cost, string pulling, rounding.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <queue>
#include <sstream>
#include <stdexcept>

#include "spinpdr/sim/floorplan.h"

namespace spinpdr::sim {
namespace {

// Tighter corners than this would turn the walker faster than people turn while walking.
constexpr double kMinRadiusM = 0.3;

std::string num(double v) {
  std::ostringstream o;
  o << v;
  return o.str();
}

std::string where(const Eigen::Vector2d& p) {
  std::ostringstream o;
  o << "(" << p.x() << ", " << p.y() << ")";
  return o.str();
}

struct Grid {
  const ClearanceMap& map;
  double min_clearance_m;
  bool passable(int cx, int cy) const {
    return cx >= 0 && cy >= 0 && cx < map.size_x() && cy < map.size_y() &&
           map.at_cell(cx, cy) >= min_clearance_m;
  }
};

// A* from cell a to cell b; cells of the path, a first.
std::vector<int> astar(const Grid& g, int a, int b, double preferred_m) {
  const int nx = g.map.size_x();
  const std::size_t n = static_cast<std::size_t>(nx) * g.map.size_y();
  std::vector<float> cost(n, std::numeric_limits<float>::infinity());
  std::vector<std::int32_t> parent(n, -1);
  std::vector<std::uint8_t> done(n, 0);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const auto h = [&](int c) { return std::hypot(c % nx - b % nx, c / nx - b / nx); };
  cost[a] = 0.0f;
  open.push({h(a), a});
  static const int dx[8] = {1, -1, 0, 0, 1, 1, -1, -1}, dy[8] = {0, 0, 1, -1, 1, -1, 1, -1};
  while (!open.empty()) {
    const int c = open.top().second;
    open.pop();
    if (done[c]) continue;
    done[c] = 1;
    if (c == b) break;
    const int cx = c % nx, cy = c / nx;
    for (int k = 0; k < 8; ++k) {
      const int x = cx + dx[k], y = cy + dy[k];
      if (!g.passable(x, y)) continue;
      const int m = y * nx + x;
      // Step length in cells, dearer where the clearance is below the preferred one.
      const double shortfall =
          std::max(0.0, preferred_m - g.map.at_cell(x, y)) / std::max(preferred_m, 1e-9);
      const double step = (k < 4 ? 1.0 : std::sqrt(2.0)) * (1.0 + 4.0 * shortfall);
      if (cost[c] + step < cost[m]) {
        cost[m] = static_cast<float>(cost[c] + step);
        parent[m] = c;
        open.push({cost[m] + h(m), m});
      }
    }
  }
  std::vector<int> cells;
  if (!done[b]) return cells;
  for (int c = b; c != -1; c = parent[c]) cells.push_back(c);
  std::reverse(cells.begin(), cells.end());
  return cells;
}

bool segment_clear(const ClearanceMap& map, const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                   double clearance_m) {
  const double step = 0.5 * map.resolution_m();
  const int n = static_cast<int>(std::ceil((b - a).norm() / step));
  for (int i = 0; i <= n; ++i) {
    const Eigen::Vector2d p = a + (b - a) * (n == 0 ? 0.0 : double(i) / n);
    if (map.at(p.x(), p.y()) < clearance_m) return false;
  }
  return true;
}

// String pulling: from each kept point, the farthest next point still in clear sight.
std::vector<Eigen::Vector2d> shortcut(const ClearanceMap& map,
                                      const std::vector<Eigen::Vector2d>& pts, double clr) {
  std::vector<Eigen::Vector2d> out{pts.front()};
  std::size_t i = 0;
  while (i + 1 < pts.size()) {
    std::size_t j = i + 1;
    while (j + 1 < pts.size() && segment_clear(map, pts[i], pts[j + 1], clr)) ++j;
    out.push_back(pts[j]);
    i = j;
  }
  return out;
}

}  // namespace

std::vector<Eigen::Vector2d> plan_polyline(const ClearanceMap& map,
                                           const std::vector<Eigen::Vector2d>& stops,
                                           const PlannerParams& params) {
  if (stops.size() < 2) throw std::runtime_error("a floor-plan route needs at least two stops");
  const Grid g{map, params.clearance_m};
  std::vector<int> cells;
  for (const auto& s : stops) {
    const int cx = map.index_x(s.x()), cy = map.index_y(s.y());
    if (!g.passable(cx, cy))
      throw std::runtime_error("stop " + where(s) + " is not in free space " +
                               num(params.clearance_m) + " m from walls (clearance " +
                               num(map.at(s.x(), s.y())) + " m)");
    cells.push_back(cy * map.size_x() + cx);
  }
  std::vector<Eigen::Vector2d> poly{stops.front()};
  for (std::size_t k = 0; k + 1 < stops.size(); ++k) {
    const auto leg = astar(g, cells[k], cells[k + 1], params.preferred_clearance_m);
    if (leg.empty())
      throw std::runtime_error("no path from " + where(stops[k]) + " to " + where(stops[k + 1]) +
                               " keeps " + num(params.clearance_m) + " m from walls");
    std::vector<Eigen::Vector2d> pts{stops[k]};
    for (std::size_t i = 1; i + 1 < leg.size(); ++i)
      pts.emplace_back(map.cell_x(leg[i] % map.size_x()), map.cell_y(leg[i] / map.size_x()));
    pts.push_back(stops[k + 1]);
    const auto short_leg = shortcut(map, pts, params.clearance_m);
    poly.insert(poly.end(), short_leg.begin() + 1, short_leg.end());
  }
  return poly;
}

SmoothPath smooth_in_free_space(const ClearanceMap& map,
                                const std::vector<Eigen::Vector2d>& polyline,
                                const PlannerParams& params) {
  auto radius = max_corner_radii(polyline);
  for (auto& r : radius) r = std::min(r, params.corner_radius_m);
  const double need_m = 0.5 * params.clearance_m, step_m = 0.25 * map.resolution_m();
  for (int attempt = 0; attempt < 1000; ++attempt) {
    SmoothPath path(polyline, radius);
    // Find the worst point; shrink the corner nearest to it.
    double worst = std::numeric_limits<double>::infinity(), worst_s = 0.0;
    for (double s = 0.0; s <= path.length_m(); s += step_m) {
      const auto p = path.at(s).p_m;
      const double c = map.at(p.x(), p.y());
      if (c < worst) worst = c, worst_s = s;
    }
    if (worst >= need_m) return path;
    const Eigen::Vector2d p = path.at(worst_s).p_m;
    std::size_t nearest = 0;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t k = 1; k + 1 < polyline.size(); ++k)
      if (radius[k - 1] > kMinRadiusM && (polyline[k] - p).norm() < best)
        best = (polyline[k] - p).norm(), nearest = k;
    if (nearest == 0) break;
    radius[nearest - 1] = std::max(kMinRadiusM, 0.5 * radius[nearest - 1]);
  }
  throw std::runtime_error("the planned route cannot be smoothed within " + num(need_m) +
                           " m of clearance");
}

}  // namespace spinpdr::sim
