#pragma once
#include <Eigen/Core>
#include <cstdint>
#include <deque>
#include <optional>
#include <string>

#include "spinpdr/core/imu_sample.h"
#include "spinpdr/pdr/mounting.h"
#include "spinpdr/pdr/turn_check.h"

namespace spinpdr::pdr {

/// What makes a stretch of samples "still". A phone held in the hand is never perfectly
/// still, so the defaults are tolerant: they only have to tell standing from walking, where
/// |a| swings by 2-5 m/s^2 at every step.
struct GravityAxisParams {
  /// The stretch must last this long [s]: long enough to average out hand tremor (8-12 Hz)
  /// and sway, short enough that a pause before walking qualifies.
  double window_s = 1.0;
  /// Every |a| in the stretch within this of the stretch's mean |a| [m/s^2]. Hand tremor and
  /// breathing move a held phone by 0.1-0.3 m/s^2; a step's peak is over 1 m/s^2 above g.
  double norm_spread_mps2 = 0.5;
  /// The mean |a| within this of standard gravity [m/s^2]: consumer accelerometers are off by
  /// up to ~0.5 m/s^2 (bias, 1-3% scale); a file in g or one still falling is not still.
  double gravity_tolerance_mps2 = 1.0;
  /// The directions in the stretch spread by at most about this [deg], measured as the length
  /// of the mean vector over the mean length (1 - spread^2 / 2): a slow turn of the phone
  /// keeps |a| = g but smears the direction.
  double direction_spread_deg = 10.0;
  /// A longer step between samples, or a step back in time, restarts the stretch [s]: what
  /// happened in a gap is unknown (the same threshold as `spinpdr info`'s gaps).
  double max_gap_s = 0.2;
  /// The stretch must hold at least this many samples: two samples a second apart are not a
  /// still second.
  int min_samples = 10;
};

/// Where gravity lies in the sensor frame during the first still stretch.
struct GravityAxis {
  /// The mean specific force over the stretch, unit length, sensor frame. At rest an
  /// accelerometer reads +g along the axis pointing up, so this is the sensor's up direction
  /// (as `up_axis` and body_from_sensor() mean it).
  Eigen::Vector3d up_sensor = Eigen::Vector3d::UnitZ();
  double mean_norm_mps2 = 0.0;   ///< mean |a| over the stretch [m/s^2]
  std::string nearest_axis;      ///< the signed sensor axis nearest to up_sensor ("+y")
  double off_nearest_deg = 0.0;  ///< angle between up_sensor and nearest_axis [deg]
  double t_s = 0.0;              ///< time of the stretch's first sample [s], as the samples'
  double since_first_s = 0.0;    ///< ... from the first sample fed to the check [s]
  double duration_s = 0.0;       ///< from the stretch's first sample to its last [s]
  std::uint64_t samples = 0;     ///< samples in the stretch
};

/// Finds the first still stretch in a stream of IMU samples and where gravity lies in it.
/// Samples without an accelerometer are skipped; a non-finite one restarts the stretch.
class GravityAxisCheck {
 public:
  explicit GravityAxisCheck(GravityAxisParams params = {});
  void reset();
  /// Feeds one sample; does nothing more once a still stretch has been found.
  void update(const core::ImuSample& s);
  /// The first still stretch, once found; std::nullopt until then (or when there is none).
  const std::optional<GravityAxis>& result() const { return state_.found; }
  const GravityAxisParams& params() const { return params_; }

 private:
  struct Entry {
    double t_s;
    Eigen::Vector3d acc_mps2;
  };
  struct State {
    std::optional<double> first_t_s;
    std::deque<Entry> window;  ///< the stretch so far, oldest first
    SlidingExtremes norms;     ///< of |a| in `window`
    std::uint64_t pushed = 0;  ///< samples pushed into `norms`
    Eigen::Vector3d sum_acc_mps2 = Eigen::Vector3d::Zero();
    double sum_norm_mps2 = 0.0;
    std::optional<GravityAxis> found;
  };
  void restart();
  void drop_oldest();
  bool window_is_still() const;
  GravityAxis describe_window() const;

  GravityAxisParams params_;
  State state_;
};

/// The signed sensor axis ("+x" .. "-z") nearest to a non-zero direction.
std::string nearest_signed_axis(const Eigen::Vector3d& direction);

/// The angle between two non-zero vectors [deg], accurate near 0 and 180 as well.
double angle_between_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

/// The angle between the measured up direction and a signed axis such as `up_axis` [deg].
double angle_from_axis_deg(const GravityAxis& gravity, const std::string& axis);

/// Gravity further than this from `up_axis` while still means the axis is wrong [deg]. A
/// chest or belt mount leans by up to ~20 deg; the next sensor axis is 90 deg away, or 45
/// for a sensor mounted halfway between two.
constexpr double kAxesWarningAngle_deg = 30.0;

/// One line telling the user which up_axis to write, or std::nullopt when gravity lies within
/// kAxesWarningAngle_deg of `sensor.up_axis`. Says so too when forward_axis must change with
/// it, and when no sensor axis is near gravity at all (a sensor mounted tilted).
std::optional<std::string> axes_warning(const GravityAxis& gravity, const SensorParams& sensor);

/// "+y (at 12.3 s, 0.8 deg off)": the nearest axis, when from the first sample, how far off.
std::string describe_gravity_axis(const GravityAxis& gravity);

}  // namespace spinpdr::pdr
