#pragma once
#include <Eigen/Core>
#include <optional>
#include <string>

#include "spinpdr/config/ini.h"
#include "spinpdr/pdr/heading.h"

namespace spinpdr::pdr {

/// A 3-D hard- and soft-iron calibration of the body-frame field: h = W (raw - c) [uT].
struct FieldCalibration {
  Eigen::Matrix3d soft_iron = Eigen::Matrix3d::Identity();  ///< W [-]
  Eigen::Vector3d centre_uT = Eigen::Vector3d::Zero();      ///< c, the hard-iron offset [uT]
  /// Only the two horizontal body axes are calibrated (a flat spin): the heading then comes
  /// from them as in the paper (heading_from_field_rad), without tilt compensation, which
  /// would need the vertical axis too. A constant lean is absorbed in the centre.
  bool horizontal_only = false;
  Eigen::Vector3d apply(const Eigen::Vector3d& raw_uT) const {
    return soft_iron * (raw_uT - centre_uT);
  }
};

/// The undisturbed field where it was calibrated, for the disturbance gate of `fused`.
struct FieldReference {
  double norm_uT = 0.0;  ///< |h| [uT]
  double dip_rad = 0.0;  ///< angle below the horizontal, positive downwards [rad]
};

/// The weight of a new sample in a first-order low-pass of time constant tau_s after dt_s:
/// 1 - exp(-dt/tau), so that irregular sampling (the A5 phone's 40-60 ms gaps) is handled.
double lowpass_weight(double dt_s, double tau_s);

/// Gravity from the low-passed accelerometer: at walking frequencies the body's accelerations
/// average out, the specific force of gravity stays. Body frame.
class GravityFilter {
 public:
  explicit GravityFilter(double tau_s) : tau_s_(tau_s) {}
  void reset() { state_ = State{}; }
  void update(double t_s, const Eigen::Vector3d& acc_mps2);
  /// The unit up direction in the body frame; nullopt before the first sample.
  std::optional<Eigen::Vector3d> up() const;

 private:
  struct State {
    bool primed = false;
    double last_t_s = 0.0;
    Eigen::Vector3d acc_mps2 = Eigen::Vector3d::Zero();
  };
  double tau_s_;
  State state_;
};

/// Heading of the body's forward axis (x) from a calibrated field and the up direction, both
/// in the body frame: the field's part perpendicular to up gives north, forward projected on
/// the horizontal plane gives the direction; the same ENU convention as heading_from_field_rad
/// (psi CCW from east, declination east of north positive). nullopt when forward is (nearly)
/// vertical or the field is (nearly) vertical.
std::optional<double> tilt_compensated_heading_rad(const Eigen::Vector3d& field_uT,
                                                   const Eigen::Vector3d& up,
                                                   double declination_rad);

/// The heading a calibration supports: tilt-compensated, or for a horizontal-only one the
/// paper's formula on the calibrated forward and left components.
std::optional<double> calibrated_heading_rad(const FieldCalibration& calibration,
                                             const Eigen::Vector3d& calibrated_uT,
                                             const Eigen::Vector3d& up, double declination_rad);

/// The field's dip: its angle below the plane perpendicular to `up` [rad], positive when it
/// points downwards (the northern hemisphere). 0 for a zero field.
double dip_angle_rad(const Eigen::Vector3d& field_uT, const Eigen::Vector3d& up);

/// Which samples the 3-D calibration fits (Spincal3dParams::window).
enum class FieldWindow { automatic, spin, motion, before_walk };
const std::string& to_string(FieldWindow window);  ///< "auto" | "spin" | "motion" | "before_walk"
/// What the 3-D calibration falls back to without a fit (Spincal3dParams::fallback).
enum class FieldFallback { automatic, none, factory };
const std::string& to_string(FieldFallback fallback);  ///< "auto" | "none" | "factory"

/// [spincal3d]: the 3-D ellipsoid calibration (its window is chosen in the pipeline's first
/// pass from these keys) and the tilt-compensated heading.
struct Spincal3dParams {
  /// Time constant of the gravity low-pass [s]: long against a stride (0.5 s), short against a
  /// change of how the phone is held.
  double gravity_tau_s = 1.0;
  /// Which samples calibrate: auto ([spin_calibration] start_s/end_s when set, else the spin
  /// when one is found, else the calibration motion, else the samples before walking), or one
  /// of spin | motion | before_walk.
  FieldWindow window = FieldWindow::automatic;
  /// The calibration motion: the first stretch where the smoothed rotation rate |w| exceeds
  /// this [deg/s] (a tumble of the phone turns at 200-400 deg/s, walking at 20-50 deg/s).
  double motion_rate_dps = 60.0;
  double motion_smoothing_s = 1.0;  ///< centred moving average of |w| [s]
  double motion_gap_s = 5.0;  ///< the stretch ends after this long below the rate (a pause) [s]
  double motion_min_duration_s = 5.0;  ///< shorter stretches are walking turns [s]
  /// An Android re-calibration: a field change between two samples that the rotation does not
  /// explain by more than this [uT]. The fit uses the samples after the last one.
  double jump_uT = 20.0;
  double jump_skip_s = 0.5;  ///< and skips this long after it [s]
  /// Of the ellipsoid fit: a radial residual above this share of the radius is an error [%].
  double max_residual_pct = 10.0;
  double min_thickness_ratio = 0.1;  ///< flatter point sets are planar: no 3-D fit [-]
  /// When no fit is possible, or the fit is poor (a walk with no calibration motion, a
  /// disturbed one): auto takes, of the sensor's own calibration (Xsens units, an Android
  /// MAGN stream, as they come) and the rejected fit, the one whose field norm is the
  /// steadier while walking (a calibrated field's norm does not change as the sensor turns),
  /// with a warning; factory always takes the sensor's own; none gives no calibration
  /// (spincal3d, fused, smoothed and gridded cannot run). The gate's reference then comes from
  /// the samples before walking.
  FieldFallback fallback = FieldFallback::automatic;

  static Spincal3dParams load(const config::Ini& ini);  ///< [spincal3d]
};

/// `spincal3d`: the 3-D calibrated field, tilt-compensated with gravity from the low-passed
/// accelerometer. Absolute, like spincal, but right when the sensor is not level.
class TiltCompensatedHeading : public HeadingEstimator {
 public:
  TiltCompensatedHeading(const Spincal3dParams& params, const FieldCalibration& calibration,
                         double declination_rad);
  void reset() override { state_ = State{GravityFilter(params_.gravity_tau_s), std::nullopt}; }
  void update(const BodySample& sample) override;
  std::optional<double> heading_rad() const override { return state_.heading_rad; }

 private:
  struct State {
    GravityFilter gravity;
    std::optional<double> heading_rad;
  };
  Spincal3dParams params_;
  FieldCalibration calibration_;
  double declination_rad_;
  State state_;
};

}  // namespace spinpdr::pdr
