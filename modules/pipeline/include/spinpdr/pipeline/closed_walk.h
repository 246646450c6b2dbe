#pragma once
// Whether a walk is a loop, so that its closure error (its end's distance from its start)
// means something: on an open walk the closure is only how far the person went.
#include <optional>
#include <string>

#include "spinpdr/pipeline/run_config.h"

namespace spinpdr::pipeline {

/// How far the references of a walk end from where they begin [m]; nullopt: no such reference.
struct WalkEnds {
  std::optional<double> ground_truth_m;
  std::optional<double> waypoints_m;
};

struct ClosedVerdict {
  bool closed = false;
  std::string why;  ///< one phrase, e.g. "the ground truth ends 0.4 m from its start"
};

/// [evaluation] closed = true or false decides; auto takes the ground truth, else the
/// waypoints, as closed when they end within EvaluationParams::kClosedWithin_m of their
/// start, and a walk with neither as open.
ClosedVerdict judge_closed(ClosedWalk setting, const WalkEnds& ends);

}  // namespace spinpdr::pipeline
