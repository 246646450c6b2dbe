#pragma once
#include <optional>
#include <string>

#include "spinpdr/config/ini.h"
#include "spinpdr/pdr/angles.h"
#include "spinpdr/pdr/gyro_heading.h"

namespace spinpdr::pdr {

/// [heuristic]: heuristic drift elimination (Borenstein, Ojeda & Kwanmuang, J. Navigation 2009)
/// on the rotation-vector gyro heading. Buildings are walked along a few dominant directions:
/// while the walk is straight, the heading is pulled towards the nearest of them, and the pull
/// is integrated into a drift-rate estimate.
struct HeuristicParams {
  int directions = 4;                   ///< dominant directions: 4 (every 90 deg) or 8 (45 deg)
  std::string grid_deg = "auto";        ///< their orientation, CCW from east [deg], or "auto": the
                                        ///< first straight stretch's heading
  double block_s = 1.0;                 ///< heading averaged over blocks this long (a stride)
  double straight_threshold_deg = 4.0;  ///< straight: consecutive block means closer than this
  double max_error_deg = 15.0;          ///< farther from every dominant direction: a real diagonal
  double gain = 0.2;                    ///< share of the error removed per straight block [-]
  double rate_gain = 0.02;  ///< share of the error fed into the drift rate, per block [1/s]

  static HeuristicParams load(const config::Ini& ini);
};

class HeuristicHeading : public HeadingEstimator {
 public:
  explicit HeuristicHeading(const HeuristicParams& params);
  void reset() override;
  void update(const BodySample& s) override;
  std::optional<double> heading_rad() const override;
  void align_heading(double psi_rad) override;
  bool relative() const override { return true; }

 private:
  void end_block(double t_s);
  struct State {
    RotationVectorHeading gyro;
    /// gyro.heading_rad() as of its last change: asked for twice a sample otherwise.
    std::optional<double> gyro_heading_rad;
    double correction_rad = 0.0;    ///< subtracted from the gyro heading
    double drift_rate_radps = 0.0;  ///< added to the correction every second
    double last_t_s = 0.0;
    bool have_t = false;
    CircularMean block;
    double block_start_s = 0.0;
    std::optional<double> previous_block_rad;
    std::optional<double> grid_rad;
  };
  HeuristicParams params_;
  State state_;
};

}  // namespace spinpdr::pdr
