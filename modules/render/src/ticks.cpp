#include "spinpdr/render/ticks.h"

#include <algorithm>
#include <cmath>

namespace spinpdr::render {

double nice_number(double x, bool round) {
  const double exponent = std::floor(std::log10(x));
  const double fraction = x / std::pow(10.0, exponent);
  double nice = 10.0;
  if (round) {
    nice = fraction < 1.5 ? 1.0 : fraction < 3.0 ? 2.0 : fraction < 7.0 ? 5.0 : 10.0;
  } else {
    nice = fraction <= 1.0 ? 1.0 : fraction <= 2.0 ? 2.0 : fraction <= 5.0 ? 5.0 : 10.0;
  }
  return nice * std::pow(10.0, exponent);
}

Ticks nice_ticks(double lo, double hi, int max_ticks) {
  if (hi < lo) std::swap(lo, hi);
  if (!(hi > lo)) {
    lo -= 1.0;
    hi += 1.0;
  }
  Ticks t;
  const double range = nice_number(hi - lo, false);
  t.spacing = nice_number(range / std::max(1, max_ticks - 1), true);
  // A tolerance of a millionth of a spacing keeps ticks that sit on the range's ends in spite
  // of rounding in lo / spacing.
  const double eps = 1e-6 * t.spacing;
  const double first = std::ceil((lo - eps) / t.spacing);
  for (int i = 0;; ++i) {
    const double v = (first + i) * t.spacing;  // by index: no drift from repeated additions
    if (v > hi + eps) break;
    t.values.push_back(std::abs(v) < eps ? 0.0 : v);
  }
  return t;
}

void widen_to_ticks(double& lo, double& hi, int max_ticks) {
  const Ticks t = nice_ticks(lo, hi, max_ticks);
  lo = std::floor(lo / t.spacing + 1e-9) * t.spacing;
  hi = std::ceil(hi / t.spacing - 1e-9) * t.spacing;
  if (!(hi > lo)) hi = lo + t.spacing;
}

}  // namespace spinpdr::render
