#include "canvas.h"

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "spinpdr/render/ticks.h"

namespace spinpdr::render::detail {
namespace {

constexpr int kFont = cv::FONT_HERSHEY_SIMPLEX;
constexpr int kShift = 4;  // sub-pixel bits for OpenCV's fixed-point drawing
constexpr double kScale = 1 << kShift;

// Pixel coordinates far outside the image would overflow the fixed-point ints.
cv::Point fixed(const cv::Point2d& p, const cv::Point& origin) {
  const double x = std::clamp(p.x - origin.x, -1e5, 1e5);
  const double y = std::clamp(p.y - origin.y, -1e5, 1e5);
  return {static_cast<int>(std::lround(x * kScale)), static_cast<int>(std::lround(y * kScale))};
}

// The polyline with each group of consecutive points inside one pixel column reduced to its
// first, lowest, highest and last point, in their order (the "M4" reduction of time-series
// plots): the path keeps its extent in every column, so the drawing moves by under a pixel.
// An hour's heading has about 30 samples a column, and the anti-aliased segments no one can
// see cost most of the report's time.
std::vector<cv::Point> thinned(const std::vector<cv::Point>& run) {
  const auto column = [](const cv::Point& p) { return static_cast<int>(std::floor(p.x / kScale)); };
  std::vector<cv::Point> out;
  for (std::size_t i = 0; i < run.size();) {
    std::size_t j = i, lo = i, hi = i;
    while (j + 1 < run.size() && column(run[j + 1]) == column(run[i])) {
      ++j;
      if (run[j].y < run[lo].y) lo = j;
      if (run[j].y > run[hi].y) hi = j;
    }
    for (const std::size_t k : {i, std::min(lo, hi), std::max(lo, hi), j})
      if (out.empty() || k == i || out.back() != run[k]) out.push_back(run[k]);
    i = j + 1;
  }
  return out;
}

// On and off lengths [px], alternating, starting with on.
std::vector<double> dash_pattern(LineStyle style) {
  switch (style) {
    case LineStyle::dashed:
      return {12.0, 8.0};
    case LineStyle::dotted:
      return {3.0, 5.0};
    case LineStyle::dash_dot:
      return {12.0, 5.0, 3.0, 5.0};
    case LineStyle::long_dash:
      return {24.0, 8.0};
    case LineStyle::solid:
      break;
  }
  return {};
}

// The "on" pieces of the pattern along the polyline, cut where the pattern says, not at the
// points: a track with a point every 10 px still shows 3 px dots.
std::vector<std::vector<cv::Point>> dashes(const std::vector<cv::Point>& run, LineStyle style) {
  const std::vector<double> pattern = dash_pattern(style);
  std::vector<std::vector<cv::Point>> out;
  if (pattern.empty() || run.empty()) return {run};
  std::size_t piece = 0;
  double left_px = pattern[0];
  std::vector<cv::Point> current = {run[0]};
  for (std::size_t i = 1; i < run.size(); ++i) {
    const cv::Point a = run[i - 1], b = run[i];
    const double len_px = std::hypot(b.x - a.x, b.y - a.y) / kScale;
    double done_px = 0.0;
    while (len_px - done_px > left_px) {
      done_px += left_px;
      const double u = done_px / len_px;
      const cv::Point q(a.x + static_cast<int>(std::lround(u * (b.x - a.x))),
                        a.y + static_cast<int>(std::lround(u * (b.y - a.y))));
      if (piece % 2 == 0) {
        current.push_back(q);
        out.push_back(std::move(current));
      }
      current = {q};
      piece = (piece + 1) % pattern.size();
      left_px = pattern[piece];
    }
    left_px -= len_px - done_px;
    if (piece % 2 == 0) current.push_back(b);
  }
  if (piece % 2 == 0 && current.size() >= 2) out.push_back(std::move(current));
  return out;
}

}  // namespace

cv::Scalar scalar(Rgb c) {
  return {static_cast<double>(c.r), static_cast<double>(c.g), static_cast<double>(c.b)};
}

Frame equal_aspect_frame(const cv::Rect& rect, double xlo, double xhi, double ylo, double yhi) {
  double w = std::max(xhi - xlo, 1e-9), h = std::max(yhi - ylo, 1e-9);
  const double scale = std::min(rect.width / w, rect.height / h);  // px per unit
  w = rect.width / scale;
  h = rect.height / scale;
  const double cx = 0.5 * (xlo + xhi), cy = 0.5 * (ylo + yhi);
  return {rect, cx - 0.5 * w, cx + 0.5 * w, cy - 0.5 * h, cy + 0.5 * h};
}

Frame ticked_frame(const cv::Rect& rect, Range x, Range y) {
  if (x.empty()) x = {0.0, 1.0};
  if (y.empty()) y = {0.0, 1.0};
  widen_to_ticks(x.lo, x.hi, std::max(3, rect.width / 110));
  widen_to_ticks(y.lo, y.hi, std::max(3, rect.height / 70));
  return {rect, x.lo, x.hi, y.lo, y.hi};
}

std::string tick_label(double v, double spacing) {
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(spacing) + 1e-9)));
  std::ostringstream o;
  o << std::fixed << std::setprecision(decimals) << (std::abs(v) < 1e-12 ? 0.0 : v);
  return o.str();
}

namespace {
int legend_width(const RenderOptions& options, bool legend) {
  // A quarter of the figure, but room for a legend line at a legible size in a small one.
  return legend ? std::min(260, std::max(180, options.width_px / 4)) : 0;
}
}  // namespace

cv::Rect Canvas::plot_rect(const RenderOptions& options, bool legend) {
  const int left = 90, right = 25 + legend_width(options, legend), top = 50, bottom = 60;
  return {left, top, options.width_px - left - right, options.height_px - top - bottom};
}

Canvas::Canvas(const RenderOptions& options, bool legend)
    : mat_(options.height_px, options.width_px, CV_8UC3, scalar(kWhite)),
      plot_(plot_rect(options, legend)) {
  legend_ = cv::Rect(plot_.x + plot_.width + 15, plot_.y,
                     std::max(0, legend_width(options, legend) - 5), plot_.height);
}

void Canvas::text(const std::string& s, cv::Point at, double scale, Rgb c, bool anchor_right) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(s, kFont, scale, 1, &baseline);
  if (anchor_right) at.x -= size.width;
  cv::putText(mat_, s, at, kFont, scale, scalar(c), 1, cv::LINE_AA);
}

void Canvas::title(const std::string& s) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(s, kFont, 0.7, 2, &baseline);
  cv::putText(mat_, s, {std::max(5, (mat_.cols - size.width) / 2), 32}, kFont, 0.7, scalar(kBlack),
              2, cv::LINE_AA);
}

void Canvas::vertical_text(const std::string& s, cv::Point centre_left, double scale) {
  int baseline = 0;
  const cv::Size size = cv::getTextSize(s, kFont, scale, 1, &baseline);
  cv::Mat strip(size.height + baseline + 4, size.width + 4, CV_8UC3, scalar(kWhite));
  cv::putText(strip, s, {2, size.height + 2}, kFont, scale, scalar(kBlack), 1, cv::LINE_AA);
  cv::Mat turned;
  cv::rotate(strip, turned, cv::ROTATE_90_COUNTERCLOCKWISE);
  const int x = std::max(0, centre_left.x);
  const int y = std::clamp(centre_left.y - turned.rows / 2, 0, mat_.rows - turned.rows);
  if (x + turned.cols <= mat_.cols && turned.rows <= mat_.rows)
    turned.copyTo(mat_(cv::Rect(x, y, turned.cols, turned.rows)));
}

void Canvas::axes(const Frame& f, const std::string& x_label, const std::string& y_label,
                  bool grid) {
  const auto xt = nice_ticks(f.x0, f.x1, std::max(3, f.rect.width / 110));
  const auto yt = nice_ticks(f.y0, f.y1, std::max(3, f.rect.height / 70));
  const int bottom = f.rect.y + f.rect.height, right = f.rect.x + f.rect.width;
  for (double v : xt.values) {
    const int x = static_cast<int>(std::lround(f.px(v, 0.0).x));
    if (grid) cv::line(mat_, {x, f.rect.y}, {x, bottom}, scalar(kGrid), 1);
    cv::line(mat_, {x, bottom}, {x, bottom + 6}, scalar(kBlack), 1);
    const std::string label = tick_label(v, xt.spacing);
    int baseline = 0;
    const int w = cv::getTextSize(label, kFont, 0.45, 1, &baseline).width;
    text(label, {x - w / 2, bottom + 22}, 0.45, kBlack);
  }
  for (double v : yt.values) {
    const int y = static_cast<int>(std::lround(f.px(0.0, v).y));
    if (grid) cv::line(mat_, {f.rect.x, y}, {right, y}, scalar(kGrid), 1);
    cv::line(mat_, {f.rect.x - 6, y}, {f.rect.x, y}, scalar(kBlack), 1);
    text(tick_label(v, yt.spacing), {f.rect.x - 9, y + 5}, 0.45, kBlack, true);
  }
  cv::rectangle(mat_, f.rect, scalar(kBlack), 1);
  int baseline = 0;
  const int w = cv::getTextSize(x_label, kFont, 0.55, 1, &baseline).width;
  text(x_label, {f.rect.x + (f.rect.width - w) / 2, bottom + 48}, 0.55, kBlack);
  vertical_text(y_label, {6, f.rect.y + f.rect.height / 2}, 0.55);
}

int Canvas::legend_step_px(std::size_t entries) const {
  if (entries == 0) return 24;
  return std::clamp((legend_.height - 12) / static_cast<int>(entries), 14, 24);
}

double Canvas::legend_text_scale(const std::vector<LegendEntry>& entries) const {
  // One size for every label, the largest at which the longest fits the figure (a small
  // overview's column is narrow); under 0.3 the text would not be legible, so it is cut.
  const int room = mat_.cols - (legend_.x + 48) - 4;
  double scale = 0.5;
  for (const auto& e : entries) {
    int baseline = 0;
    const int w = cv::getTextSize(e.label, kFont, 0.5, 1, &baseline).width;
    if (w > room) scale = std::min(scale, 0.5 * room / w);
  }
  return std::max(0.3, scale);
}

void Canvas::legend(const std::vector<LegendEntry>& entries) {
  if (legend_.width <= 0) return;
  const int step = legend_step_px(entries.size());
  const double scale = legend_text_scale(entries);
  int y = legend_.y + 12;
  for (const auto& e : entries) {
    const cv::Point a(legend_.x, y), b(legend_.x + 40, y);
    switch (e.kind) {
      case LegendEntry::kLine:
        // The pattern as the plot draws it, 40 px: long enough for each pattern to show whole.
        for (const auto& piece : dashes({a * (1 << kShift), b * (1 << kShift)}, e.line))
          cv::polylines(mat_, piece, false, scalar(e.colour), 3, cv::LINE_AA, kShift);
        break;
      case LegendEntry::kDot:
        cv::circle(mat_, {a.x + 15, y}, 4, scalar(e.colour), cv::FILLED, cv::LINE_AA);
        break;
      case LegendEntry::kMarker:
        cv::circle(mat_, {a.x + 15, y}, 6, scalar(e.colour), 2, cv::LINE_AA);
        break;
      case LegendEntry::kSquare:
        cv::rectangle(mat_, {a.x + 10, y - 5}, {a.x + 20, y + 5}, scalar(e.colour), cv::FILLED);
        cv::rectangle(mat_, {a.x + 10, y - 5}, {a.x + 20, y + 5}, scalar(kBlack), 1);
        break;
      case LegendEntry::kDiamond: {
        const std::vector<cv::Point> d = {
            {a.x + 15, y - 7}, {a.x + 22, y}, {a.x + 15, y + 7}, {a.x + 8, y}};
        cv::fillConvexPoly(mat_, d, scalar(e.colour));
        cv::polylines(mat_, d, true, scalar(kBlack), 1);
        break;
      }
    }
    text(e.label, {legend_.x + 48, y + 5}, scale, kBlack);
    y += step;
  }
}

void Canvas::line(const Frame& f, const std::vector<double>& x, const std::vector<double>& y, Rgb c,
                  int thickness, LineStyle style, double max_gap, double max_jump) {
  cv::Mat roi = mat_(f.rect);  // drawing into the plot's view clips to it
  const cv::Point origin = f.rect.tl();
  std::vector<std::vector<cv::Point>> runs(1);
  const std::size_t n = std::min(x.size(), y.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(x[i]) || !std::isfinite(y[i])) {
      if (!runs.back().empty()) runs.emplace_back();
      continue;
    }
    const bool gap =
        i > 0 && (std::abs(x[i] - x[i - 1]) > max_gap || std::abs(y[i] - y[i - 1]) > max_jump);
    if (gap && !runs.back().empty()) runs.emplace_back();
    runs.back().push_back(fixed(f.px(x[i], y[i]), origin));
  }
  const bool solid = style == LineStyle::solid;
  for (const auto& r : runs) {
    if (r.size() == 1 && solid)
      cv::circle(roi, r[0], thickness * 8, scalar(c), cv::FILLED, cv::LINE_AA, kShift);
    if (r.size() < 2) continue;
    const std::vector<cv::Point> thin = thinned(r);
    for (const auto& piece :
         solid ? std::vector<std::vector<cv::Point>>{thin} : dashes(thin, style))
      cv::polylines(roi, piece, false, scalar(c), thickness, cv::LINE_AA, kShift);
  }
}

void Canvas::dot(const Frame& f, double x, double y, int radius_px, Rgb c, bool filled) {
  cv::Mat roi = mat_(f.rect);
  cv::circle(roi, fixed(f.px(x, y), f.rect.tl()), radius_px * static_cast<int>(kScale), scalar(c),
             filled ? cv::FILLED : 2, cv::LINE_AA, kShift);
}

Image Canvas::image() const {
  Image out;
  out.width_px = mat_.cols;
  out.height_px = mat_.rows;
  out.rgb.assign(mat_.data, mat_.data + mat_.total() * 3);
  return out;
}

}  // namespace spinpdr::render::detail
