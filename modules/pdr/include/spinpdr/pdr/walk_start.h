#pragma once
#include <optional>
#include <vector>

#include "spinpdr/config/ini.h"

namespace spinpdr::pdr {

/// [walk_start]: where walking begins. A calibration motion (a spin, a phone tumbled in the
/// hand) and standing about make isolated step-like peaks; a walk is a long bout of steps.
struct WalkStartParams {
  int min_steps = 20;      ///< a bout has at least this many steps ...
  double max_gap_s = 2.0;  ///< ... none more than this apart (a missed step doubles a gap) [s]
  double lead_s = 0.5;     ///< the walk starts this long before the bout's first step [s]

  static WalkStartParams load(const config::Ini& ini);  ///< [walk_start]
};

/// The start of the first bout of steps at or after after_s [s], lead_s before its first step
/// (never before after_s); nullopt when there is none. step_times_s must be increasing.
std::optional<double> walking_bout_start_s(const std::vector<double>& step_times_s, double after_s,
                                           const WalkStartParams& params);

}  // namespace spinpdr::pdr
