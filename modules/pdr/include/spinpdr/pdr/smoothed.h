#pragma once
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "spinpdr/config/ini.h"
#include "spinpdr/pdr/fused.h"
#include "spinpdr/pdr/grid.h"
#include "spinpdr/pdr/heading.h"

namespace spinpdr::pdr {

/// [smoothed]: the offline heading. The gyro part (gravity, gyro bias learnt while still) is
/// fused's, from [fused].
struct SmoothedParams {
  /// Residuals beyond this get Huber weights (the field's share of the fit falls as 1/r):
  /// disturbed stretches pull the line less than they would in least squares [deg].
  double huber_deg = 10.0;
  bool drift = true;  ///< fit a constant drift rate too (the gyro bias left after standing)
  /// Magnetic headings are kept at most this often for the fit: the fit's memory grows with
  /// the walk at this rate (16 bytes a sample) [Hz].
  double max_rate_hz = 10.0;
  /// smoothed's track leaves out the steps found while standing (standing_steps): those where
  /// the median peak-to-valley range of the steps within standing_window_s is under
  /// standing_ratio times the walk's median; 0 keeps every step [-] ...
  double standing_ratio = 0.4;
  double standing_window_s = 2.0;  ///< ... [s]
  /// Whether fused's bias learning (and its zero-rate update while still) goes on after the
  /// walk's start. Off: the gyro is integrated with the bias learnt before walking, so that
  /// what is left of it is one constant rate, the line's drift. A stand during the walk (a
  /// hand-held phone turning slowly) would otherwise teach a new bias, whose error is a second
  /// slope that one line cannot fit.
  bool learn_bias_while_walking = false;

  static SmoothedParams load(const config::Ini& ini);  ///< [smoothed]
};

/// The magnetic heading minus the gyro heading at one time.
struct OffsetSample {
  double t_s = 0.0;
  double offset_rad = 0.0;
};

/// offset(t) = offset_rad + drift_radps (t - t_ref_s).
struct OffsetLine {
  double offset_rad = 0.0;
  double drift_radps = 0.0;
  double t_ref_s = 0.0;
  double at(double t_s) const { return offset_rad + drift_radps * (t_s - t_ref_s); }
};

/// Fits the line to angle differences (any branch: residuals are wrapped) by iteratively
/// reweighted least squares with Huber weights at huber_rad, started from their circular mean.
/// Without `drift`, or when all samples share one time, the drift stays 0. nullopt for no
/// samples.
std::optional<OffsetLine> fit_offset_line(const OffsetSample* first, const OffsetSample* last,
                                          double huber_rad, bool drift);
inline std::optional<OffsetLine> fit_offset_line(const std::vector<OffsetSample>& samples,
                                                 double huber_rad, bool drift) {
  return fit_offset_line(samples.data(), samples.data() + samples.size(), huber_rad, drift);
}

/// What smoothed and live fit their line to: fused's gyro heading, started at the first
/// magnetic heading, and the magnetic headings minus it, kept at most max_rate_hz.
struct FieldOffsets {
  /// From hold_bias_from_s on, fused keeps the gyro bias it learnt (FusedHeading::hold_bias;
  /// HUGE_VAL: it learns all along).
  FieldOffsets(FusedHeading f, double hold_bias_from_s)
      : fused(std::move(f)), hold_bias_from_s(hold_bias_from_s) {}
  /// From SmoothedParams::learn_bias_while_walking: walk_start_s, or never.
  static double hold_from_s(const SmoothedParams& p, double walk_start_s) {
    return p.learn_bias_while_walking ? HUGE_VAL : walk_start_s;
  }
  /// Feeds the sample to fused, and keeps its magnetic heading's offset, if any, at most
  /// max_rate_hz.
  void update(const BodySample& sample, double max_rate_hz);
  /// The gyro heading since the first magnetic heading; nullopt before it.
  std::optional<double> gyro_heading_rad() const;
  /// What the line is fitted to: the offsets from the first at or after walk_start_s (the
  /// walk's field); when none comes after it, those from before_walk_from_s on (the standing
  /// spot's), or all of them when none comes after that either. Offsets are kept in time
  /// order.
  const OffsetSample* first_fitted(double walk_start_s,
                                   double before_walk_from_s = -HUGE_VAL) const;

  FusedHeading fused;  ///< for its gyro heading and its magnetic headings
  double hold_bias_from_s;
  std::uint64_t fused_mag_samples = 0;
  std::optional<double> start_rad;  ///< the first magnetic heading
  std::vector<OffsetSample> offsets;
  double last_kept_t_s = -HUGE_VAL;
};

/// `smoothed`: fused's gyro heading (bias learnt while still before walk_start_s) plus an offset
/// line fitted to the calibrated magnetometer's headings over the whole walk. A batch method: it
/// needs the end of the walk before it knows its heading. While the samples stream in,
/// heading_rad() is the gyro heading started at the first magnetic heading; after finish(), the
/// heading at t is that plus correction_rad(t). Fields of every place walked pull on one line, so a
/// disturbed start or stretch cannot steer the whole track the way it steers a filter that
/// trusts it at the time. With a grid (`gridded`), refine() then snaps the track's straight
/// stretches to the building's dominant directions (snap_to_grid).
class SmoothedHeading : public BatchHeadingEstimator {
 public:
  /// walk_start_s: from when the gyro bias is held (SmoothedParams::learn_bias_while_walking).
  SmoothedHeading(const SmoothedParams& params, const FusedParams& gyro,
                  const FieldCalibration& calibration, const FieldReference& reference,
                  double declination_rad, double walk_start_s,
                  std::optional<GridParams> grid = std::nullopt);
  void reset() override;
  void update(const BodySample& sample) override;
  std::optional<double> heading_rad() const override;
  /// Fits the line to the magnetic headings from walk_start_s on (to all of them when none
  /// comes after it).
  void finish(double walk_start_s) override;
  /// The line at t_s, plus the grid's correction after refine().
  double correction_rad(double t_s) const override;
  /// With a grid: snap_to_grid on the kept steps. Without: nothing.
  void refine(const std::vector<StepHeading>& steps) override;
  /// standing_steps with [smoothed] standing_window_s and standing_ratio.
  std::vector<bool> steps_left_out(const std::vector<StepEvent>& steps) const override;
  /// magnetic_samples (kept for the fit), offset_deg and drift_dps of the line; with a grid,
  /// grid_deg, straight_steps and snapped_steps.
  std::vector<std::pair<std::string, double>> diagnostics() const override;

 private:
  struct State {
    explicit State(FieldOffsets f) : field(std::move(f)) {}
    FieldOffsets field;
    std::optional<OffsetLine> line;
    GridSnap snap;
  };
  SmoothedParams params_;
  std::optional<GridParams> grid_;
  FieldOffsets prototype_;
  State state_;
};

}  // namespace spinpdr::pdr
