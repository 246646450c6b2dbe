#pragma once
#include <cstddef>
#include <optional>
#include <string>

#include "spinpdr/mapmatch/params.h"
#include "spinpdr/mapmatch/particle_filter.h"

namespace spinpdr::mapmatch {

/// The PDR's errors as one estimate of the filter sees them, in [perturb]'s terms: its step
/// lengths over the map's (1 / scale) and its heading minus the map's, heading_offset_deg left
/// out (-bias), each with the cloud's standard deviation (the scale's to first order).
struct PdrErrors {
  double step_scale = 1.0, step_scale_sd = 0.0;
  double heading_bias_deg = 0.0, heading_bias_sd_deg = 0.0;
};
PdrErrors pdr_errors(const Estimate& e, double heading_offset_deg);

/// Whether a cloud's errors after `steps` steps are within twice the priors' deviations then:
/// a step scale within 2 sqrt(scale_spread^2 + steps scale_walk^2) of 1, and a heading bias
/// within 2 sqrt(bias_spread_deg^2 + steps bias_walk_deg^2) of heading_offset_deg. The priors
/// say how wrong PDR may be; a cloud that needs more either found a wrong k or map rotation, or
/// settled on the wrong place.
bool within_priors(const Estimate& e, const FilterParams& p, std::size_t steps);
/// Why a cloud is not within_priors, or nothing: its errors against the bounds.
std::optional<std::string> prior_conflict(const Estimate& e, const FilterParams& p,
                                          std::size_t steps);

}  // namespace spinpdr::mapmatch
