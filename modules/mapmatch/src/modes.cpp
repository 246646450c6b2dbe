#include "spinpdr/mapmatch/modes.h"

#include <algorithm>
#include <cmath>

#include "spinpdr/mapmatch/pdr_errors.h"

namespace spinpdr::mapmatch {

ModeFinder::ModeFinder(const OccupancyBitmap& map, const FilterParams& params)
    : x0_m_(map.x_min_m),
      y0_m_(map.y_min_m),
      width_(std::max(1, static_cast<int>(std::ceil(map.width * map.resolution_m / kCell_m)))),
      height_(std::max(1, static_cast<int>(std::ceil(map.height * map.resolution_m / kCell_m)))),
      params_(params),
      weight_(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_), 0.0),
      label_(weight_.size(), -1) {}

std::size_t ModeFinder::cell_of(double x_m, double y_m) const {
  // Particles live in free cells; a stray one outside the map counts in the border cell.
  const int cx = std::clamp(static_cast<int>(std::floor((x_m - x0_m_) / kCell_m)), 0, width_ - 1);
  const int cy = std::clamp(static_cast<int>(std::floor((y_m - y0_m_) / kCell_m)), 0, height_ - 1);
  return static_cast<std::size_t>(cy) * static_cast<std::size_t>(width_) +
         static_cast<std::size_t>(cx);
}

std::vector<double> ModeFinder::label_components() {
  std::vector<double> weights;
  for (const auto start : filled_) {
    if (label_[start] >= 0) continue;
    const auto id = static_cast<std::int32_t>(weights.size());
    double w = 0.0;
    queue_.assign(1, start);
    label_[start] = id;
    while (!queue_.empty()) {
      const std::uint32_t c = queue_.back();
      queue_.pop_back();
      w += weight_[c];
      const int cx = static_cast<int>(c % static_cast<std::uint32_t>(width_));
      const int cy = static_cast<int>(c / static_cast<std::uint32_t>(width_));
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const int nx = cx + dx, ny = cy + dy;
          if (nx < 0 || ny < 0 || nx >= width_ || ny >= height_) continue;
          const auto n = static_cast<std::uint32_t>(ny * width_ + nx);
          if (weight_[n] > 0.0 && label_[n] < 0) {
            label_[n] = id;
            queue_.push_back(n);
          }
        }
    }
    weights.push_back(w);
  }
  return weights;
}

namespace {

// The two heaviest components' labels (-1: none).
std::pair<std::int32_t, std::int32_t> heaviest_two(const std::vector<double>& weights) {
  std::int32_t first = -1, second = -1;
  for (std::size_t m = 0; m < weights.size(); ++m) {
    const auto id = static_cast<std::int32_t>(m);
    if (first < 0 || weights[m] > weights[static_cast<std::size_t>(first)]) {
      second = first;
      first = id;
    } else if (second < 0 || weights[m] > weights[static_cast<std::size_t>(second)]) {
      second = id;
    }
  }
  return {first, second};
}

}  // namespace

void ModeFinder::summarise(const CloudView& c, std::int32_t first, std::int32_t second,
                           Mode (&top)[2]) const {
  const auto which = [&](std::size_t i) -> Mode* {
    if (!(c.w[i] > 0.0)) return nullptr;
    const std::int32_t l = label_[cells_[i]];
    return l == first ? &top[0] : l == second ? &top[1] : nullptr;
  };
  for (std::size_t i = 0; i < c.n; ++i)
    if (Mode* m = which(i)) {
      m->weight += c.w[i];
      m->x_m += c.w[i] * c.x_m[i];
      m->y_m += c.w[i] * c.y_m[i];
    }
  for (auto& m : top)
    if (m.weight > 0.0) {
      m.x_m /= m.weight;
      m.y_m /= m.weight;
    }
  for (std::size_t i = 0; i < c.n; ++i)
    if (Mode* m = which(i)) {
      const double dx = c.x_m[i] - m->x_m, dy = c.y_m[i] - m->y_m;
      m->spread_m += c.w[i] * (dx * dx + dy * dy);
    }
  for (auto& m : top)
    if (m.weight > 0.0) m.spread_m = std::sqrt(m.spread_m / m.weight);
}

Confidence ModeFinder::find(const ParticleFilter& pf) {
  const CloudView c = pf.cloud();
  Confidence out;
  out.step = pf.steps();
  out.particles = c.n;
  if (!pf.estimates().empty()) {
    out.t_s = pf.estimates().back().t_s;
    out.spread_m = pf.estimates().back().spread_m;
  }
  cells_.resize(c.n);
  double total = 0.0;
  for (std::size_t i = 0; i < c.n; ++i) {
    cells_[i] = static_cast<std::uint32_t>(cell_of(c.x_m[i], c.y_m[i]));
    if (!(c.w[i] > 0.0)) continue;  // dead before a resampling: no hypothesis
    if (weight_[cells_[i]] == 0.0) filled_.push_back(cells_[i]);
    weight_[cells_[i]] += c.w[i];
    total += c.w[i];
  }
  const auto weights = label_components();
  out.modes = weights.size();
  const auto [first, second] = heaviest_two(weights);
  Mode top[2];
  summarise(c, first, second, top);
  if (total > 0.0)
    for (auto& m : top) m.weight /= total;
  out.main = top[0];
  if (second >= 0) out.second = top[1];
  out.settled = first >= 0 && out.main.weight >= params_.converged_weight &&
                out.spread_m <= params_.converged_spread_m;
  out.plausible =
      !pf.estimates().empty() && within_priors(pf.estimates().back(), params_, pf.steps());
  out.converged = out.settled && out.plausible;
  for (const auto cell : filled_) {
    weight_[cell] = 0.0;
    label_[cell] = -1;
  }
  filled_.clear();
  return out;
}

std::optional<std::size_t> converged_step(const std::vector<Confidence>& steps,
                                          std::size_t hold_steps) {
  std::size_t from = 0;
  for (std::size_t k = 0; k < steps.size(); ++k)
    if (!steps[k].converged) from = k + 1;
  if (from + hold_steps >= steps.size()) return std::nullopt;
  return steps[from].step;
}

}  // namespace spinpdr::mapmatch
