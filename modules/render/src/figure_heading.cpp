// The heading figure.
#include <cmath>

#include "canvas.h"
#include "spinpdr/core/angles.h"
#include "spinpdr/render/figures.h"

namespace spinpdr::render {
namespace {

using detail::Canvas;
using detail::Frame;
using detail::LegendEntry;
using detail::Range;
using detail::ticked_frame;

// Wrapped to (-180, 180].
double wrapped_deg(double rad) {
  double d = std::fmod(rad * core::kRadToDeg, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d <= -180.0) d += 360.0;
  return d;
}

}  // namespace

Image render_heading(const HeadingFigure& fig, const RenderOptions& options) {
  Canvas c(options, true);
  Range x;
  for (const auto& s : fig.headings_rad)
    for (double t : s.t_s) x.add(t - fig.t0_s);
  Frame f = ticked_frame(c.plot(), x, {-180.0, 180.0});
  c.axes(f, "time [s]", "heading from east, CCW [deg]", true);
  std::vector<LegendEntry> legend;
  std::vector<std::string> names;
  for (const auto& s : fig.headings_rad) names.push_back(s.name);
  for (const std::size_t i : drawing_order(names)) {
    const auto& s = fig.headings_rad[i];
    if (!options.draws(s.name)) continue;
    std::vector<double> t(s.t_s.size()), deg(s.values.size());
    for (std::size_t k = 0; k < t.size(); ++k) t[k] = s.t_s[k] - fig.t0_s;
    for (std::size_t k = 0; k < deg.size(); ++k) deg[k] = wrapped_deg(s.values[k]);
    // Broken where it wraps (a jump of more than half a turn) and across gaps over a second.
    const SeriesStyle style = algorithm_style(s.name);
    c.line(f, t, deg, style.colour, 2, style.line, 1.0, 180.0);
    legend.push_back({s.name, style.colour, LegendEntry::kLine, style.line});
  }
  c.legend(legend);
  c.title(fig.title);
  return c.image();
}

}  // namespace spinpdr::render
