#include "spinpdr/pipeline/closed_walk.h"

#include <iomanip>
#include <sstream>

namespace spinpdr::pipeline {
namespace {

ClosedVerdict by_distance(double gap_m, const std::string& reference, const char* their) {
  std::ostringstream o;
  o << "the " << reference << " ends " << std::fixed << std::setprecision(1) << gap_m << " m from "
    << their << " start";
  return {gap_m <= EvaluationParams::kClosedWithin_m, o.str()};
}

}  // namespace

ClosedVerdict judge_closed(ClosedWalk setting, const WalkEnds& ends) {
  switch (setting) {
    case ClosedWalk::yes:
      return {true, "[evaluation] closed = true"};
    case ClosedWalk::no:
      return {false, "[evaluation] closed = false"};
    case ClosedWalk::automatic:
      break;
  }
  if (ends.ground_truth_m) return by_distance(*ends.ground_truth_m, "ground truth", "its");
  if (ends.waypoints_m) return by_distance(*ends.waypoints_m, "waypoint path", "its");
  return {false,
          "no ground truth or waypoints to tell (set [evaluation] closed = true for a loop)"};
}

}  // namespace spinpdr::pipeline
