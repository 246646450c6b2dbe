// The heading figure and the heading-error figure.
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

// Continuous degrees: from one sample to the next the short way round, across gaps and
// non-finite samples too (which stay NaN).
std::vector<double> unwrapped_deg(const std::vector<double>& rad) {
  std::vector<double> out(rad.size(), NAN);
  double last_rad = NAN;
  for (std::size_t k = 0; k < rad.size(); ++k) {
    if (!std::isfinite(rad[k])) continue;
    last_rad = std::isfinite(last_rad) ? last_rad + core::wrap_pi(rad[k] - last_rad)
                                       : core::wrap_pi(rad[k]);
    out[k] = last_rad * core::kRadToDeg;
  }
  return out;
}

// The value of (t, v) at time t_s, linearly between samples, the end value outside; NaN
// when v has no finite value.
double value_at(const std::vector<double>& t, const std::vector<double>& v, double t_s) {
  std::size_t first = 0, last = v.size();
  while (first < v.size() && !std::isfinite(v[first])) ++first;
  while (last > first && !std::isfinite(v[last - 1])) --last;
  if (first == last) return NAN;
  if (t_s <= t[first]) return v[first];
  if (t_s >= t[last - 1]) return v[last - 1];
  std::size_t i = first;
  while (i + 1 < last && t[i + 1] <= t_s) ++i;
  const double span = t[i + 1] - t[i];
  return span > 0.0 ? v[i] + (t_s - t[i]) / span * (v[i + 1] - v[i]) : v[i];
}

// Shifts `deg` by whole turns so that its first finite value is within half a turn of the
// reference at that time.
void start_near(std::vector<double>& deg, const std::vector<double>& t,
                const std::vector<double>& ref_t, const std::vector<double>& ref_deg) {
  std::size_t k = 0;
  while (k < deg.size() && !std::isfinite(deg[k])) ++k;
  if (k == deg.size()) return;
  const double ref = value_at(ref_t, ref_deg, t[k]);
  if (!std::isfinite(ref)) return;
  const double shift = 360.0 * std::round((ref - deg[k]) / 360.0);
  for (double& d : deg) d += shift;
}

struct Drawn {
  std::string label;
  SeriesStyle style;
  std::vector<double> t, deg;
  int thickness_px = 2;
  double max_gap_s = 1.0;  ///< broken across gaps longer than this
};

bool is_truth(const SeriesStyle& s) {
  return s.colour == kTruthColour && s.line == LineStyle::solid;
}

std::vector<double> since(const std::vector<double>& t_s, double t0_s) {
  std::vector<double> t(t_s.size());
  for (std::size_t k = 0; k < t.size(); ++k) t[k] = t_s[k] - t0_s;
  return t;
}

// The series the options draw, in drawing order.
std::vector<const Series*> drawn_series(const std::vector<Series>& all,
                                        const RenderOptions& options) {
  std::vector<std::string> names;
  for (const auto& s : all) names.push_back(s.name);
  std::vector<const Series*> out;
  for (const std::size_t i : drawing_order(names))
    if (options.draws(all[i].name)) out.push_back(&all[i]);
  return out;
}

// Draws the series (ground truth last, on top) with a legend (ground truth first).
void draw_all(Canvas& c, const std::vector<Drawn>& lines, const std::string& y_label,
              double max_jump_deg) {
  Range x, y;
  for (const auto& d : lines) {
    for (double t : d.t) x.add(t);
    for (double v : d.deg) y.add(v);
  }
  // A little room above and below, so that a line at the range's end is not on the frame.
  const double margin = y.empty() ? 0.0 : 0.02 * (y.hi - y.lo);
  y.lo -= margin;
  y.hi += margin;
  const Frame f = ticked_frame(c.plot(), x, y);
  c.axes(f, "time [s]", y_label, true);
  std::vector<LegendEntry> legend;
  for (const auto& d : lines)
    if (is_truth(d.style)) legend.push_back({d.label, d.style.colour, LegendEntry::kLine});
  for (const auto& d : lines) {
    // Broken where wrapped values wrap.
    c.line(f, d.t, d.deg, d.style.colour, d.thickness_px, d.style.line, d.max_gap_s, max_jump_deg);
    if (!is_truth(d.style))
      legend.push_back({d.label, d.style.colour, LegendEntry::kLine, d.style.line});
  }
  c.legend(legend);
}

}  // namespace

Image render_heading(const HeadingFigure& fig, const RenderOptions& options) {
  std::vector<Drawn> lines;
  for (const Series* s : drawn_series(fig.headings_rad, options))
    lines.push_back(
        {s->name, algorithm_style(s->name), since(s->t_s, fig.t0_s), unwrapped_deg(s->values)});
  if (fig.truth_rad)
    lines.push_back({"ground truth",
                     {kTruthColour, LineStyle::solid},
                     since(fig.truth_rad->t_s, fig.t0_s),
                     unwrapped_deg(fig.truth_rad->values)});
  // The reference, which starts in (-180, 180]: the truth, else the named series, else the
  // first drawn.
  std::size_t ref = fig.truth_rad ? lines.size() - 1 : 0;
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (!fig.truth_rad && lines[i].label == fig.reference) ref = i;
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (i != ref) start_near(lines[i].deg, lines[i].t, lines[ref].t, lines[ref].deg);
  Canvas c(options, true);
  draw_all(c, lines, "heading from east, CCW, unwrapped [deg]", 1e300);
  c.title(fig.title);
  return c.image();
}

Series heading_error(const Series& heading, const Series& reference, double max_gap_s) {
  Series out{heading.name, heading.t_s, std::vector<double>(heading.t_s.size(), NAN)};
  const auto& rt = reference.t_s;
  const auto& rv = reference.values;
  const std::size_t n = std::min(rt.size(), rv.size());
  std::size_t i = 0;  // both in time order: a cursor
  for (std::size_t k = 0; k < std::min(heading.t_s.size(), heading.values.size()); ++k) {
    const double t = heading.t_s[k];
    while (i + 1 < n && rt[i + 1] <= t) ++i;
    if (n == 0 || t < rt[0] || t > rt[n - 1]) continue;
    const std::size_t j = std::min(i + 1, n - 1);
    if (rt[j] - rt[i] > max_gap_s) continue;
    const double f = rt[j] > rt[i] ? (t - rt[i]) / (rt[j] - rt[i]) : 0.0;
    const double ref = rv[i] + f * core::wrap_pi(rv[j] - rv[i]);
    if (std::isfinite(ref) && std::isfinite(heading.values[k]))
      out.values[k] = core::wrap_pi(heading.values[k] - ref);
  }
  return out;
}

Image render_heading_error(const HeadingErrorFigure& fig, const RenderOptions& options) {
  // Zero, the reference itself: a thin black line under the errors, across their time span.
  Range x;
  for (const auto& s : fig.headings_rad)
    for (double t : s.t_s) x.add(t - fig.t0_s);
  std::vector<Drawn> lines;
  if (!x.empty())
    lines.push_back({"0: " + fig.reference_label,
                     {kTruthColour, LineStyle::solid},
                     {x.lo, x.hi},
                     {0.0, 0.0},
                     1,
                     1e300});
  for (const Series* s : drawn_series(fig.headings_rad, options)) {
    if (s->name == fig.reference_rad.name) continue;  // zero throughout
    const Series e = heading_error(*s, fig.reference_rad);
    std::vector<double> deg(e.values.size());
    for (std::size_t k = 0; k < deg.size(); ++k) deg[k] = e.values[k] * core::kRadToDeg;
    lines.push_back({s->name, algorithm_style(s->name), since(e.t_s, fig.t0_s), std::move(deg)});
  }
  Canvas c(options, true);
  draw_all(c, lines, "heading minus " + fig.reference_label + "'s [deg]", 180.0);
  c.title(fig.title);
  return c.image();
}

}  // namespace spinpdr::render
