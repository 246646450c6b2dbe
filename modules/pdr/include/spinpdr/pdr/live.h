#pragma once
#include <cstdint>
#include <deque>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "spinpdr/config/ini.h"
#include "spinpdr/pdr/fused.h"
#include "spinpdr/pdr/grid.h"
#include "spinpdr/pdr/heading.h"
#include "spinpdr/pdr/smoothed.h"

namespace spinpdr::pdr {

/// [live]: the causal twin of `smoothed`, with `gridded`'s snap as an option. Its line takes
/// [smoothed] huber_deg, drift, max_rate_hz and learn_bias_while_walking, its grid [gridded];
/// these are its own. The two defaults below were chosen leave-one-out on the six IPIN trials
/// (bench/live_loo.cpp, docs/accuracy.md): every fold chose them.
struct LiveParams {
  /// Snap straight stretches to the grid as it is learnt. Off by default: on the IPIN trials
  /// the grid voted from a walk's first corridors turns the later ones, and the closure
  /// doubles; on a simulated grid-walk with magnetic anomalies it helps.
  bool snap = false;
  double refit_s = 1.0;  ///< the line is fitted again to the field seen so far this often [s]
  /// The line's drift is fitted once the walk's field spans this long; before, its offset
  /// only. A gyro bias left after standing (0.1 deg/s) turns the heading 12 deg in two
  /// minutes, more than the field's own errors along a route (5-20 deg, correlated over a
  /// corridor); over a shorter span a slope fitted to those errors turns the heading with each
  /// corridor, and, fitted at the end of the span, the line is at its least certain [s].
  double drift_after_s = 120.0;

  static LiveParams load(const config::Ini& ini);  ///< [live]
};

/// Whether the newest of `recent` (time order) is straight by GridParams::straight_steps and
/// straight_deg, looking back only: the straight_steps before it all head within straight_deg
/// of it. False until that many steps came before it.
bool straight_so_far(const std::deque<StepHeading>& recent, const GridParams& p);

/// `live`: fused's gyro heading (bias held from walk_start_s, as smoothed's) plus an offset line
/// fitted, every refit_s, to the calibrated field's headings of the walk so far, and with a
/// grid ([live] snap), snapped to the walk's dominant directions as it learns them. Everything it
/// uses at a sample comes from the samples and steps up to it, and nothing it gave is taken back:
/// its heading is final at once (delay 0). What it gives up against `gridded` is hindsight: the
/// line at t knows only the field up to t, a straight stretch is known only from the steps
/// behind it, the grid is voted from the corridors walked so far, and between snaps the last
/// correction is held rather than interpolated to the next one.
class LiveHeading : public HeadingEstimator {
 public:
  /// Before walk_start_s its line is fitted to the field from calibration_end_s on: the
  /// calibration motion turns the sensor through every attitude, where the tilt compensation,
  /// and with it the field's heading, is not to be trusted.
  LiveHeading(const LiveParams& params, const SmoothedParams& line, const FusedParams& gyro,
              const FieldCalibration& calibration, const FieldReference& reference,
              double declination_rad, double walk_start_s, double calibration_end_s,
              std::optional<GridParams> grid = std::nullopt);
  void reset() override;
  void update(const BodySample& sample) override;
  std::optional<double> heading_rad() const override;
  /// A walking step: its heading votes for the grid when it is straight, and, within
  /// max_error_deg of a direction, turns the heading onto that direction from now on.
  void on_step(double t_s, double length_m) override;
  /// magnetic_samples, line_fits, offset_deg and drift_dps of the last line; with a grid,
  /// grid_deg, straight_steps and snapped_steps; still_s and gyro_bias_dps.
  std::vector<std::pair<std::string, double>> diagnostics() const override;

 private:
  struct State {
    explicit State(FieldOffsets f) : field(std::move(f)) {}
    FieldOffsets field;
    OffsetLine line;
    std::uint64_t line_fits = 0;
    double last_fit_t_s = -HUGE_VAL;
    double t_s = 0.0;  ///< the last sample's
    /// The samples' gyro headings since the last step, for the step's mean.
    double gyro_sum_rad = 0.0;
    std::uint64_t gyro_n = 0;
    std::deque<StepHeading> recent;     ///< gyro-only headings of the last straight_steps + 1 steps
    std::vector<StepHeading> straight;  ///< the straight steps so far (gyro-only), for the vote
    std::optional<double> grid_rad;
    double snap_rad = 0.0;  ///< the correction of the last snapped step, held
    std::size_t snapped = 0;
  };
  void fit_line(double t_s);
  std::optional<double> base_rad(double gyro_psi_rad, double t_s) const;

  LiveParams params_;
  SmoothedParams line_params_;
  std::optional<GridParams> grid_;
  double walk_start_s_;
  double calibration_end_s_;
  FieldOffsets prototype_;
  State state_;
};

}  // namespace spinpdr::pdr
