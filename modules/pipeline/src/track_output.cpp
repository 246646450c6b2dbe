#include "spinpdr/pipeline/track_output.h"

#include <cmath>

namespace spinpdr::pipeline {

TrackOutput::TrackOutput(const std::string& out_dir, const std::string& algo,
                         const std::string& comment, bool keep,
                         const std::vector<core::Waypoint>* waypoints)
    : keep_(keep),
      txt_(out_dir + "/track_" + algo + ".txt", io::TrackWriter::Format::txt, comment),
      tum_(out_dir + "/track_" + algo + ".tum", io::TrackWriter::Format::tum) {
  if (waypoints) state_.waypoints.emplace(*waypoints);
}

void TrackOutput::add(const core::TimedPose& p, const std::optional<mrpt::poses::CPose2D>& truth) {
  if (state_.poses == 0) state_.first = p;
  state_.last = p;
  ++state_.poses;
  txt_.add(p);
  tum_.add(p);
  if (truth) state_.truth.add({p.pose.x(), p.pose.y()}, {truth->x(), truth->y()});
  if (state_.waypoints) state_.waypoints->add(p);
  if (keep_) state_.track.push_back(p);
}

void TrackOutput::commit() {
  txt_.commit();
  tum_.commit();
}

double TrackOutput::closure_error_m() const {
  if (state_.poses < 2) return 0.0;  // as eval::closure_error_m
  return std::hypot(state_.last.pose.x() - state_.first.pose.x(),
                    state_.last.pose.y() - state_.first.pose.y());
}

eval::WaypointErrors TrackOutput::waypoint_errors() const {
  return state_.waypoints ? state_.waypoints->result() : eval::WaypointErrors{};
}

}  // namespace spinpdr::pipeline
