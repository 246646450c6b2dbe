#include "spinpdr/mapmatch/pdr_errors.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "spinpdr/core/angles.h"

namespace spinpdr::mapmatch {

PdrErrors pdr_errors(const Estimate& e, double heading_offset_deg) {
  PdrErrors r;
  r.step_scale = 1.0 / e.scale;
  r.step_scale_sd = e.scale_sd / (e.scale * e.scale);
  r.heading_bias_deg =
      -core::wrap_pi(e.bias_rad - heading_offset_deg * core::kDegToRad) / core::kDegToRad;
  r.heading_bias_sd_deg = e.bias_sd_rad / core::kDegToRad;
  return r;
}

namespace {

// The priors' standard deviations after `steps` steps: the initial spread and the random walk.
double scale_prior_sd(const FilterParams& p, std::size_t steps) {
  return std::sqrt(p.scale_spread * p.scale_spread +
                   static_cast<double>(steps) * p.scale_walk * p.scale_walk);
}

double bias_prior_sd_rad(const FilterParams& p, std::size_t steps) {
  return core::kDegToRad *
         std::sqrt(p.bias_spread_deg * p.bias_spread_deg +
                   static_cast<double>(steps) * p.bias_walk_deg * p.bias_walk_deg);
}

// Within twice the prior's deviation, with a hair's room for rounding: a prior of spread and
// walk 0 leaves every particle at its centre, and their weighted mean there to the last bit.
bool scale_within_prior(const Estimate& e, const FilterParams& p, std::size_t steps) {
  return std::abs(e.scale - 1.0) <= 2.0 * scale_prior_sd(p, steps) + 1e-9;
}

bool bias_within_prior(const Estimate& e, const FilterParams& p, std::size_t steps) {
  return std::abs(core::wrap_pi(e.bias_rad - p.heading_offset_deg * core::kDegToRad)) <=
         2.0 * bias_prior_sd_rad(p, steps) + 1e-9;
}

}  // namespace

bool within_priors(const Estimate& e, const FilterParams& p, std::size_t steps) {
  return scale_within_prior(e, p, steps) && bias_within_prior(e, p, steps);
}

std::optional<std::string> prior_conflict(const Estimate& e, const FilterParams& p,
                                          std::size_t steps) {
  const auto pdr = pdr_errors(e, p.heading_offset_deg);
  std::ostringstream o;
  o << std::fixed << std::setprecision(1);
  if (!scale_within_prior(e, p, steps))
    o << "PDR's steps " << std::abs(100.0 * (pdr.step_scale - 1.0))
      << (pdr.step_scale > 1.0 ? " % too long" : " % too short") << " (pdr_step_scale "
      << std::setprecision(3) << pdr.step_scale << "), beyond twice the prior's deviation after "
      << steps << " steps (scale_spread, scale_walk: " << scale_prior_sd(p, steps) << ")";
  if (!bias_within_prior(e, p, steps))
    o << (o.tellp() > 0 ? " and " : "") << std::setprecision(1) << "PDR's heading "
      << pdr.heading_bias_deg << " deg off the map's (pdr_heading_bias_deg), beyond twice "
      << "the prior's deviation after " << steps
      << " steps (bias_spread_deg, bias_walk_deg: " << bias_prior_sd_rad(p, steps) / core::kDegToRad
      << " deg)";
  if (o.tellp() == 0) return std::nullopt;
  return o.str();
}

}  // namespace spinpdr::mapmatch
