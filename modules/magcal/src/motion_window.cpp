#include "spinpdr/magcal/motion_window.h"

#include <Eigen/Geometry>
#include <algorithm>

namespace spinpdr::magcal {

std::optional<MotionWindow> detect_motion_window(const std::vector<double>& t,
                                                 const std::vector<double>& rate, double min_rate,
                                                 double smoothing_s, double max_gap_s,
                                                 double min_duration_s) {
  const std::size_t n = std::min(t.size(), rate.size());
  std::vector<double> prefix(n + 1, 0.0);
  for (std::size_t i = 0; i < n; ++i) prefix[i + 1] = prefix[i] + rate[i];
  std::optional<MotionWindow> w;
  std::size_t lo = 0, hi = 0;  // the centred averaging window [lo, hi) of sample i
  for (std::size_t i = 0; i < n; ++i) {
    while (lo < i && t[lo] < t[i] - 0.5 * smoothing_s) ++lo;
    while (hi < n && t[hi] <= t[i] + 0.5 * smoothing_s) ++hi;
    const double mean = (prefix[hi] - prefix[lo]) / static_cast<double>(hi - lo);
    if (mean <= min_rate) continue;
    if (w && t[i] - w->end_s > max_gap_s) {
      if (w->end_s - w->start_s >= min_duration_s) return w;  // the first long one is ours
      w.reset();                                              // a quick turn, not a calibration
    }
    if (!w) w = MotionWindow{i, i + 1, t[i], t[i]};
    w->end_index = i + 1;
    w->end_s = t[i];
  }
  if (w && w->end_s - w->start_s >= min_duration_s) return w;
  return std::nullopt;
}

double unexplained_field_change_uT(const Eigen::Vector3d& h0, const Eigen::Vector3d& h1,
                                   const Eigen::Vector3d& w0, const Eigen::Vector3d& w1,
                                   double dt) {
  const Eigen::Vector3d turn = 0.5 * (w0 + w1) * dt;
  return (h1 - (h0 - turn.cross(h0))).norm();
}

std::optional<std::size_t> last_field_jump(const std::vector<double>& t,
                                           const std::vector<Eigen::Vector3d>& gyr,
                                           const std::vector<Eigen::Vector3d>& field,
                                           std::size_t first, std::size_t end, double jump_uT) {
  end = std::min({end, t.size(), gyr.size(), field.size()});
  std::optional<std::size_t> last;
  for (std::size_t i = std::max<std::size_t>(first, 1); i < end; ++i)
    if (unexplained_field_change_uT(field[i - 1], field[i], gyr[i - 1], gyr[i], t[i] - t[i - 1]) >
        jump_uT)
      last = i;
  return last;
}

}  // namespace spinpdr::magcal
