#include "spinpdr/pipeline/truth_stream.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "spinpdr/eval/metrics.h"
#include "spinpdr/io/text_files.h"

namespace spinpdr::pipeline {

namespace {

// The poses of an opened track file, one after another (a shared_ptr: std::function copies).
std::function<void(const Prefetch<core::TimedPose>::Emit&)> poses_of(
    std::shared_ptr<io::TrackReader> reader) {
  return [reader](const Prefetch<core::TimedPose>::Emit& emit) {
    for (core::TimedPose p; reader->next(p);)
      if (!emit(std::move(p))) return;
  };
}

}  // namespace

// The file is opened here, so that a missing one throws from the constructor as before.
TruthStream::TruthStream(const std::string& path, double walk_start_s, double history_s)
    : walk_start_s_(walk_start_s),
      history_s_(history_s),
      poses_(poses_of(std::make_shared<io::TrackReader>(path))) {}

bool TruthStream::read_one() {
  core::TimedPose p;
  if (state_.at_end || !poses_.next(p)) {
    state_.at_end = true;
    return false;
  }
  const auto& last = state_.last_read;
  if (last && last->t_s >= walk_start_s_)
    state_.walking_length_m += std::hypot(p.pose.x() - last->pose.x(), p.pose.y() - last->pose.y());
  if (!state_.first_walking && p.t_s >= walk_start_s_) state_.first_walking = p;
  state_.last_read = p;
  state_.window.push_back(p);
  return true;
}

std::optional<mrpt::poses::CPose2D> TruthStream::at(double t_s) {
  auto& w = state_.window;
  while ((w.empty() || w.back().t_s < t_s) && read_one()) {
  }
  // Keep one pose at or before t_s - history_s, so that a later query that far back still
  // has the pose below it.
  while (w.size() > 2 && w[1].t_s <= t_s - history_s_) {
    w.pop_front();
    state_.dropped = true;
  }
  if (w.empty() || t_s > w.back().t_s) return std::nullopt;
  if (t_s < w.front().t_s) {
    if (state_.dropped)
      throw std::logic_error("TruthStream: a time more than history_s before the latest query");
    return std::nullopt;  // before the truth starts
  }
  return eval::interpolate_in(w.begin(), w.end(), t_s);
}

std::optional<double> TruthStream::walking_closure_m() {
  walking_length_m();
  const auto& a = state_.first_walking;
  const auto& b = state_.last_read;
  if (!a || !b) return std::nullopt;
  return std::hypot(b->pose.x() - a->pose.x(), b->pose.y() - a->pose.y());
}

double TruthStream::walking_length_m() {
  while (read_one()) state_.window.pop_front();
  return state_.walking_length_m;
}

}  // namespace spinpdr::pipeline
