#pragma once
#include <Eigen/Core>

#include <string>
#include <vector>

#include "spinpdr/sim/gait.h"
#include "spinpdr/sim/path.h"
#include "spinpdr/sim/random.h"
#include "spinpdr/sim/spin.h"

namespace spinpdr::sim {

/// How the sensor sits on the torso ([sensor] of a scenario). The torso frame is x forward,
/// y left, z up; its origin (the pivot of lean and sway, near the pelvis) follows the path.
struct SensorParams {
  std::string up_axis = "+x";       ///< the sensor axis along the torso's up
  std::string forward_axis = "+z";  ///< the sensor axis along the torso's forward
  /// Yaw of the sensor on the torso, CCW seen from above: the sensor's forward axis points
  /// this far to the left of the torso's forward direction.
  double mounting_yaw_deg = 0.0;
  /// Sensor position from the torso pivot in torso axes (forward, left, up) [m]: a chest
  /// sensor is in front of the vertical axis the spin turns about, so it swings on a circle.
  Eigen::Vector3d lever_arm_m{0.12, 0.0, 0.35};
  double height_m = 1.35;  ///< sensor height above the floor when standing [m]
};

/// The unit vector of a signed axis "+x", "-x", "+y", "-y", "+z", "-z"; throws
/// std::invalid_argument for anything else.
Eigen::Vector3d signed_axis(const std::string& name);
/// Rotation from sensor to torso axes: up_axis to torso up, forward_axis to torso forward
/// turned by the mounting yaw, and up x forward (right-handed) to torso left. Throws
/// std::invalid_argument when the two axes are not perpendicular.
Eigen::Matrix3d sensor_to_torso(const SensorParams& sensor);

/// The longest step from arc length s in which a walker at one step a mean period turns no
/// faster than the budget (the turn rate x the period) allows: the step's length x the
/// sharpest curvature in it is at most budget_rad; at most 3 m. s + the result never decreases
/// with s, as a StepBound needs (a shorter stretch ahead holds no sharper curve).
double longest_step_m(const SmoothPath& path, double s_m, double budget_rad);

/// Standing times around the spin and the walk ([scenario]).
struct TimelineParams {
  double start_time_s = 1700000000.0;  ///< UNIX time of the first sample
  double stand_before_spin_s = 3.0;
  double stand_after_spin_s = 3.0;
  double stand_after_walk_s = 3.0;
  /// Start-stop walking: the route in this many bouts of equal length, each a whole Gait
  /// (a starting and a closing step), with stand_between_bouts_s of standing between them.
  int walking_bouts = 1;
  double stand_between_bouts_s = 3.0;
};

/// What the IMU experiences at one instant.
struct SensorState {
  Eigen::Vector3d position_m = Eigen::Vector3d::Zero();  ///< world ENU
  Eigen::Matrix3d sensor_to_world = Eigen::Matrix3d::Identity();
  Eigen::Vector3d acceleration_mps2 = Eigen::Vector3d::Zero();    ///< d2p/dt2, world
  Eigen::Vector3d specific_force_mps2 = Eigen::Vector3d::Zero();  ///< R^T (a - g), sensor axes
  Eigen::Vector3d angular_rate_radps = Eigen::Vector3d::Zero();   ///< sensor axes
};

/// The ground truth at one instant: the nominal path point and torso heading (no sway, no
/// mounting yaw). phi is wrapped to (-pi, pi].
struct NominalPose {
  double x_m = 0.0, y_m = 0.0, phi_rad = 0.0;
};

/// A person who stands, spins in place, stands, walks the path and stands again, wearing the
/// sensor. Every state is exact (analytic derivatives of one smooth motion), at any time.
class Walker {
 public:
  Walker(SmoothPath path, const WalkerParams& walker, const SpinParams& spin,
         const SensorParams& sensor, const TimelineParams& timeline, Rng& gait_rng);

  SensorState sensor_at(double t_s) const;
  NominalPose nominal_at(double t_s) const;

  double start_s() const { return timeline_.start_time_s; }
  double spin_start_s() const { return spin_.start_s(); }
  double spin_end_s() const { return spin_.end_s(); }
  double walk_start_s() const { return bouts_.front().start_s(); }
  double walk_end_s() const { return bouts_.back().end_s(); }
  double end_s() const { return walk_end_s() + timeline_.stand_after_walk_s; }
  /// The walking bouts in time order (one unless TimelineParams::walking_bouts > 1).
  const std::vector<Gait>& bouts() const { return bouts_; }
  /// The torso motion of the whole walk: the bouts' motions added (each is at rest outside its
  /// own time, and its distance counts on from the bouts before).
  GaitMotion gait_at(double t_s) const;
  std::vector<GaitStep> steps() const;  ///< every bout's steps, in time order
  double walk_distance_m() const;
  const Spin& spin() const { return spin_; }
  const SmoothPath& path() const { return path_; }
  const Eigen::Matrix3d& sensor_to_torso_rotation() const { return sensor_to_torso_; }

 private:
  SmoothPath path_;
  WalkerParams walker_;
  SensorParams sensor_;
  TimelineParams timeline_;
  Spin spin_;
  std::vector<Gait> bouts_;
  Eigen::Matrix3d sensor_to_torso_;
  double pivot_height_m_ = 1.0;
};

}  // namespace spinpdr::sim
