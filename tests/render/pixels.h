#pragma once
// Pixel checks shared by the figure tests.
#include <algorithm>
#include <cmath>
#include <cstddef>

#include "spinpdr/core/track.h"
#include "spinpdr/render/image.h"
#include "spinpdr/render/options.h"

namespace spinpdr::render {

inline RenderOptions small() {
  RenderOptions o;
  o.width_px = 800;
  o.height_px = 600;
  return o;
}

// A 10 m square walked counter-clockwise from the origin, a pose every 0.5 m.
inline core::Track square(double offset_m = 0.0) {
  core::Track t;
  double time = 0.0;
  const auto add = [&](double x, double y) {
    t.push_back({time, {x + offset_m, y, 0.0}});
    time += 0.5;
  };
  for (int i = 0; i < 20; ++i) add(0.5 * i, 0.0);
  for (int i = 0; i < 20; ++i) add(10.0, 0.5 * i);
  for (int i = 0; i < 20; ++i) add(10.0 - 0.5 * i, 10.0);
  for (int i = 0; i <= 20; ++i) add(0.0, 10.0 - 0.5 * i);
  return t;
}

// Whether `c` is at (x, y) or one of its 8 neighbours: an anti-aliased 2 px line through a
// sub-pixel point covers at least one pixel fully within a pixel of it.
inline bool colour_near(const Image& img, double x, double y, Rgb c) {
  const int px = static_cast<int>(std::floor(x)), py = static_cast<int>(std::floor(y));
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if (img.at(px + dx, py + dy) == c) return true;
  return false;
}

// Pixels of exactly colour c left of x_end (default: the whole width).
inline std::size_t count(const Image& img, Rgb c, int x_end = 1 << 30) {
  std::size_t n = 0;
  for (int y = 0; y < img.height_px; ++y)
    for (int x = 0; x < std::min(x_end, img.width_px); ++x) n += img.at(x, y) == c;
  return n;
}

// At 800 px wide the plot ends before x = 570 and the legend column starts after it.
constexpr int kPlotEnd_px = 570;

}  // namespace spinpdr::render
