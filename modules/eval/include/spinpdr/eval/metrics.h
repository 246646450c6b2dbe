#pragma once
#include <mrpt/poses/CPose2D.h>
#include <Eigen/Core>

#include <algorithm>
#include <optional>
#include <string>
#include <vector>

#include "spinpdr/core/track.h"

namespace spinpdr::eval {

/// `track` placed in a map: moved so that it starts on (x0_m, y0_m) and turned about its start
/// by offset_rad (a PDR track begins at its own origin; walls and floor plans need it where
/// the walk began).
core::Track place_track(const core::Track& track, double x0_m, double y0_m, double offset_rad);

/// The particle filter's tracks of an algorithm `a` are named `a` + kMapMeanSuffix (weighted
/// mean) and `a` + kMapSmoothSuffix (ancestry smoother); they are in the map frame already.
inline constexpr const char* kMapMeanSuffix = "_pf";
inline constexpr const char* kMapSmoothSuffix = "_pf_smooth";
/// True for such a name (`spincal_pf`, `spincal_pf_smooth`), false for `_pf` alone.
bool is_map_filtered(const std::string& algorithm);

/// Sum of the distances between consecutive poses [m].
double path_length_m(const core::Track& track);

/// Distance from the first to the last pose [m]; 0 for fewer than two poses.
double closure_error_m(const core::Track& track);

/// The pose at t_s by linear interpolation between the two poses around it (heading along the
/// shorter arc); nullopt outside the track's time span.
std::optional<mrpt::poses::CPose2D> interpolate(const core::Track& track, double t_s);
/// The same between two poses with lo.t_s < hi.t_s, for lo.t_s <= t_s <= hi.t_s.
mrpt::poses::CPose2D interpolate_between(const core::TimedPose& lo, const core::TimedPose& hi,
                                         double t_s);
/// interpolate()'s lookup in any random-access range of poses sorted by time that spans t_s
/// (first->t_s <= t_s <= the last pose's t_s), such as a window of a streamed track.
template <class It>
mrpt::poses::CPose2D interpolate_in(It first, It last, double t_s) {
  const It hi = std::lower_bound(first, last, t_s,
                                 [](const core::TimedPose& p, double t) { return p.t_s < t; });
  if (hi->t_s == t_s || hi == first) return hi->pose;
  return interpolate_between(*(hi - 1), *hi, t_s);
}

/// The rigid 2-D motion (rotation, translation; no scale) that best maps `from` onto `to` in
/// the least-squares sense (Umeyama), or nullopt for fewer than two distinct point pairs.
struct Se2Alignment {
  Eigen::Matrix2d rotation = Eigen::Matrix2d::Identity();
  Eigen::Vector2d translation = Eigen::Vector2d::Zero();
  Eigen::Vector2d apply(const Eigen::Vector2d& p) const { return rotation * p + translation; }
};
std::optional<Se2Alignment> align_se2(const std::vector<Eigen::Vector2d>& from,
                                      const std::vector<Eigen::Vector2d>& to);

/// A track against ground truth, poses matched by time (the truth interpolated at each
/// estimated pose's time).
struct TrackErrors {
  std::size_t matched = 0;              ///< estimated poses inside the truth's time span
  std::optional<double> ate_rmse_m;     ///< position RMSE after SE(2) alignment
  std::optional<double> final_error_m;  ///< last-pose error, track moved to start on the truth
};
TrackErrors compare_to_ground_truth(const core::Track& estimate, const core::Track& truth);

/// compare_to_ground_truth one matched pair at a time, for tracks that are not kept in memory:
/// the SE(2) alignment in closed form from running sums (the optimum Umeyama finds, without
/// the points).
class TrackErrorAccumulator {
 public:
  void add(const Eigen::Vector2d& estimate_m, const Eigen::Vector2d& truth_m);
  TrackErrors result() const;

 private:
  struct State {
    std::size_t n = 0;
    Eigen::Vector2d first_est_m, first_ref_m, last_est_m, last_ref_m;
    // Sums over p = estimate - first estimate, q = truth - first truth (shifted so that the
    // closed form does not lose digits to large coordinates).
    Eigen::Vector2d sum_p_m = Eigen::Vector2d::Zero(), sum_q_m = Eigen::Vector2d::Zero();
    double sum_pp_m2 = 0.0, sum_qq_m2 = 0.0, sum_dot_m2 = 0.0, sum_cross_m2 = 0.0;
  };
  State s_;
};

/// Errors at surveyed waypoints, the track interpolated at each waypoint's time.
struct WaypointErrors {
  std::size_t matched = 0;  ///< waypoints inside the track's time span
  /// The track moved so that it passes the first matched waypoint exactly, heading as
  /// estimated (what a user without any other reference gets).
  std::optional<double> mean_m, p75_m, max_m;
  /// After least-squares SE(2) alignment of the track's positions onto the waypoints.
  std::optional<double> aligned_mean_m, aligned_p75_m, aligned_max_m;
};
WaypointErrors waypoint_errors(const core::Track& estimate,
                               const std::vector<core::Waypoint>& waypoints);

/// waypoint_errors with the track given pose by pose (times increasing), for tracks that are
/// not kept in memory; the waypoints are taken in time order.
class WaypointAccumulator {
 public:
  explicit WaypointAccumulator(std::vector<core::Waypoint> waypoints);
  void add(const core::TimedPose& pose);
  WaypointErrors result() const;

 private:
  struct State {
    std::vector<core::Waypoint> waypoints;  ///< sorted by time
    std::size_t next = 0;                   ///< the first waypoint not yet passed
    std::optional<core::TimedPose> last;
    std::vector<Eigen::Vector2d> est_m, ref_m;  ///< matched pairs
  };
  State s_;
};

}  // namespace spinpdr::eval
