#pragma once
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <optional>
#include <utility>

#include "spinpdr/config/ini.h"
#include "spinpdr/pdr/heading.h"
#include "spinpdr/pdr/spincal3d.h"
#include "spinpdr/pdr/turn_check.h"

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
  /// (pct/100 |w|)^2 [rad^2/s]). |w| counts the sway of every step: at 10 % the filter
  /// followed the magnetometer within half a second while walking, anomalies included.
  double rate_noise_pct = 2.0;
  /// An accepted field also has to agree with the prediction: innovation within this many
  /// standard deviations (sqrt(P + R)) [-]. 0: no innovation gate.
  double innovation_gate_sigma = 3.0;
  /// A field that passes the norm and dip gate but fails the innovation gate for this long in
  /// all (since the last accepted one) restarts the filter from it: the gyro heading went
  /// wrong (through a tumble, or while the field was disturbed) and the magnetometer is
  /// right again [s].
  double reacquire_s = 5.0;
  /// The turn gate (TurnConsistency): the magnetic heading's turn is compared with the
  /// gyro's over this window [s]; 0: no turn gate ...
  double turn_window_s = 2.0;
  /// ... and the field is disturbed where the two differ by more than this [deg] ...
  double max_turn_mismatch_deg = 6.0;
  double turn_smoothing_s = 0.25;  ///< ... after a low-pass of this time constant [s].
  /// A field corrects the heading only if no mismatch was seen within this long before or
  /// after it: anomalies turn the field gradually, and their flanks pass the window. So the
  /// corrections come this late, carried forward by the gyro's turn since [s].
  double turn_holdoff_s = 1.0;
  double still_window_s = 1.0;       ///< stillness is judged over this long [s] ...
  double still_acc_std_mps2 = 0.15;  ///< ... from the standard deviation of |a| [m/s^2]
  double still_gyr_std_dps = 3.0;    ///< ... and of every gyro axis [deg/s] ...
  /// ... and a mean rate below this [deg/s]: a steady turn has no spread either. Above the
  /// biases of real phones (3-7 deg/s after a reboot).
  double still_max_rate_dps = 10.0;
  /// The bias is the mean of the still samples until they span this long, then their
  /// low-pass with this time constant, which follows a bias that wanders [s].
  double bias_tau_s = 2.0;

  static FusedParams load(const config::Ini& ini);  ///< [fused]
};

/// The gate: norm and dip within the allowed deviations of the reference.
bool field_undisturbed(double norm_uT, double dip_rad, const FieldReference& reference,
                       const FusedParams& params);

/// Stillness from the spread of |a| and of each gyro axis over a sliding window.
class StillnessDetector {
 public:
  StillnessDetector(double window_s, double acc_std_mps2, double gyr_std_radps,
                    double max_rate_radps);
  void reset() { state_ = State{}; }
  /// Adds a sample; true when the last window_s (at least 90% covered) was still.
  bool update(double t_s, const Eigen::Vector3d& acc_mps2, const Eigen::Vector3d& gyr_radps);
  /// The gyro reading half a window before the newest sample (the window must not be empty).
  /// The newest sample of a still window can be the first of a smooth start (its rate still
  /// within the allowed spread); once a window is still, the one in its middle has stillness
  /// half a window on both sides, so the bias is learnt from it.
  const Eigen::Vector3d& centre_gyr_radps() const;

 private:
  struct Sample {
    double t_s;
    double acc_norm_mps2;
    Eigen::Vector3d gyr_radps;
  };
  struct State {
    std::deque<Sample> samples;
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
/// Whether correct_heading would accept the measurement.
bool within_gate(const HeadingFilterState& s, double measured_rad, double r_rad2,
                 double gate_sigma);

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
  /// From now on the gyro is integrated with the bias learnt so far: no more bias learning,
  /// and no zero-rate update while still. For SmoothedHeading, whose line takes the bias left.
  void hold_bias() { state_.bias_held = true; }
  /// Whether the last magnetometer sample passed the norm and dip gate / whether the last one
  /// processed (turn_holdoff_s late) corrected the heading.
  bool last_field_undisturbed() const { return state_.last_undisturbed; }
  bool last_field_used() const { return state_.last_used; }
  double heading_std_rad() const;
  /// The bias-corrected gyro's heading change since the first sample, unwrapped [rad].
  double gyro_psi_rad() const { return state_.gyro_psi_rad; }
  /// How many magnetometer samples gave a heading, and the last of those headings [rad].
  std::uint64_t magnetic_samples() const { return state_.mag_samples; }
  double last_magnetic_rad() const { return state_.last_magnetic_rad; }
  /// How many of those passed the turn gate (their turn within max_turn_mismatch_deg of the
  /// gyro's over turn_window_s).
  std::uint64_t turn_ok_samples() const { return state_.mag_turn_ok; }
  /// mag_samples, mag_undisturbed_pct (passed the norm and dip gate), mag_turn_ok_pct (passed
  /// the turn gate), mag_used_pct (corrected the heading), still_s (time spent learning the gyro
  /// bias) and the bias learnt [deg/s].
  std::vector<std::pair<std::string, double>> diagnostics() const override;

 private:
  /// A magnetic heading waiting out turn_holdoff_s.
  struct Pending {
    double t_s;
    double psi_rad;
    double gyro_psi_rad;  ///< State::gyro_psi_rad at t_s
    bool undisturbed;     ///< passed the norm and dip gate
  };
  struct State {
    State(GravityFilter g, StillnessDetector d, TurnConsistency c)
        : gravity(g), stillness(std::move(d)), turn(std::move(c)) {}
    GravityFilter gravity;
    StillnessDetector stillness;
    TurnConsistency turn;
    std::optional<HeadingFilterState> filter;
    double gyro_psi_rad = 0.0;  ///< the gyro's heading change since the start, unwrapped
    std::deque<Pending> pending;
    double last_mismatch_t_s = -HUGE_VAL;  ///< the last field that failed the turn gate
    Eigen::Vector3d bias_radps = Eigen::Vector3d::Zero();
    bool have_t = false;
    double last_t_s = 0.0;
    double last_processed_t_s = 0.0;
    double rejected_s = 0.0;  ///< undisturbed but innovation-rejected time since an acceptance
    bool last_undisturbed = false, last_used = false;
    std::uint64_t mag_samples = 0, mag_undisturbed = 0, mag_turn_ok = 0, mag_used = 0;
    double still_s = 0.0;
    double last_magnetic_rad = 0.0;
    bool bias_held = false;  ///< hold_bias()
  };
  State initial_state() const;
  void correct(const BodySample& s, const Eigen::Vector3d& up);
  void process(const Pending& p);

  FusedParams params_;
  FieldCalibration calibration_;
  FieldReference reference_;
  double declination_rad_;
  State state_;
};

}  // namespace spinpdr::pdr
