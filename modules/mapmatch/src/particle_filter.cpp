#include "spinpdr/mapmatch/particle_filter.h"

#include <sys/mman.h>
#include <algorithm>
#include <array>

#include <cmath>
#include <cstdlib>
#include <new>

#include "spinpdr/core/angles.h"

namespace spinpdr::mapmatch {
namespace {

double wrap(double a) {
  a = std::fmod(a + M_PI, 2.0 * M_PI);
  return a < 0.0 ? a + M_PI : a - M_PI;
}

std::uint64_t splitmix64(std::uint64_t& x) {
  std::uint64_t z = (x += 0x9e3779b97f4a7c15ull);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// wrap() for angles known to lie within a turn or two of (-pi, pi].
double wrap_near(double a) {
  while (a > M_PI) a -= 2.0 * M_PI;
  while (a <= -M_PI) a += 2.0 * M_PI;
  return a;
}

}  // namespace

ParticleFilter::Rng::Rng(std::uint64_t seed) {
  for (auto& s : s_) s = splitmix64(seed);
}

ParticleFilter::Rng::result_type ParticleFilter::Rng::operator()() {
  const std::uint64_t result = s_[0] + s_[3];
  const std::uint64_t t = s_[1] << 17;
  s_[2] ^= s_[0];
  s_[3] ^= s_[1];
  s_[1] ^= s_[2];
  s_[0] ^= s_[3];
  s_[2] ^= t;
  s_[3] = (s_[3] << 45) | (s_[3] >> 19);
  return result;
}

double ParticleFilter::Rng::uniform() {
  return static_cast<double>((*this)() >> 11) * 0x1.0p-53;
}

double ParticleFilter::Rng::normal() {
  // Marsaglia's polar method; the second value of each pair is kept for the next call.
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  double u, v, s;
  do {
    u = 2.0 * uniform() - 1.0;
    v = 2.0 * uniform() - 1.0;
    s = u * u + v * v;
  } while (s >= 1.0 || s == 0.0);
  const double f = std::sqrt(-2.0 * std::log(s) / s);
  spare_ = v * f;
  has_spare_ = true;
  return u * f;
}

namespace {

// Normal quantiles at (i + 0.5) / 4096, by Newton's method on erfc from the previous one.
std::vector<float> make_normal_table() {
  constexpr int n = 4096;
  std::vector<float> t(n);
  double z = 0.0;
  for (int i = n / 2; i < n; ++i) {
    const double p = (i + 0.5) / n;
    for (int it = 0; it < 6; ++it) {
      const double cdf = 0.5 * std::erfc(-z / std::sqrt(2.0));
      z -= (cdf - p) / (std::exp(-0.5 * z * z) / std::sqrt(2.0 * M_PI));
    }
    t[static_cast<std::size_t>(i)] = static_cast<float>(z);
    t[static_cast<std::size_t>(n - 1 - i)] = static_cast<float>(-z);
  }
  return t;
}

}  // namespace

void ParticleFilter::FreeBlock::operator()(Ancestor* p) const {
  std::free(p);
}

void ParticleFilter::Rng::normal4(double out[4]) {
  static const std::vector<float> table = make_normal_table();
  const std::uint64_t r = (*this)();
  // The high 48 bits: the lowest bits of xoshiro256+ are its weakest.
  for (int k = 0; k < 4; ++k) out[k] = table[(r >> (16 + 12 * k)) & 0xfffu];
}

double effective_sample_size(const std::vector<double>& w) {
  double sq = 0.0;
  for (const double v : w) sq += v * v;
  return sq > 0.0 ? 1.0 / sq : 0.0;
}

void systematic_resample(const std::vector<double>& w, double u0, std::vector<std::uint32_t>& out) {
  const std::size_t n = out.size();
  const double step = 1.0 / static_cast<double>(n);
  double cumulative = w.empty() ? 0.0 : w[0];
  std::size_t j = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double u = u0 + static_cast<double>(i) * step;
    // Rounding can leave the total a hair below 1: the last particle takes the rest.
    while (u > cumulative && j + 1 < w.size()) cumulative += w[++j];
    out[i] = static_cast<std::uint32_t>(j);
  }
}

ParticleFilter::ParticleFilter(const FilterParams& params, const OccupancyBitmap& map)
    : params_(params), map_(map), rng_(static_cast<std::uint64_t>(params.seed)) {
  resize(static_cast<std::size_t>(params_.kld ? params_.max_particles : params_.particles));
  if (params_.kld) {
    // Twice the most bins the draws can fill: probes stay short.
    std::size_t slots = 1;
    while (slots < 2 * static_cast<std::size_t>(params_.max_particles)) slots *= 2;
    state_.kld_bins.assign(slots, 0);
  }
}

void ParticleFilter::resize(std::size_t n) {
  for (auto* v : {&state_.x, &state_.y, &state_.phi, &state_.bias, &state_.scale, &state_.w,
                  &state_.lik, &state_.scratch})
    v->resize(n, 0.0);
  state_.origin.resize(n, kNoParent);
  state_.pick.resize(n, 0);
}

void ParticleFilter::draw_free_around(std::size_t i, double x_m, double y_m, double spread_m) {
  // Rejection sampling in free cells; a cloud centred in a wall keeps its centre rather
  // than loop for ever (such particles die on the next step and trigger a re-seed).
  auto& s = state_;
  for (int attempt = 0; attempt < 100; ++attempt) {
    const double px = x_m + spread_m * rng_.normal(), py = y_m + spread_m * rng_.normal();
    if (!map_.blocked_at(px, py)) {
      s.x[i] = px;
      s.y[i] = py;
      return;
    }
  }
  s.x[i] = x_m;
  s.y[i] = y_m;
}

void ParticleFilter::draw_errors(std::size_t i, double heading_rad) {
  auto& s = state_;
  s.bias[i] = params_.heading_offset_deg * core::kDegToRad +
              params_.bias_spread_deg * core::kDegToRad * rng_.normal();
  s.scale[i] =
      std::clamp(1.0 + params_.scale_spread * rng_.normal(), params_.scale_min, params_.scale_max);
  s.phi[i] = heading_rad + s.bias[i];
  s.w[i] = 1.0 / static_cast<double>(s.x.size());
}

void ParticleFilter::finish_reset(double t_s, double heading_rad) {
  state_.last_psi_rad = heading_rad;
  record_layer(true);
  push_estimate(t_s);
}

void ParticleFilter::reset_at(double t_s, double x_m, double y_m, double heading_rad) {
  for (std::size_t i = 0; i < state_.x.size(); ++i) {
    draw_free_around(i, x_m, y_m, params_.start_spread_m);
    draw_errors(i, heading_rad);
  }
  finish_reset(t_s, heading_rad);
}

void ParticleFilter::reset_uniform(double t_s, double heading_rad) {
  auto& s = state_;
  if (free_cells_.empty())
    for (std::size_t c = 0; c < map_.blocked.size(); ++c)
      if (!map_.blocked[c]) free_cells_.push_back(static_cast<std::uint32_t>(c));
  const auto w = static_cast<std::size_t>(map_.width);
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    if (free_cells_.empty()) {
      s.x[i] = s.y[i] = 0.0;  // no free cell at all: every step is blocked, nothing is NaN
    } else {
      const auto c = free_cells_[static_cast<std::size_t>(rng_.uniform() *
                                                          static_cast<double>(free_cells_.size()))];
      s.x[i] = map_.x_min_m + (static_cast<double>(c % w) + rng_.uniform()) * map_.resolution_m;
      s.y[i] = map_.y_min_m + (static_cast<double>(c / w) + rng_.uniform()) * map_.resolution_m;
    }
    draw_errors(i, heading_rad);
  }
  finish_reset(t_s, heading_rad);
}

void ParticleFilter::step(const StepInput& in) {
  auto& s = state_;
  const std::size_t n = s.x.size();
  const double bias_walk = params_.bias_walk_deg * core::kDegToRad, scale_walk = params_.scale_walk;
  const double heading_sigma = params_.heading_sigma_deg * core::kDegToRad;
  const double length_sigma = params_.length_sigma;
  const double lo = params_.scale_min, hi = params_.scale_max;
  // A step no walker makes is the step-length model failing (e.g. an acceleration spike), not
  // a measurement: the step happened, its length is unknown up to the bound.
  const bool length_known = !(params_.max_step_m > 0.0 && in.length_m > params_.max_step_m);
  const bool use_mag = in.mag_heading_rad.has_value();
  const double mag =
      use_mag ? *in.mag_heading_rad + params_.heading_offset_deg * core::kDegToRad : 0.0;
  const double mag_k = -0.5 / std::pow(params_.mag_sigma_deg * core::kDegToRad, 2);
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    double z[4];
    rng_.normal4(z);
    const double bias = s.bias[i] + bias_walk * z[0];
    const double scale = std::clamp(s.scale[i] + scale_walk * z[1], lo, hi);
    const double dir = in.heading_rad + bias + heading_sigma * z[2];
    const double len = length_known ? in.length_m * scale * (1.0 + length_sigma * z[3])
                                    : params_.max_step_m * rng_.uniform();
    // Single precision is plenty for a direction (1e-7 rad) and twice as fast.
    const auto dir_f = static_cast<float>(dir);
    const double nx = s.x[i] + len * std::cos(dir_f), ny = s.y[i] + len * std::sin(dir_f);
    double lik = segment_blocked(map_, s.x[i], s.y[i], nx, ny) ? 0.0 : 1.0;
    if (use_mag && lik > 0.0) {
      const double e = wrap(in.heading_rad + bias - mag);
      // Floored: the magnetometer may be wrong for a while, it never kills a particle.
      lik = std::max(std::exp(mag_k * e * e), 1e-12);
    }
    s.x[i] = nx;
    s.y[i] = ny;
    s.phi[i] = dir;
    s.bias[i] = bias;
    s.scale[i] = scale;
    s.lik[i] = lik;
    total += s.w[i] * lik;
  }
  s.last_psi_rad = in.heading_rad;
  ++s.steps_since_reseed;
  if (!(total > 0.0) || !std::isfinite(total)) {
    reseed(in);
  } else {
    const double inv = 1.0 / total;
    for (std::size_t i = 0; i < n; ++i) s.w[i] *= s.lik[i] * inv;
    record_layer(false);
  }
  push_estimate(in.t_s);
  resample_if_needed();
}

void ParticleFilter::reseed(const StepInput& in) {
  auto& s = state_;
  // The ancestry breaks here: remember the best particle of the previous layer for the
  // smoother, and centre the new cloud on the last estimate moved by this step.
  s.best_before_reseed.push_back(s.layer_best);
  if (s.steps_since_reseed > static_cast<std::size_t>(params_.reseed_reset_steps))
    s.reseeds_in_row = 0;
  ++s.reseeds_in_row;
  s.steps_since_reseed = 0;
  const double spread =
      std::min(params_.reseed_spread_m * std::pow(params_.reseed_growth, s.reseeds_in_row - 1),
               params_.reseed_max_spread_m);
  const Estimate& last = s.estimates.back();
  const double dir = in.heading_rad + last.bias_rad;
  // A step of unknown length (over max_step_m) moves the centre by its mean, half the bound.
  const double len = params_.max_step_m > 0.0 && in.length_m > params_.max_step_m
                         ? 0.5 * params_.max_step_m
                         : in.length_m * last.scale;
  const double cx = last.x_m + len * std::cos(dir);
  const double cy = last.y_m + len * std::sin(dir);
  if (params_.kld) resize(static_cast<std::size_t>(params_.max_particles));
  const std::size_t n = s.x.size();
  for (std::size_t i = 0; i < n; ++i) {
    draw_free_around(i, cx, cy, spread);
    // Dying everywhere usually means a wrong heading: widen the bias hypotheses again.
    s.bias[i] = last.bias_rad + params_.bias_spread_deg * core::kDegToRad * rng_.normal();
    s.scale[i] = std::clamp(last.scale + params_.scale_spread * rng_.normal(), params_.scale_min,
                            params_.scale_max);
    s.phi[i] = in.heading_rad + s.bias[i];
    s.w[i] = 1.0 / static_cast<double>(n);
  }
  s.reseeds.push_back({steps() + 1, in.t_s, spread});
  record_layer(true);
}

std::uint32_t ParticleFilter::best_index() const {
  const auto& w = state_.w;
  return static_cast<std::uint32_t>(std::max_element(w.begin(), w.end()) - w.begin());
}

void ParticleFilter::record_layer(bool from_reseed) {
  auto& s = state_;
  const std::size_t n = s.x.size();
  if (s.block_used + n > s.block_capacity) {
    // 32 MiB blocks, 2 MiB aligned; uninitialised on purpose (every element is written once).
    constexpr std::size_t kHuge = std::size_t(2) << 20, kBlock = std::size_t(32) << 20;
    const std::size_t bytes = (std::max(kBlock, n * sizeof(Ancestor)) + kHuge - 1) / kHuge * kHuge;
    void* p = std::aligned_alloc(kHuge, bytes);
    if (!p) throw std::bad_alloc();
    madvise(p, bytes, MADV_HUGEPAGE);  // a hint: without it the layers work the same
    s.blocks.emplace_back(static_cast<Ancestor*>(p));
    s.block_capacity = bytes / sizeof(Ancestor);
    s.block_used = 0;
  }
  Ancestor* out = s.blocks.back().get() + s.block_used;
  s.block_used += n;
  s.layers.push_back(out);
  s.layer_sizes.push_back(static_cast<std::uint32_t>(n));
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = {static_cast<float>(s.x[i]), static_cast<float>(s.y[i]),
              from_reseed ? kNoParent : s.origin[i]};
    s.origin[i] = static_cast<std::uint32_t>(i);
  }
  s.layer_best = best_index();
}

void ParticleFilter::push_estimate(double t_s) {
  const auto& s = state_;
  Estimate e;
  e.t_s = t_s;
  // Headings and biases are means of small offsets from the step's PDR heading (or from the
  // map's heading offset), unwrapped against it: a circular mean without a sine and cosine per
  // particle. Against zero, a map turned half round would average its biases of +-179 deg to 0.
  const double ref = s.last_psi_rad, offset = params_.heading_offset_deg * core::kDegToRad;
  double sw = 0.0, dphi = 0.0, bias = 0.0, scale = 0.0;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    const double w = s.w[i];
    sw += w;
    e.x_m += w * s.x[i];
    e.y_m += w * s.y[i];
    dphi += w * wrap_near(s.phi[i] - ref);
    bias += w * wrap_near(s.bias[i] - offset);
    scale += w * s.scale[i];
  }
  e.x_m /= sw;
  e.y_m /= sw;
  e.phi_rad = wrap(ref + dphi / sw);
  e.bias_rad = wrap(offset + bias / sw);
  e.scale = scale / sw;
  double var = 0.0, var_bias = 0.0, var_scale = 0.0;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    const double dx = s.x[i] - e.x_m, dy = s.y[i] - e.y_m;
    const double db = wrap_near(s.bias[i] - e.bias_rad), ds = s.scale[i] - e.scale;
    var += s.w[i] * (dx * dx + dy * dy);
    var_bias += s.w[i] * db * db;
    var_scale += s.w[i] * ds * ds;
  }
  e.spread_m = std::sqrt(var / sw);
  e.bias_sd_rad = std::sqrt(var_bias / sw);
  e.scale_sd = std::sqrt(var_scale / sw);
  e.particles = s.x.size();
  state_.estimates.push_back(e);
}

void ParticleFilter::resample_if_needed() {
  const std::size_t n = state_.x.size();
  const bool low_ess =
      effective_sample_size(state_.w) < params_.resample_ess * static_cast<double>(n);
  if (!params_.kld) {
    if (low_ess) resample_to(n);
    return;
  }
  // A quarter's slack: the bound jitters from step to step, and a resampling copies the cloud.
  const std::size_t target = kld_count();
  if (low_ess || 4 * target < 3 * n || 4 * target > 5 * n) resample_to(target);
}

void ParticleFilter::resample_to(std::size_t m) {
  auto& s = state_;
  s.pick.resize(m);
  systematic_resample(s.w, rng_.uniform() / static_cast<double>(m), s.pick);
  s.scratch.resize(m);
  for (auto* v : {&s.x, &s.y, &s.phi, &s.bias, &s.scale}) {
    for (std::size_t i = 0; i < m; ++i) s.scratch[i] = (*v)[s.pick[i]];
    v->swap(s.scratch);
    s.scratch.resize(m);
  }
  s.origin.resize(m);
  for (std::size_t i = 0; i < m; ++i) s.origin[i] = s.pick[i];  // origin was the identity
  s.w.assign(m, 1.0 / static_cast<double>(m));
  s.lik.resize(m);
}

core::Track ParticleFilter::mean_track() const {
  core::Track t;
  for (const auto& e : state_.estimates) t.push_back({e.t_s, {e.x_m, e.y_m, e.phi_rad}});
  return t;
}

std::uint32_t ParticleFilter::representative_final() const {
  const auto& s = state_;
  const std::size_t last = s.estimates.size() - 1;
  // The final stretch of ancestry: from the last (re-)seed on.
  const std::size_t first = s.reseeds.empty() ? 0 : s.reseeds.back().step;
  // Backwards: each particle's share of the final weight, and with it the smoothing mean of
  // every layer (the weighted mean of the final particles' ancestors). The final weights reach
  // the last layer through origin: after a resampling at the last step the particles are
  // copies, no longer in that layer's order, and a dead one's slot has share 0.
  std::vector<double> share(layer_size(last), 0.0), before;
  for (std::size_t i = 0; i < s.x.size(); ++i) share[s.origin[i]] += s.w[i];
  const std::vector<double> final_share = share;
  std::vector<std::array<double, 2>> mean(last + 1);
  for (std::size_t k = last + 1; k-- > first;) {
    const Ancestor* a = layer(k);
    const std::size_t n = layer_size(k);
    double sw = 0.0, mx = 0.0, my = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      sw += share[i];
      mx += share[i] * a[i].x_m;
      my += share[i] * a[i].y_m;
    }
    mean[k] = {mx / sw, my / sw};
    if (k == first) break;
    before.assign(layer_size(k - 1), 0.0);
    for (std::size_t i = 0; i < n; ++i) before[a[i].parent] += share[i];
    share.swap(before);
  }
  // Forwards: each lineage's summed squared distance from those means.
  std::vector<double> cost, next;
  for (std::size_t k = first; k <= last; ++k) {
    const Ancestor* a = layer(k);
    const std::size_t n = layer_size(k);
    next.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const double dx = a[i].x_m - mean[k][0], dy = a[i].y_m - mean[k][1];
      next[i] = (k == first ? 0.0 : cost[a[i].parent]) + dx * dx + dy * dy;
    }
    cost.swap(next);
  }
  std::uint32_t best = s.layer_best;  // live by construction (the heaviest of the last layer)
  for (std::size_t i = 0; i < final_share.size(); ++i)
    if (final_share[i] > 0.0 && cost[i] < cost[best]) best = static_cast<std::uint32_t>(i);
  return best;
}

core::Track ParticleFilter::smoothed() const {
  const auto& s = state_;
  const std::size_t layers = s.estimates.size();
  core::Track t(layers);
  if (layers == 0) return t;
  std::uint32_t idx = representative_final();
  std::size_t next_reseed = s.best_before_reseed.size();
  for (std::size_t k = layers; k-- > 0;) {
    const Ancestor& a = layer(k)[idx];
    t[k] = {s.estimates[k].t_s, {a.x_m, a.y_m, 0.0}};
    idx = a.parent;
    if (idx == kNoParent && k > 0) idx = s.best_before_reseed[--next_reseed];
  }
  // A particle's heading is the direction of its step; the start faces the mean heading.
  for (std::size_t k = 0; k < layers; ++k) {
    const double phi =
        k == 0 ? s.estimates[0].phi_rad
               : std::atan2(t[k].pose.y() - t[k - 1].pose.y(), t[k].pose.x() - t[k - 1].pose.x());
    t[k].pose.phi(phi);
  }
  return t;
}

CloudView ParticleFilter::cloud() const {
  return {state_.x.data(), state_.y.data(), state_.w.data(), state_.x.size()};
}

Snapshot ParticleFilter::snapshot() const {
  const auto& s = state_;
  Snapshot out;
  out.step = steps();
  out.t_s = s.estimates.empty() ? 0.0 : s.estimates.back().t_s;
  for (std::size_t i = 0; i < s.x.size(); ++i) {
    out.x_m.push_back(static_cast<float>(s.x[i]));
    out.y_m.push_back(static_cast<float>(s.y[i]));
    out.phi_rad.push_back(static_cast<float>(s.phi[i]));
    out.weight.push_back(static_cast<float>(s.w[i]));
  }
  return out;
}

}  // namespace spinpdr::mapmatch
