// KLD-sampling (Fox 2003): the count the bound asks for the bins the live cloud fills.
#include <algorithm>
#include <cmath>

#include "spinpdr/core/angles.h"
#include "spinpdr/mapmatch/particle_filter.h"

namespace spinpdr::mapmatch {
namespace {

// Headings of particles lie within a turn or two of (-pi, pi]: a loop beats fmod.
double wrap_near(double a) {
  while (a > M_PI) a -= 2.0 * M_PI;
  while (a <= -M_PI) a += 2.0 * M_PI;
  return a;
}

// Fox's bound: draws for k filled bins so that the histogram's KL divergence stays within
// err with probability given by z (the Wilson-Hilferty form of the chi-square quantile).
double kld_bound(std::size_t k, double err, double z) {
  if (k < 2) return 0.0;
  const double a = 2.0 / (9.0 * static_cast<double>(k - 1));
  const double c = 1.0 - a + std::sqrt(a) * z;
  return static_cast<double>(k - 1) / (2.0 * err) * c * c * c;
}

// The fewest bins whose bound reaches `count`.
std::size_t kld_bins_for(int count, double err, double z) {
  std::size_t k = 2;
  while (kld_bound(k, err, z) < count) k *= 2;
  std::size_t lo = k / 2, hi = k;  // bound(lo) < count <= bound(hi)
  while (hi - lo > 1) {
    const std::size_t mid = (lo + hi) / 2;
    (kld_bound(mid, err, z) < count ? lo : hi) = mid;
  }
  return hi;
}

}  // namespace

std::size_t ParticleFilter::kld_count() {
  auto& s = state_;
  const std::size_t n = s.x.size();
  const double inv_xy = 1.0 / params_.kld_bin_m;
  const double inv_phi = 1.0 / (params_.kld_bin_deg * core::kDegToRad);
  const std::size_t mask = s.kld_bins.size() - 1;
  auto& used = s.kld_used;  // slots to clear afterwards
  // The bins the live particles fill. Fox draws from the cloud until the bound for the bins
  // drawn so far is met; counting the bins of the whole cloud instead reaches the same fixed
  // point (a cloud that covers more bins than it has particles grows, one that covers few
  // shrinks to their bound) in one pass in memory order, a binary search per draw cheaper.
  // Past this many bins the bound is above max_particles: no need to count further.
  const std::size_t enough = kld_bins_for(params_.max_particles, params_.kld_err, params_.kld_z);
  // Truncation after an offset is floor() for anything within 1e5 bins of the origin.
  constexpr double kOffset = 1e5;
  for (std::size_t i = 0; i < n && used.size() < enough; ++i) {
    if (!(s.w[i] > 0.0)) continue;
    const auto bx = static_cast<std::int64_t>(s.x[i] * inv_xy + kOffset);
    const auto by = static_cast<std::int64_t>(s.y[i] * inv_xy + kOffset);
    const auto bp = static_cast<std::int64_t>(wrap_near(s.phi[i]) * inv_phi + kOffset);
    const std::uint64_t key =
        (std::uint64_t(1) << 63) | (static_cast<std::uint64_t>(bx & 0x1fffff) << 33) |
        (static_cast<std::uint64_t>(by & 0x1fffff) << 12) | static_cast<std::uint64_t>(bp & 0xfff);
    std::size_t slot = ((key * 0x9e3779b97f4a7c15ull) >> 20) & mask;
    while (s.kld_bins[slot] != 0 && s.kld_bins[slot] != key) slot = (slot + 1) & mask;
    if (s.kld_bins[slot] == 0) {
      s.kld_bins[slot] = key;
      used.push_back(static_cast<std::uint32_t>(slot));
    }
  }
  const std::size_t k = used.size();
  for (const auto slot : used) s.kld_bins[slot] = 0;
  used.clear();
  const double bound = std::ceil(kld_bound(k, params_.kld_err, params_.kld_z));
  return static_cast<std::size_t>(std::clamp(bound, static_cast<double>(params_.min_particles),
                                             static_cast<double>(params_.max_particles)));
}

}  // namespace spinpdr::mapmatch
