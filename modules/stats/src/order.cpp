#include "spinpdr/stats/order.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace spinpdr::stats {

std::optional<double> quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nullopt;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

std::optional<double> median(std::vector<double> v) {
  return quantile(std::move(v), 0.5);
}

}  // namespace spinpdr::stats
