#include "spinpdr/sim/spline.h"

#include <algorithm>
#include <stdexcept>

namespace spinpdr::sim {

QuinticSpline::QuinticSpline(const std::vector<SplineKnot>& knots) {
  if (knots.size() < 2) throw std::invalid_argument("QuinticSpline needs at least two knots");
  for (std::size_t k = 0; k + 1 < knots.size(); ++k) {
    const auto& a = knots[k];
    const auto& b = knots[k + 1];
    const double h = b.x - a.x;
    if (!(h > 0.0)) throw std::invalid_argument("QuinticSpline knots must increase in x");
    std::array<double, 6> c{};
    c[0] = a.y;
    c[1] = h * a.dy;
    c[2] = 0.5 * h * h * a.ddy;
    // The three remaining coefficients meet value, slope and curvature at u = 1.
    const double P = b.y - c[0] - c[1] - c[2];
    const double Q = h * b.dy - c[1] - 2.0 * c[2];
    const double R = h * h * b.ddy - 2.0 * c[2];
    c[3] = 10.0 * P - 4.0 * Q + 0.5 * R;
    c[4] = -15.0 * P + 7.0 * Q - R;
    c[5] = 6.0 * P - 3.0 * Q + 0.5 * R;
    x_.push_back(a.x);
    coef_.push_back(c);
  }
  x_.push_back(knots.back().x);
}

ScalarJet QuinticSpline::at(double x) const {
  if (x_.empty()) return {0.0, 0.0, 0.0};
  if (x <= x_.front()) return {coef_.front()[0], 0.0, 0.0};
  if (x >= x_.back()) {
    const auto& c = coef_.back();
    return {c[0] + c[1] + c[2] + c[3] + c[4] + c[5], 0.0, 0.0};
  }
  const auto it = std::upper_bound(x_.begin(), x_.end(), x);
  const auto k = static_cast<std::size_t>(it - x_.begin()) - 1;
  const double h = x_[k + 1] - x_[k];
  const double u = (x - x_[k]) / h;
  const auto& c = coef_[k];
  const double f = c[0] + u * (c[1] + u * (c[2] + u * (c[3] + u * (c[4] + u * c[5]))));
  const double df = c[1] + u * (2.0 * c[2] + u * (3.0 * c[3] + u * (4.0 * c[4] + u * 5.0 * c[5])));
  const double ddf = 2.0 * c[2] + u * (6.0 * c[3] + u * (12.0 * c[4] + u * 20.0 * c[5]));
  return {f, df / h, ddf / (h * h)};
}

QuinticSpline staircase(const std::vector<double>& centres, const std::vector<double>& values) {
  if (centres.size() != values.size())
    throw std::invalid_argument("staircase: centres and values differ in number");
  std::vector<SplineKnot> knots;
  for (std::size_t k = 0; k < centres.size(); ++k) knots.push_back({centres[k], values[k], 0, 0});
  if (knots.size() == 1) knots.push_back({centres[0] + 1.0, values[0], 0, 0});
  return QuinticSpline(knots);
}

}  // namespace spinpdr::sim
