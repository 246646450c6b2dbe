#pragma once
// The shared plotting helper of the figures (private to the render module): a white canvas
// with a title, one plot rectangle, axes with nice-number ticks, and a legend column.
#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "spinpdr/render/image.h"
#include "spinpdr/render/options.h"
#include "spinpdr/render/palette.h"

namespace spinpdr::render::detail {

cv::Scalar scalar(Rgb c);
inline const Rgb kBlack{0, 0, 0};
inline const Rgb kWhite{255, 255, 255};
inline const Rgb kGrid{225, 225, 225};
inline const Rgb kGrey{150, 150, 150};

/// Data coordinates of the plot rectangle's corners.
struct Frame {
  cv::Rect rect;  ///< pixels
  double x0 = 0.0, x1 = 1.0, y0 = 0.0, y1 = 1.0;
  cv::Point2d px(double x, double y) const {
    return {rect.x + (x - x0) / (x1 - x0) * rect.width,
            rect.y + (y1 - y) / (y1 - y0) * rect.height};
  }
};
/// The range [lo, hi] on both axes, widened so that one unit has the same length in x and y
/// and the frame fills `rect`.
Frame equal_aspect_frame(const cv::Rect& rect, double xlo, double xhi, double ylo, double yhi);

/// A data range grown one value at a time; non-finite values are skipped.
struct Range {
  double lo = 1e300, hi = -1e300;
  void add(double v) {
    if (!std::isfinite(v)) return;
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  bool empty() const { return lo > hi; }
};
/// The ranges widened outwards to whole nice-number ticks ([0, 1] where empty).
Frame ticked_frame(const cv::Rect& rect, Range x, Range y);

struct LegendEntry {
  std::string label;
  Rgb colour;
  enum Kind { kLine, kDot, kMarker, kSquare, kDiamond } kind = kLine;
  LineStyle line = LineStyle::solid;  ///< kLine's pattern
};

class Canvas {
 public:
  /// legend: reserve a column on the right for a legend.
  Canvas(const RenderOptions& options, bool legend);
  /// Where the plot goes at this size, with or without the legend column.
  static cv::Rect plot_rect(const RenderOptions& options, bool legend);
  cv::Mat& mat() { return mat_; }
  const cv::Rect& plot() const { return plot_; }
  const cv::Rect& legend_rect() const { return legend_; }
  void title(const std::string& text);
  /// Frame, ticks with labels, axis labels; grid lines across the plot when `grid`.
  void axes(const Frame& f, const std::string& x_label, const std::string& y_label, bool grid);
  void legend(const std::vector<LegendEntry>& entries);
  /// The legend's line spacing for `entries` lines: 24 px, closer (down to 14 px, the text's
  /// height) when that many would run past the bottom of a small figure.
  int legend_step_px(std::size_t entries) const;
  /// The labels' text scale: 0.5, smaller (down to 0.3) when the longest would pass the
  /// figure's right edge.
  double legend_text_scale(const std::vector<LegendEntry>& entries) const;
  /// A line through the points, clipped to the plot; a gap where consecutive x differ by more
  /// than max_gap or |dy| exceeds max_jump (in data units), and at non-finite points.
  void line(const Frame& f, const std::vector<double>& x, const std::vector<double>& y, Rgb c,
            int thickness, LineStyle style, double max_gap = 1e300, double max_jump = 1e300);
  void dot(const Frame& f, double x, double y, int radius_px, Rgb c, bool filled = true);
  /// Text with its left end at a pixel; anchor_right puts its right end there instead.
  void text(const std::string& s, cv::Point at, double scale, Rgb c, bool anchor_right = false);
  Image image() const;

 private:
  void vertical_text(const std::string& s, cv::Point centre_left, double scale);
  cv::Mat mat_;  ///< RGB
  cv::Rect plot_;
  cv::Rect legend_;
};

/// Tick label text for value v at tick spacing `spacing`: as many decimals as the spacing
/// needs.
std::string tick_label(double v, double spacing);

}  // namespace spinpdr::render::detail
