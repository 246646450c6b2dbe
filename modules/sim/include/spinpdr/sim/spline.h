#pragma once
#include <array>
#include <vector>

#include "spinpdr/sim/jet.h"

namespace spinpdr::sim {

/// A knot of a quintic Hermite spline: position, value and the first two derivatives there.
struct SplineKnot {
  double x = 0.0;
  double y = 0.0;
  double dy = 0.0;   ///< dy/dx
  double ddy = 0.0;  ///< d2y/dx2
};

/// Piecewise quintic Hermite interpolation: it matches value, slope and curvature at every
/// knot, so the curve is twice continuously differentiable (C2). The simulator's step timing,
/// distance along the path and per-step amplitudes are such curves, which keeps the
/// acceleration continuous where one step hands over to the next.
class QuinticSpline {
 public:
  QuinticSpline() = default;
  /// Knots in strictly increasing x; at least two. Throws std::invalid_argument otherwise.
  explicit QuinticSpline(const std::vector<SplineKnot>& knots);

  /// Value and x-derivatives at x; outside the knots the end value with zero derivatives.
  ScalarJet at(double x) const;
  double x_min() const { return x_.front(); }
  double x_max() const { return x_.back(); }

 private:
  std::vector<double> x_;
  std::vector<std::array<double, 6>> coef_;  // per interval, in u = (x - x_k) / h_k
};

/// A C2 "staircase": value v_k around x = centre_k, blended with a smootherstep half-way
/// between neighbouring centres (zero slope and curvature at every centre).
QuinticSpline staircase(const std::vector<double>& centres, const std::vector<double>& values);

}  // namespace spinpdr::sim
