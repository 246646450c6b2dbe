#pragma once
#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <deque>
#include <optional>
#include <utility>

#include "spinpdr/config/ini.h"
#include "spinpdr/pdr/heading.h"
#include "spinpdr/pdr/spincal3d.h"

namespace spinpdr::pdr {

/// [fused]: gyro heading corrected by the calibrated, tilt-compensated magnetometer in a
/// one-state Kalman filter, with the magnetometer gated off where the field's norm or dip
/// leaves its calibration values, and the gyro bias learnt whenever the sensor stands still.
struct FusedParams {
  double gravity_tau_s = 1.0;  ///< gravity low-pass, as [spincal3d] gravity_tau_s [s]
  /// The disturbance gate: |h| within this share of the calibration's norm [%] ...
  double max_norm_deviation_pct = 10.0;
  double max_dip_deviation_deg = 10.0;  ///< ... and the dip within this of its value [deg]
  double mag_noise_deg = 20.0;          ///< standard deviation of one magnetic heading [deg]
  /// Heading random walk of the bias-corrected gyro [deg/sqrt(s)]: what remains of the bias
  /// between still periods.
  double heading_noise_deg_per_sqrt_s = 0.3;
  /// Further heading variance per rotation: gyro scale, axis and tilt errors make the
  /// integrated angle wrong by this share of the rotation rate [%] (variance rate
  /// (pct/100 |w|)^2 [rad^2/s]).
  double rate_noise_pct = 10.0;
  /// An accepted field also has to agree with the prediction: innovation within this many
  /// standard deviations (sqrt(P + R)) [-]. 0: no innovation gate.
  double innovation_gate_sigma = 3.0;
  /// A field that passes the norm and dip gate but fails the innovation gate for this long in
  /// all (since the last accepted one) restarts the filter from it: the gyro heading went
  /// wrong (through a tumble, or while the field was disturbed) and the magnetometer is
  /// right again [s].
  double reacquire_s = 5.0;
  double still_window_s = 1.0;       ///< stillness is judged over this long [s] ...
  double still_acc_std_mps2 = 0.15;  ///< ... from the standard deviation of |a| [m/s^2]
  double still_gyr_std_dps = 3.0;    ///< ... and of every gyro axis [deg/s] ...
  /// ... and a mean rate below this [deg/s]: a steady turn has no spread either. Above the
  /// biases of real phones (3-7 deg/s after a reboot).
  double still_max_rate_dps = 10.0;
  double bias_tau_s = 2.0;  ///< time constant of the bias average while still [s]

  static FusedParams load(const config::Ini& ini);  ///< [fused]
};

/// The gate: norm and dip within the allowed deviations of the reference.
bool field_undisturbed(double norm_uT, double dip_rad, const FieldReference& reference,
                       const FusedParams& params);

/// The largest and the smallest of a sliding window of values (monotonic queues: O(1)
/// amortised a value). Values are numbered from 0 in the order pushed.
class SlidingExtremes {
 public:
  void push(double value);
  /// Forgets the values numbered below `first`.
  void drop_before(std::uint64_t first);
  /// Of the values pushed and not dropped; the window must not be empty.
  double max() const { return max_.front().second; }
  double min() const { return min_.front().second; }
  void clear() { *this = SlidingExtremes{}; }

 private:
  std::uint64_t pushed_ = 0;
  std::deque<std::pair<std::uint64_t, double>> max_, min_;  ///< (number, value)
};

/// Stillness from the spread of |a| and of each gyro axis over a sliding window.
class StillnessDetector {
 public:
  StillnessDetector(double window_s, double acc_std_mps2, double gyr_std_radps,
                    double max_rate_radps);
  void reset() { state_ = State{}; }
  /// Adds a sample; true when the last window_s (at least 90% covered) was still.
  bool update(double t_s, const Eigen::Vector3d& acc_mps2, const Eigen::Vector3d& gyr_radps);

 private:
  struct Sample {
    double t_s;
    double acc_norm_mps2;
    Eigen::Vector3d gyr_radps;
  };
  struct State {
    std::deque<Sample> samples;
    std::uint64_t pushed = 0;  ///< samples added since the reset
    /// The range of |a| and of each gyro axis over `samples`: most windows fail on it
    /// without the two exact passes.
    std::array<SlidingExtremes, 4> extremes;
  };
  /// False when the ranges alone show that some sample lies beyond 3 allowed deviations.
  bool may_be_still() const;
  double window_s_, acc_std_mps2_, gyr_std_radps_, max_rate_radps_;
  State state_;
};

/// A one-state Kalman filter on the heading: predict with a rate, correct with a measured
/// heading (innovations wrapped to (-pi, pi]).
struct HeadingFilterState {
  double psi_rad = 0.0;
  double variance_rad2 = 0.0;
};
void predict_heading(HeadingFilterState& s, double rate_radps, double dt_s, double q_rad2_per_s);
/// Returns false (and leaves s alone) when the innovation exceeds gate_sigma standard
/// deviations; gate_sigma 0 accepts every measurement.
bool correct_heading(HeadingFilterState& s, double measured_rad, double r_rad2, double gate_sigma);

/// `fused`: see FusedParams. Before the first magnetic heading there is no estimate; the first
/// one starts the filter with an unknown heading (variance pi^2), so that the first accepted
/// field sets it.
class FusedHeading : public HeadingEstimator {
 public:
  FusedHeading(const FusedParams& params, const FieldCalibration& calibration,
               const FieldReference& reference, double declination_rad);
  void reset() override;
  void update(const BodySample& sample) override;
  std::optional<double> heading_rad() const override;

  /// The gyro bias learnt while still, body frame [rad/s].
  const Eigen::Vector3d& gyro_bias_radps() const { return state_.bias_radps; }
  /// Whether the last magnetometer sample passed the disturbance gate / corrected the heading.
  bool last_field_undisturbed() const { return state_.last_undisturbed; }
  bool last_field_used() const { return state_.last_used; }
  double heading_std_rad() const;
  /// mag_samples, mag_undisturbed_pct (passed the norm and dip gate), mag_used_pct (corrected
  /// the heading), still_s (time spent learning the gyro bias) and the bias learnt [deg/s].
  std::vector<std::pair<std::string, double>> diagnostics() const override;

 private:
  struct State {
    State(GravityFilter g, StillnessDetector d) : gravity(g), stillness(std::move(d)) {}
    GravityFilter gravity;
    StillnessDetector stillness;
    std::optional<HeadingFilterState> filter;
    Eigen::Vector3d bias_radps = Eigen::Vector3d::Zero();
    bool have_t = false;
    double last_t_s = 0.0;
    double last_mag_t_s = 0.0;
    double rejected_s = 0.0;  ///< undisturbed but innovation-rejected time since an acceptance
    bool last_undisturbed = false, last_used = false;
    std::uint64_t mag_samples = 0, mag_undisturbed = 0, mag_used = 0;
    double still_s = 0.0;
  };
  State initial_state() const;
  void correct(const BodySample& s, const Eigen::Vector3d& up);

  FusedParams params_;
  FieldCalibration calibration_;
  FieldReference reference_;
  double declination_rad_;
  State state_;
};

}  // namespace spinpdr::pdr
