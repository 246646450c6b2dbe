#pragma once
#include <vector>

namespace spinpdr::render {

/// A "nice" number near `x` > 0 (Heckbert, Graphics Gems 1990): 1, 2, 5 or 10 times a power
/// of ten, rounded to the nearest when `round`, else the smallest not below x.
double nice_number(double x, bool round);

/// Axis ticks over [lo, hi]: the tick spacing and the ticks inside the range (at most about
/// `max_ticks` + 1 of them). `lo` == `hi` widens the range by one unit either side.
struct Ticks {
  double spacing = 1.0;
  std::vector<double> values;
};
Ticks nice_ticks(double lo, double hi, int max_ticks = 8);

/// The range widened outwards to whole tick spacings.
void widen_to_ticks(double& lo, double& hi, int max_ticks = 8);

}  // namespace spinpdr::render
