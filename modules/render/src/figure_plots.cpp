// Figures against time and the spin's field plane.
#include <Eigen/Eigenvalues>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

#include "canvas.h"
#include "spinpdr/core/angles.h"
#include "spinpdr/render/figures.h"
#include "spinpdr/render/ticks.h"

namespace spinpdr::render {
namespace {

using detail::Canvas;
using detail::Frame;
using detail::LegendEntry;
using detail::Range;
using detail::ticked_frame;

}  // namespace

Image render_step_signal(const StepSignalFigure& fig, const RenderOptions& options) {
  Canvas c(options, true);
  std::vector<double> t, a, th;
  Range x, y;
  const bool have_threshold = fig.threshold_mps2.size() == fig.t_s.size();
  for (std::size_t i = 0; i < std::min(fig.t_s.size(), fig.acc_lp_mps2.size()); ++i) {
    if (fig.t_s[i] < fig.from_s || fig.t_s[i] > fig.to_s) continue;
    t.push_back(fig.t_s[i] - fig.t0_s);
    a.push_back(fig.acc_lp_mps2[i]);
    x.add(t.back());
    y.add(a.back());
    if (have_threshold) {
      th.push_back(fig.threshold_mps2[i]);
      y.add(th.back());
    }
  }
  const Frame f = ticked_frame(c.plot(), x, y);
  c.axes(f, "time [s]", "low-passed |a| [m/s^2]", true);
  const Rgb signal = okabe_ito()[1], peaks = okabe_ito()[0];
  c.line(f, t, a, signal, 2, LineStyle::solid, 1.0);
  std::vector<LegendEntry> legend = {{"low-passed |a|", signal, LegendEntry::kLine}};
  if (have_threshold) {
    c.line(f, t, th, detail::kBlack, 1, LineStyle::dashed, 1.0);
    legend.push_back({"threshold", detail::kBlack, LegendEntry::kLine, LineStyle::dashed});
  }
  std::size_t shown = 0;
  for (std::size_t i = 0; i < std::min(fig.peak_t_s.size(), fig.peak_mps2.size()); ++i)
    if (fig.peak_t_s[i] >= fig.from_s && fig.peak_t_s[i] <= fig.to_s) {
      c.dot(f, fig.peak_t_s[i] - fig.t0_s, fig.peak_mps2[i], 5, peaks);
      ++shown;
    }
  legend.push_back({"detected steps (" + std::to_string(shown) + ")", peaks, LegendEntry::kDot});
  c.legend(legend);
  c.title(fig.title);
  return c.image();
}

Image render_spin_field(const SpinFieldFigure& fig, const RenderOptions& options) {
  Canvas c(options, true);
  std::vector<Eigen::Vector2d> calibrated, ellipse, circle;
  if (fig.fitted) {
    for (const auto& h : fig.raw_uT) calibrated.push_back(fig.soft_iron * (h - fig.centre_uT));
    // (X - X0)^T A (X - X0) = 1 is X0 + V diag(1/sqrt(l)) (cos t, sin t) for A = V diag(l) V^T.
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(fig.A_per_uT2);
    const Eigen::Matrix2d half =
        eig.eigenvectors() *
        eig.eigenvalues().cwiseMax(1e-12).cwiseSqrt().cwiseInverse().asDiagonal();
    for (int k = 0; k <= 360; ++k) {
      const double a = k * core::kDegToRad;
      const Eigen::Vector2d u(std::cos(a), std::sin(a));
      ellipse.push_back(fig.centre_uT + half * u);
      circle.push_back(fig.radius_uT * u);
    }
  }
  double xlo = 1e300, xhi = -1e300, ylo = 1e300, yhi = -1e300;
  const std::vector<const std::vector<Eigen::Vector2d>*> sets = {&fig.raw_uT, &calibrated, &ellipse,
                                                                 &circle};
  for (const auto* set : sets)
    for (const auto& p : *set) {
      if (!p.allFinite()) continue;
      xlo = std::min(xlo, p.x());
      xhi = std::max(xhi, p.x());
      ylo = std::min(ylo, p.y());
      yhi = std::max(yhi, p.y());
    }
  if (xlo > xhi) xlo = ylo = -1.0, xhi = yhi = 1.0;
  const double margin = 0.05 * std::max(xhi - xlo, yhi - ylo) + 1e-6;
  const Frame f =
      detail::equal_aspect_frame(c.plot(), xlo - margin, xhi + margin, ylo - margin, yhi + margin);
  c.axes(f, "forward field [uT]", "left field [uT]", true);
  const Rgb raw = okabe_ito()[3], fit = okabe_ito()[0], cal = okabe_ito()[5], ring = okabe_ito()[1];
  for (const auto& p : fig.raw_uT) c.dot(f, p.x(), p.y(), 2, raw);
  std::vector<LegendEntry> legend = {{"raw (before)", raw, LegendEntry::kDot}};
  if (fig.fitted) {
    for (const auto& p : calibrated) c.dot(f, p.x(), p.y(), 2, cal);
    const auto draw = [&](const std::vector<Eigen::Vector2d>& pts, Rgb colour) {
      std::vector<double> x, y;
      for (const auto& p : pts) x.push_back(p.x()), y.push_back(p.y());
      c.line(f, x, y, colour, 2, LineStyle::solid);
    };
    draw(ellipse, fit);
    draw(circle, ring);
    c.dot(f, fig.centre_uT.x(), fig.centre_uT.y(), 4, fit);
    legend.push_back({"fitted ellipse", fit, LegendEntry::kLine});
    legend.push_back({"calibrated (after)", cal, LegendEntry::kDot});
    legend.push_back({"calibrated circle", ring, LegendEntry::kLine});
  }
  c.legend(legend);
  c.title(fig.title);
  return c.image();
}

}  // namespace spinpdr::render
