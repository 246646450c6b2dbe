#include "spinpdr/pipeline/field_check.h"

#include <algorithm>
#include <iomanip>
#include <sstream>
#include <utility>

namespace spinpdr::pipeline {

FieldTurnCheck::FieldTurnCheck(const pdr::FusedHeading* fused,
                               std::unique_ptr<pdr::FusedHeading> own, double walk_start_s)
    : fused_(own ? own.get() : fused), own_(std::move(own)), walk_start_s_(walk_start_s) {}

FieldTurnCheck::Counts FieldTurnCheck::counts() const {
  return fused_ ? Counts{fused_->magnetic_samples(), fused_->turn_ok_samples()} : Counts{};
}

void FieldTurnCheck::add(const pdr::BodySample& sample) {
  // The spin and the standing before the walk turn the field with the gyro: counted, they
  // would hide a walk past steel.
  if (!at_walk_start_ && sample.t_s >= walk_start_s_) at_walk_start_ = counts();
  if (own_) own_->update(sample);
}

std::optional<FieldTurnShare> FieldTurnCheck::walk_share() const {
  if (!fused_) return std::nullopt;
  const Counts end = counts(), start = at_walk_start_.value_or(end);
  const std::uint64_t n = end.samples - start.samples;
  if (n == 0) return std::nullopt;
  return FieldTurnShare{
      n, 100.0 * static_cast<double>(end.turn_ok - start.turn_ok) / static_cast<double>(n)};
}

std::optional<std::string> field_turn_warning(const FieldTurnShare& share,
                                              const std::vector<std::string>& follows_field,
                                              const std::vector<std::string>& filtered) {
  if (share.turn_ok_pct >= kFieldTurnWarning_pct || follows_field.empty()) return std::nullopt;
  std::string names, on_filter;
  for (const auto& a : follows_field) {
    names += (names.empty() ? "" : ", ") + a;
    if (std::find(filtered.begin(), filtered.end(), a) != filtered.end())
      on_filter += (on_filter.empty() ? "" : ", ") + a;
  }
  std::ostringstream o;
  o << std::fixed << std::setprecision(0) << "while walking, the field turned with the gyro on "
    << share.turn_ok_pct << " % of its " << share.samples
    << " samples ([fused] turn gate): steel or electronics beside the path, a field the "
       "calibration does not fit, or tilting faster than the tilt compensation follows; "
    << names
    << (follows_field.size() == 1 ? " follows the field and turns" : " follow the field and turn")
    << " with it";
  if (!on_filter.empty())
    o << ", and so does the particle filter on " << on_filter
      << " ([particle_filter] algorithms = smoothed or fused holds the gyro's turns)";
  else
    o << "; fused, smoothed, gridded and live hold the gyro's turns";
  return o.str();
}

}  // namespace spinpdr::pipeline
