// Figures in the world frame: the map overlay and the particle clouds.
#include <mrpt/maps/COccupancyGridMap2D.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "canvas.h"
#include "spinpdr/eval/metrics.h"
#include "spinpdr/render/figures.h"
#include "spinpdr/render/ticks.h"

namespace spinpdr::render {
namespace {

using detail::Canvas;
using detail::Frame;
using detail::LegendEntry;

struct Bounds {
  double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
  void add(double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    xlo = std::min(xlo, x);
    xhi = std::max(xhi, x);
    ylo = std::min(ylo, y);
    yhi = std::max(yhi, y);
  }
  void add(const core::Track& t) {
    for (const auto& p : t) add(p.pose.x(), p.pose.y());
  }
  bool empty() const { return xlo > xhi; }
};

// The data's extent with a margin (at least 5 m across, so that a standing walk shows); the
// map's extent when there is no data.
Frame world_frame(const cv::Rect& rect, Bounds b, const mrpt::maps::COccupancyGridMap2D* map) {
  if (b.empty() && map) {
    b.add(map->getXMin(), map->getYMin());
    b.add(map->getXMax(), map->getYMax());
  }
  if (b.empty()) b.add(0.0, 0.0);
  const double margin = std::max(0.06 * std::max(b.xhi - b.xlo, b.yhi - b.ylo), 2.5);
  return detail::equal_aspect_frame(rect, b.xlo - margin, b.xhi + margin, b.ylo - margin,
                                    b.yhi + margin);
}

bool in_focus(const MapFigure& f, const std::string& name) {
  return f.focus.empty() || std::find(f.focus.begin(), f.focus.end(), name) != f.focus.end();
}

// With a focus and something true to fit to, the truth, the waypoints and the track whose
// waypoint errors are drawn (the best: waypoints are a walk's corners, not all of it): a track
// that ends 80 m away does not make a blob of the walk. Otherwise every track drawn (one left
// out by [render] algorithms does not shrink the others).
Bounds map_bounds(const MapFigure& f, const RenderOptions& options) {
  Bounds b;
  if (f.ground_truth) b.add(*f.ground_truth);
  for (const auto& w : f.waypoints) b.add(w.x_m, w.y_m);
  if (!f.focus.empty() && !b.empty()) {
    for (const auto& t : f.tracks)
      if (f.waypoint_errors_for && t.name == *f.waypoint_errors_for) b.add(t.track);
    return b;
  }
  for (const auto& t : f.tracks)
    if (options.draws(t.name) && in_focus(f, t.name)) b.add(t.track);
  return b;
}

// The grid's free-space probability as grey levels (free white, occupied black); outside the
// grid the background stays white.
void draw_grid_map(Canvas& c, const Frame& f, const mrpt::maps::COccupancyGridMap2D& map) {
  cv::Mat roi = c.mat()(f.rect);
  const double m_per_px = (f.x1 - f.x0) / f.rect.width;
  for (int r = 0; r < roi.rows; ++r) {
    const double y = f.y1 - (r + 0.5) * m_per_px;
    if (y < map.getYMin() || y >= map.getYMax()) continue;
    auto* row = roi.ptr<cv::Vec3b>(r);
    for (int col = 0; col < roi.cols; ++col) {
      const double x = f.x0 + (col + 0.5) * m_per_px;
      if (x < map.getXMin() || x >= map.getXMax()) continue;
      const auto g = static_cast<std::uint8_t>(std::lround(255.0 * map.getPos(x, y)));
      row[col] = cv::Vec3b(g, g, g);
    }
  }
}

void line_of(Canvas& c, const Frame& f, const core::Track& t, Rgb colour, int th, LineStyle style) {
  std::vector<double> x, y;
  for (const auto& p : t) {
    x.push_back(p.pose.x());
    y.push_back(p.pose.y());
  }
  c.line(f, x, y, colour, th, style);
}

// The tracks the options draw and the figure is about, in drawing order.
std::vector<const NamedTrack*> drawn(const MapFigure& fig, const RenderOptions& options) {
  std::vector<std::string> names;
  for (const auto& t : fig.tracks) names.push_back(t.name);
  std::vector<const NamedTrack*> out;
  for (const std::size_t i : drawing_order(names))
    if (options.draws(fig.tracks[i].name) && in_focus(fig, fig.tracks[i].name))
      out.push_back(&fig.tracks[i]);
  return out;
}

std::string metres(double v) {
  std::ostringstream o;
  o << std::setprecision(3) << v << " m";
  return o.str();
}

// The largest of 1, 2, 5 times a power of ten that is at most x.
double nice_floor(double x) {
  const double p = std::pow(10.0, std::floor(std::log10(x)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * p <= x) return m * p;
  return p;
}

// A scale bar and a north arrow (ENU: north is +y, up), at the foot of the legend column so
// that they never hide a track.
void draw_scale_and_north(Canvas& c, const Frame& f, std::size_t legend_entries) {
  cv::Mat& m = c.mat();
  const cv::Rect& box = c.legend_rect();
  if (box.width < 40) return;
  // A small figure's legend reaches down to where they would go: the axes say metres anyway.
  if (c.legend_step_px(legend_entries) * static_cast<int>(legend_entries) + 160 > box.height)
    return;
  const double px_per_m = f.rect.width / (f.x1 - f.x0);
  const double len_m = nice_floor(std::min(0.25 * (f.x1 - f.x0), (box.width - 20) / px_per_m));
  const int len_px = static_cast<int>(std::lround(len_m * px_per_m));
  const cv::Point a(box.x + 5, box.y + box.height - 10);
  const cv::Point b(a.x + len_px, a.y);
  cv::line(m, a, b, detail::scalar(detail::kBlack), 3);
  cv::line(m, {a.x, a.y - 6}, {a.x, a.y + 6}, detail::scalar(detail::kBlack), 2);
  cv::line(m, {b.x, b.y - 6}, {b.x, b.y + 6}, detail::scalar(detail::kBlack), 2);
  c.text("scale " + metres(len_m), {a.x, a.y - 14}, 0.5, detail::kBlack);
  const cv::Point tip(box.x + 20, a.y - 100);
  cv::arrowedLine(m, {tip.x, tip.y + 50}, tip, detail::scalar(detail::kBlack), 2, cv::LINE_AA, 0,
                  0.3);
  c.text("N", {tip.x - 7, tip.y - 8}, 0.6, detail::kBlack);
}

void draw_waypoints(Canvas& c, const Frame& f, const MapFigure& fig,
                    const std::vector<const NamedTrack*>& tracks) {
  for (const auto& w : fig.waypoints) {
    for (const NamedTrack* t : tracks) {
      if (fig.waypoint_errors_for && *fig.waypoint_errors_for != t->name) continue;
      const auto est = eval::interpolate(t->track, w.t_s);
      if (!est) continue;
      c.line(f, {w.x_m, est->x()}, {w.y_m, est->y()}, algorithm_style(t->name).colour, 2,
             LineStyle::solid);
    }
    c.dot(f, w.x_m, w.y_m, 5, detail::kBlack, false);
  }
}

bool inside(const Frame& f, double x, double y) {
  return x >= f.x0 && x <= f.x1 && y >= f.y0 && y <= f.y1;
}

// Where the segment from inside (a) to outside (b) crosses the frame's edge.
cv::Point2d edge_point(const Frame& f, cv::Point2d a, cv::Point2d b) {
  double s = 1.0;  // the largest part of a -> b that stays inside
  if (b.x > f.x1) s = std::min(s, (f.x1 - a.x) / (b.x - a.x));
  if (b.x < f.x0) s = std::min(s, (f.x0 - a.x) / (b.x - a.x));
  if (b.y > f.y1) s = std::min(s, (f.y1 - a.y) / (b.y - a.y));
  if (b.y < f.y0) s = std::min(s, (f.y0 - a.y) / (b.y - a.y));
  return a + s * (b - a);
}

// A diamond in the track's colour where a track leaves the view: a track cut at the edge is
// not mistaken for one that ends there. Returns how many it drew.
std::size_t draw_exits(Canvas& c, const Frame& f, const std::vector<const NamedTrack*>& tracks) {
  cv::Mat roi = c.mat()(f.rect);
  std::size_t drawn = 0;
  for (const NamedTrack* named : tracks) {
    const auto& t = named->track;
    for (std::size_t i = 1; i < t.size(); ++i) {
      const cv::Point2d a(t[i - 1].pose.x(), t[i - 1].pose.y()), b(t[i].pose.x(), t[i].pose.y());
      if (!inside(f, a.x, a.y) || inside(f, b.x, b.y)) continue;
      const cv::Point2d e = edge_point(f, a, b);
      const cv::Point2d p = f.px(e.x, e.y) - cv::Point2d(f.rect.tl());
      const int r = 7, x = static_cast<int>(std::lround(p.x)),
                y = static_cast<int>(std::lround(p.y));
      const std::vector<cv::Point> diamond = {{x, y - r}, {x + r, y}, {x, y + r}, {x - r, y}};
      cv::fillConvexPoly(roi, diamond, detail::scalar(algorithm_style(named->name).colour));
      cv::polylines(roi, diamond, true, detail::scalar(detail::kBlack), 1);
      ++drawn;
    }
  }
  return drawn;
}

void draw_ends(Canvas& c, const Frame& f, const MapFigure& fig,
               const std::vector<const NamedTrack*>& tracks) {
  for (const NamedTrack* named : tracks) {
    const auto& t = named->track;
    // A track that ends outside the view has its diamond at the edge instead.
    if (t.empty() || !inside(f, t.back().pose.x(), t.back().pose.y())) continue;
    const cv::Point2d p = f.px(t.back().pose.x(), t.back().pose.y());
    const cv::Point q(static_cast<int>(std::lround(p.x)), static_cast<int>(std::lround(p.y)));
    cv::rectangle(c.mat(), {q.x - 5, q.y - 5}, {q.x + 5, q.y + 5},
                  detail::scalar(algorithm_style(named->name).colour), cv::FILLED);
    cv::rectangle(c.mat(), {q.x - 5, q.y - 5}, {q.x + 5, q.y + 5}, detail::scalar(detail::kBlack),
                  1);
  }
  const core::Track* first = fig.ground_truth ? &*fig.ground_truth : nullptr;
  if (!first && !tracks.empty()) first = &tracks.front()->track;
  if (first && !first->empty())
    c.dot(f, first->front().pose.x(), first->front().pose.y(), 9, detail::kBlack, false);
}

}  // namespace

MapProjection map_projection(const MapFigure& figure, const RenderOptions& options) {
  const Frame f =
      world_frame(Canvas::plot_rect(options, true), map_bounds(figure, options), figure.map);
  MapProjection p;
  p.x0_m = f.x0;
  p.y0_m = f.y1;
  p.px0 = f.rect.x;
  p.py0 = f.rect.y;
  p.px_per_m = f.rect.width / (f.x1 - f.x0);
  return p;
}

Image render_map(const MapFigure& fig, const RenderOptions& options,
                 std::size_t* tracks_leaving_view) {
  Canvas c(options, true);
  const Frame f = world_frame(c.plot(), map_bounds(fig, options), fig.map);
  if (fig.map) draw_grid_map(c, f, *fig.map);
  c.axes(f, "x (east) [m]", "y (north) [m]", fig.map == nullptr);
  std::vector<LegendEntry> legend;
  if (fig.ground_truth) legend.push_back({"ground truth", kTruthColour, LegendEntry::kLine});
  const auto tracks = drawn(fig, options);
  for (const NamedTrack* t : tracks) {
    const SeriesStyle style = algorithm_style(t->name);
    line_of(c, f, t->track, style.colour, 2, style.line);
    legend.push_back({t->name, style.colour, LegendEntry::kLine, style.line});
  }
  // On top: where a track follows the truth, the truth shows.
  if (fig.ground_truth) line_of(c, f, *fig.ground_truth, kTruthColour, 2, LineStyle::solid);
  draw_waypoints(c, f, fig, tracks);
  draw_ends(c, f, fig, tracks);
  const std::size_t exits = draw_exits(c, f, tracks);
  if (tracks_leaving_view) *tracks_leaving_view = exits;
  if (!fig.waypoints.empty()) {
    const bool one = fig.waypoint_errors_for && !fig.waypoint_errors_for->empty();
    const bool none = fig.waypoint_errors_for && fig.waypoint_errors_for->empty();
    legend.push_back({none  ? std::string("waypoint")
                      : one ? "waypoint, " + *fig.waypoint_errors_for + "'s error"
                            : std::string("waypoint, errors"),
                      detail::kBlack, LegendEntry::kMarker});
  }
  legend.push_back({"start (circle)", detail::kBlack, LegendEntry::kMarker});
  legend.push_back({"ends (track colour)", detail::kGrey, LegendEntry::kSquare});
  if (exits > 0) legend.push_back({"leaves the view", detail::kGrey, LegendEntry::kDiamond});
  c.legend(legend);
  draw_scale_and_north(c, f, legend.size());
  c.title(fig.title);
  return c.image();
}

std::vector<ParticleSnapshot> pick_snapshots(const std::vector<ParticleSnapshot>& all,
                                             std::size_t n) {
  if (all.size() <= n || n == 0) return n == 0 ? std::vector<ParticleSnapshot>{} : all;
  std::vector<ParticleSnapshot> out;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = n == 1 ? 0 : i * (all.size() - 1) / (n - 1);
    out.push_back(all[k]);
  }
  return out;
}

Image render_particles(const ParticleFigure& fig, const RenderOptions& options) {
  Canvas c(options, true);
  Bounds b;
  b.add(fig.track);
  for (const auto& s : fig.snapshots)
    for (const auto& p : s.particles) b.add(p.x_m, p.y_m);
  const Frame f = world_frame(c.plot(), b, fig.map);
  if (fig.map) draw_grid_map(c, f, *fig.map);
  c.axes(f, "x (east) [m]", "y (north) [m]", fig.map == nullptr);
  line_of(c, f, fig.track, detail::kGrey, 1, LineStyle::solid);
  std::vector<LegendEntry> legend = {{"filtered track", detail::kGrey, LegendEntry::kLine}};
  for (std::size_t i = 0; i < fig.snapshots.size(); ++i) {
    const auto& s = fig.snapshots[i];
    for (const auto& p : s.particles) c.dot(f, p.x_m, p.y_m, 1, series_colour(i));
    std::ostringstream label;
    label << "t = " << std::fixed << std::setprecision(1) << s.t_s - fig.t0_s << " s ("
          << s.particles.size() << ")";
    legend.push_back({label.str(), series_colour(i), LegendEntry::kDot});
  }
  c.legend(legend);
  draw_scale_and_north(c, f, legend.size());
  c.title(fig.title);
  return c.image();
}

}  // namespace spinpdr::render
