#include "spinpdr/pdr/dead_reckoning.h"

#include <cmath>

namespace spinpdr::pdr {

mrpt::poses::CPose2D advance(const mrpt::poses::CPose2D& pose, double length_m, double psi_rad) {
  return {pose.x() + length_m * std::cos(psi_rad), pose.y() + length_m * std::sin(psi_rad),
          psi_rad};
}

core::TimedPose DeadReckoning::start(double t_s, double psi_rad) {
  state_ = State{};
  state_.started = true;
  state_.pose = {t_s, mrpt::poses::CPose2D(0.0, 0.0, psi_rad)};
  state_.last_heading_rad = psi_rad;
  return state_.pose;
}

double DeadReckoning::end_step() {
  if (!state_.step_heading.empty()) state_.last_heading_rad = state_.step_heading.mean_rad();
  state_.step_heading.clear();
  return state_.last_heading_rad;
}

core::TimedPose DeadReckoning::move(double t_s, double length_m, double psi_rad) {
  state_.pose = {t_s, advance(state_.pose.pose, length_m, psi_rad)};
  state_.distance_m += length_m;
  return state_.pose;
}

core::Track rebuild_track(const core::TimedPose& start, const std::vector<StepHeading>& steps) {
  core::Track track = {start};
  for (const auto& s : steps)
    track.push_back({s.t_s, advance(track.back().pose, s.length_m, s.psi_rad)});
  return track;
}

}  // namespace spinpdr::pdr
