#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "spinpdr/core/imu_sample.h"
#include "spinpdr/pdr/mounting.h"

namespace spinpdr::pdr {

/// How much of a recording the gravity direction is averaged over.
struct GravityAxisParams {
  /// Samples this long after the first one are not used [s]: the spin and the start of the
  /// walk, where the sensor sits as the user means it to (the pipeline's first pass reads as
  /// much). A hand-held phone is tilted 20-60 deg on purpose, and the first still second may
  /// be the phone being picked up, so the mean over minutes says more than any one stretch.
  /// (pipeline::first_pass_gravity_params() sets it to what the first pass reads.)
  double span_s = 300.0;
  /// The mean is taken per block of this length first [s]: over a second (two steps) the
  /// body's own acceleration averages out, so the blocks' spread is the sensor turning, not
  /// the steps. A recording shorter than one block gives no direction.
  double block_s = 1.0;
  /// A block of fewer samples is dropped: two samples a second apart average nothing out.
  int min_block_samples = 10;
};

/// Where gravity lies in the sensor frame on average. Over a walk the body's own acceleration
/// averages to nearly zero (it starts and ends at rest), so the mean specific force is gravity
/// in every mounting that stays put on the body.
struct GravityAxis {
  /// The mean specific force, unit length, sensor frame. At rest an accelerometer reads +g
  /// along the axis pointing up, so this is the sensor's up direction (as `up_axis` and
  /// body_from_sensor() mean it).
  Eigen::Vector3d up_sensor = Eigen::Vector3d::UnitZ();
  double mean_norm_mps2 = 0.0;   ///< mean |a| [m/s^2]
  std::string nearest_axis;      ///< the signed sensor axis nearest to up_sensor ("+y")
  double off_nearest_deg = 0.0;  ///< angle between up_sensor and nearest_axis [deg]
  /// How far the blocks' mean directions spread: acos of the length of the mean of their unit
  /// vectors; 0 when the sensor never turns away from up [deg].
  double direction_spread_deg = 0.0;
  double t_s = 0.0;           ///< time of the first sample used [s], as the samples'
  double duration_s = 0.0;    ///< from the first sample used to the last [s]
  std::uint64_t samples = 0;  ///< samples used
  std::uint64_t blocks = 0;   ///< blocks used
};

/// Averages the accelerometer over the start of a stream of IMU samples. Samples without an
/// accelerometer, with a non-finite value or time, or earlier than the last one are skipped.
class GravityAxisCheck {
 public:
  explicit GravityAxisCheck(GravityAxisParams params = {});
  void reset();
  void update(const core::ImuSample& s);
  /// True once a sample past span_s has been seen: later ones change nothing.
  bool done() const { return state_.done; }
  /// The mean so far over the complete blocks; std::nullopt before the first.
  std::optional<GravityAxis> result() const;
  const GravityAxisParams& params() const { return params_; }

 private:
  struct Sums {
    Eigen::Vector3d acc_mps2 = Eigen::Vector3d::Zero();
    double norm_mps2 = 0.0;
    std::uint64_t samples = 0;
  };
  struct State {
    std::optional<double> first_t_s, last_t_s;  ///< of the samples in complete blocks
    std::optional<double> block_start_s, block_last_s;
    Sums block, total;
    Eigen::Vector3d sum_block_up = Eigen::Vector3d::Zero();  ///< of the blocks' unit vectors
    std::uint64_t blocks = 0;
    bool done = false;
  };
  void close_block();
  GravityAxisParams params_;
  State state_;
};

/// The signed sensor axis ("+x" .. "-z") nearest to a non-zero direction.
std::string nearest_signed_axis(const Eigen::Vector3d& direction);

/// The angle between two non-zero vectors [deg], accurate near 0 and 180 as well.
double angle_between_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

/// The angle between the measured up direction and a signed axis such as `up_axis` [deg].
double angle_from_axis_deg(const GravityAxis& gravity, const std::string& axis);

/// Gravity further than this from `up_axis` means the axis is wrong [deg]. A right axis lies
/// within the mounting's lean: up to ~20 deg on the chest or belt, 20-60 deg for a phone held
/// in front of the face. A wrong one is 90 deg (or 180) away, less that lean.
constexpr double kWrongAxisAngle_deg = 70.0;
/// Further than this from `up_axis`, but not wrong, the sensor is tilted [deg]: the methods
/// that take the two horizontal axes as level then see a field of the wrong strength and
/// direction. A chest mount's lean stays under it.
constexpr double kTiltedAngle_deg = 30.0;
/// Blocks whose directions spread by more than this give no direction to judge [deg]: the
/// sensor does not stay put on the body (a phone into and out of a pocket, swung in the hand).
/// The hand-held phones of the shared IPIN trials spread by 21-32 deg, chest sensors by less.
constexpr double kSteadyDirectionSpread_deg = 45.0;

/// One line telling the user what is wrong with the axes, or std::nullopt when gravity lies
/// within kTiltedAngle_deg of `sensor.up_axis`, or the direction is not steady:
///  - beyond kWrongAxisAngle_deg, the up_axis to write (and that forward_axis must change with
///    it when it would no longer be perpendicular), or that no axis fits a sensor this tilted;
///  - between the two, that `level_algorithms` (those run that take the horizontal axes as
///    level) are biased by the tilt, and that `tilt_compensated` (when given) are not;
///    nothing when `level_algorithms` is empty.
std::optional<std::string> axes_warning(const GravityAxis& gravity, const SensorParams& sensor,
                                        const std::vector<std::string>& level_algorithms,
                                        const std::vector<std::string>& tilt_compensated = {});

/// "+y (1.2 deg off, mean over 300.0 s)": the nearest axis, how far off, over how long.
std::string describe_gravity_axis(const GravityAxis& gravity);

}  // namespace spinpdr::pdr
