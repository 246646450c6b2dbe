#pragma once
#include <mrpt/poses/CPose2D.h>

#include <optional>
#include <vector>

namespace spinpdr::core {

struct TimedPose {
  double t_s = 0.0;           ///< [s]
  mrpt::poses::CPose2D pose;  ///< x, y [m] in the world ENU frame, phi [rad] from east, CCW
};
using Track = std::vector<TimedPose>;

/// One true step: its time and, where known, its length.
struct TrueStep {
  double t_s = 0.0;
  std::optional<double> length_m;
};

/// A surveyed point passed at a known time, in local ENU metres.
struct Waypoint {
  double t_s = 0.0;
  double x_m = 0.0;
  double y_m = 0.0;
  int floor = 0;
};

}  // namespace spinpdr::core
