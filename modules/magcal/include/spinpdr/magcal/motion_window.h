#pragma once
#include <cstddef>
#include <optional>
#include <vector>

#include <Eigen/Core>

namespace spinpdr::magcal {

/// A calibration motion that is not a flat spin (a phone turned in all directions): samples
/// [first_index, end_index) of the series given, times as given [s].
struct MotionWindow {
  std::size_t first_index = 0;
  std::size_t end_index = 0;  ///< one past the last sample
  double start_s = 0.0, end_s = 0.0;
};

/// The first stretch where the centred moving average (smoothing_s long) of the rotation
/// rate's norm exceeds min_rate_radps, ended by max_gap_s below it, that lasts at least
/// min_duration_s (shorter ones are turns, not calibrations). `t_s` increasing, the same length
/// as `rate_norm_radps`. nullopt when there is none.
std::optional<MotionWindow> detect_motion_window(const std::vector<double>& t_s,
                                                 const std::vector<double>& rate_norm_radps,
                                                 double min_rate_radps, double smoothing_s,
                                                 double max_gap_s, double min_duration_s);

/// The change of the field from one sample to the next that the rotation does not explain
/// [uT]: a fixed field seen from a body turning at w changes by -w x h dt, so
/// |h1 - (h0 - w dt x h0)| (w the mean of the two rates). A jump of the sensor's own offset
/// (Android re-calibrating its magnetometer) shows as a large value.
double unexplained_field_change_uT(const Eigen::Vector3d& h0_uT, const Eigen::Vector3d& h1_uT,
                                   const Eigen::Vector3d& w0_radps, const Eigen::Vector3d& w1_radps,
                                   double dt_s);

/// The index of the last sample in [first, end) whose unexplained change from the previous
/// sample exceeds jump_uT; nullopt when there is none. All series of one length.
std::optional<std::size_t> last_field_jump(const std::vector<double>& t_s,
                                           const std::vector<Eigen::Vector3d>& gyr_radps,
                                           const std::vector<Eigen::Vector3d>& field_uT,
                                           std::size_t first, std::size_t end, double jump_uT);

}  // namespace spinpdr::magcal
