#pragma once
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "spinpdr/pdr/mounting.h"
#include "spinpdr/pdr/step_detector.h"

namespace spinpdr::pdr {

/// One step of a finished track: when, which way and how far.
struct StepHeading {
  double t_s = 0.0;
  double psi_rad = 0.0;  ///< CCW from east
  double length_m = 0.0;
};

/// A heading estimator: psi counter-clockwise from east [rad], fed body-frame samples in time
/// order. All mutable state lives in the implementation's State.
class HeadingEstimator {
 public:
  virtual ~HeadingEstimator() = default;
  virtual void reset() = 0;
  virtual void update(const BodySample& sample) = 0;
  /// nullopt until the estimator has an estimate.
  virtual std::optional<double> heading_rad() const = 0;
  /// The full attitude where the estimator keeps one (its own convention, documented there).
  virtual std::optional<Eigen::Quaterniond> attitude() const { return std::nullopt; }
  /// Rotates a relative (gyro-only) estimator so that its heading is now psi_rad; estimators
  /// with an absolute reference ignore it.
  virtual void align_heading(double /*psi_rad*/) {}
  /// True for estimators whose heading is relative until align_heading() (gyro only).
  virtual bool relative() const { return false; }
  /// A walking step was detected at t_s, length_m long by the step-length model: estimators
  /// that learn from the walk's steps (`live`) hear of each one after the samples up to it.
  /// Most ignore it.
  virtual void on_step(double /*t_s*/, double /*length_m*/) {}
  /// What the estimator counted that a user should see (metrics.json "diagnostics"), as
  /// name and value pairs; empty for most.
  virtual std::vector<std::pair<std::string, double>> diagnostics() const { return {}; }
};

/// An estimator that knows its heading only once it has seen the whole walk: heading_rad() is
/// provisional while the samples stream in, and after finish() the heading at t_s is the
/// provisional one of then plus correction_rad(t_s).
class BatchHeadingEstimator : public HeadingEstimator {
 public:
  virtual void finish(double walk_start_s) = 0;
  virtual double correction_rad(double t_s) const = 0;
  /// Which of the walk's steps its rebuilt track leaves out (one flag a step; none by default).
  virtual std::vector<bool> steps_left_out(const std::vector<StepEvent>& steps) const {
    return std::vector<bool>(steps.size(), false);
  }
  /// After finish(), it may correct its heading further from the headings (provisional plus
  /// correction_rad) and lengths of the steps its track keeps; correction_rad includes that
  /// from then on. By default it does not.
  virtual void refine(const std::vector<StepHeading>& /*steps*/) {}
};

/// The paper's eq. 4 for a body frame x forward, y left, z up: a level sensor facing psi sees
/// the horizontal field H (sin D, cos D) (east, north) as m_forward = H sin(psi + D),
/// m_left = H cos(psi + D), so psi = atan2(m_forward, m_left) - D.
double heading_from_field_rad(double m_forward, double m_left, double declination_rad);

/// An affine map of the two horizontal field components (forward, left): h = M (raw - centre).
struct HorizontalCalibration {
  Eigen::Matrix2d matrix = Eigen::Matrix2d::Identity();
  Eigen::Vector2d centre_uT = Eigen::Vector2d::Zero();
  Eigen::Vector2d apply(const Eigen::Vector2d& raw_uT) const {
    return matrix * (raw_uT - centre_uT);
  }
};

/// Heading straight from the horizontal magnetometer components, through a calibration: the
/// paper's method (`spincal`) with the spin's ellipse fit, or the raw field (`magnetic`) with
/// the identity.
class MagneticHeading : public HeadingEstimator {
 public:
  MagneticHeading(const HorizontalCalibration& calibration, double declination_rad);
  void reset() override { state_ = State{}; }
  void update(const BodySample& sample) override;
  std::optional<double> heading_rad() const override { return state_.heading_rad; }

 private:
  struct State {
    std::optional<double> heading_rad;
  };
  HorizontalCalibration calibration_;
  double declination_rad_;
  State state_;
};

}  // namespace spinpdr::pdr
