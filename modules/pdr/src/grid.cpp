#include "spinpdr/pdr/grid.h"

#include <algorithm>
#include <cmath>

#include "spinpdr/config/section.h"
#include "spinpdr/core/angles.h"
#include "spinpdr/pdr/angles.h"

namespace spinpdr::pdr {

void get_directions(config::Section& s, int& directions) {
  // A choice, so that the error and the key reference list the two values, not a range.
  static const config::Choices<int> kDirections = {{"4", 4}, {"8", 8}};
  s.get_choice("directions", directions, kDirections);
}

GridParams GridParams::load(const config::Ini& ini) {
  GridParams p;
  config::Section s(ini, "gridded");
  get_directions(s, p.directions);
  s.get("straight_steps", p.straight_steps, 1, 100);
  s.get("straight_deg", p.straight_deg, 0.0, 90.0);
  s.get("max_error_deg", p.max_error_deg, 0.0, 45.0);
  s.finish();
  return p;
}

double GridSnap::at(double t) const {
  if (t_s.empty()) return 0.0;
  if (t <= t_s.front()) return correction_rad.front();
  if (t >= t_s.back()) return correction_rad.back();
  const auto hi =
      static_cast<std::size_t>(std::upper_bound(t_s.begin(), t_s.end(), t) - t_s.begin());
  const std::size_t lo = hi - 1;
  const double u = (t - t_s[lo]) / (t_s[hi] - t_s[lo]);
  return correction_rad[lo] + u * (correction_rad[hi] - correction_rad[lo]);
}

std::vector<bool> straight_steps(const std::vector<StepHeading>& steps, const GridParams& p) {
  const std::size_t n = steps.size(), w = static_cast<std::size_t>(p.straight_steps);
  const double limit = p.straight_deg * core::kDegToRad;
  std::vector<bool> straight(n, false);
  // Near the ends a step has fewer neighbours on one side: it needs all it has to agree.
  for (std::size_t i = 0; i < n; ++i) {
    bool ok = n > 1;
    for (std::size_t j = i > w ? i - w : 0; ok && j < std::min(n, i + w + 1); ++j)
      ok = std::abs(core::wrap_pi(steps[j].psi_rad - steps[i].psi_rad)) < limit;
    straight[i] = ok;
  }
  return straight;
}

namespace {

// The length-weighted circular mean of n x psi over the chosen steps, divided by n; nullopt
// when no step is chosen or their votes cancel.
std::optional<double> grid_vote(const std::vector<StepHeading>& steps,
                                const std::vector<bool>& chosen, double n) {
  CircularMean vote;
  for (std::size_t i = 0; i < steps.size(); ++i)
    if (chosen[i]) vote.add(n * steps[i].psi_rad, steps[i].length_m);
  if (vote.resultant() == 0.0) return std::nullopt;
  return vote.mean_rad() / n;
}

}  // namespace

double off_grid_rad(double psi_rad, double grid_rad, int directions) {
  return std::remainder(psi_rad - grid_rad, 2.0 * M_PI / directions);
}

std::optional<double> fit_grid(const std::vector<StepHeading>& steps,
                               const std::vector<bool>& chosen, const GridParams& p) {
  const double limit = p.max_error_deg * core::kDegToRad;
  auto grid = grid_vote(steps, chosen, p.directions);
  if (!grid) return grid;
  // Stretches off the grid vote too, and pull it: the vote is taken again over the steps
  // near the grid only, until it settles (a few passes; 10 at most).
  for (int pass = 0; pass < 10; ++pass) {
    std::vector<bool> near(steps.size());
    for (std::size_t i = 0; i < steps.size(); ++i)
      near[i] = chosen[i] && std::abs(off_grid_rad(steps[i].psi_rad, *grid, p.directions)) <= limit;
    const auto again = grid_vote(steps, near, p.directions);
    if (!again) break;
    const bool settled = std::abs(core::wrap_pi(*again - *grid)) < 1e-9;
    grid = again;
    if (settled) break;
  }
  return grid;
}

GridSnap snap_to_grid(const std::vector<StepHeading>& steps, const GridParams& p) {
  GridSnap snap;
  const auto straight = straight_steps(steps, p);
  for (const bool s : straight) snap.straight_steps += s;
  const double limit = p.max_error_deg * core::kDegToRad;
  snap.grid_rad = fit_grid(steps, straight, p);
  if (!snap.grid_rad) return snap;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    if (!straight[i]) continue;
    const double off = off_grid_rad(steps[i].psi_rad, *snap.grid_rad, p.directions);
    if (std::abs(off) > limit) continue;
    // Two steps at one time (rounding) would make a zero-length interval: keep the first.
    if (!snap.t_s.empty() && steps[i].t_s <= snap.t_s.back()) continue;
    snap.t_s.push_back(steps[i].t_s);
    snap.correction_rad.push_back(-off);
  }
  return snap;
}

}  // namespace spinpdr::pdr
