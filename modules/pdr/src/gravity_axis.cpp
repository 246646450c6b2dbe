#include "spinpdr/pdr/gravity_axis.h"

#include <Eigen/Geometry>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "spinpdr/core/angles.h"
#include "spinpdr/core/units.h"

namespace spinpdr::pdr {
namespace {

std::string fixed(double v, int digits) {
  std::ostringstream o;
  o << std::fixed << std::setprecision(digits) << v;
  return o.str();
}

// The other four signed axes, e.g. "+x, -x, +z or -z" for 'y'.
std::string axes_perpendicular_to(char letter) {
  std::string out;
  for (char c : {'x', 'y', 'z'}) {
    if (c == letter) continue;
    if (!out.empty()) out += ", ";
    out += std::string("+") + c + ", -" + c;
  }
  const auto last_comma = out.rfind(", ");
  return out.replace(last_comma, 2, " or ");
}

}  // namespace

GravityAxisCheck::GravityAxisCheck(GravityAxisParams params) : params_(params) {}

void GravityAxisCheck::reset() {
  state_ = State{};
}

void GravityAxisCheck::restart() {
  auto& st = state_;
  st.window.clear();
  st.norms.clear();
  st.pushed = 0;
  st.sum_acc_mps2.setZero();
  st.sum_norm_mps2 = 0.0;
}

void GravityAxisCheck::drop_oldest() {
  auto& st = state_;
  st.sum_acc_mps2 -= st.window.front().acc_mps2;
  st.sum_norm_mps2 -= st.window.front().acc_mps2.norm();
  st.window.pop_front();
  st.norms.drop_before(st.pushed - st.window.size());
}

void GravityAxisCheck::update(const core::ImuSample& s) {
  auto& st = state_;
  if (st.found) return;
  if (!st.first_t_s && std::isfinite(s.t_s)) st.first_t_s = s.t_s;
  if (!s.has_acc) return;
  if (!std::isfinite(s.t_s) || !s.acc_mps2.allFinite()) {
    restart();
    return;
  }
  if (!st.window.empty()) {
    const double dt_s = s.t_s - st.window.back().t_s;
    if (dt_s < 0.0 || dt_s > params_.max_gap_s) restart();
  }
  st.window.push_back({s.t_s, s.acc_mps2});
  st.norms.push(s.acc_mps2.norm());
  ++st.pushed;
  st.sum_acc_mps2 += s.acc_mps2;
  st.sum_norm_mps2 += s.acc_mps2.norm();
  // Keep the shortest run of newest samples that still spans window_s.
  while (st.window.size() >= 2 && s.t_s - st.window[1].t_s >= params_.window_s) drop_oldest();
  if (window_is_still()) st.found = describe_window();
}

bool GravityAxisCheck::window_is_still() const {
  const auto& st = state_;
  const auto n = st.window.size();
  if (n < static_cast<std::size_t>(std::max(params_.min_samples, 1))) return false;
  if (st.window.back().t_s - st.window.front().t_s < params_.window_s) return false;
  const double mean_norm = st.sum_norm_mps2 / static_cast<double>(n);
  if (std::abs(mean_norm - core::kStandardGravity_mps2) > params_.gravity_tolerance_mps2)
    return false;
  if (st.norms.max() - mean_norm > params_.norm_spread_mps2) return false;
  if (mean_norm - st.norms.min() > params_.norm_spread_mps2) return false;
  const double coherence = st.sum_acc_mps2.norm() / st.sum_norm_mps2;
  return coherence >= std::cos(params_.direction_spread_deg / core::kRadToDeg);
}

GravityAxis GravityAxisCheck::describe_window() const {
  const auto& st = state_;
  GravityAxis g;
  g.up_sensor = st.sum_acc_mps2.normalized();
  g.samples = st.window.size();
  g.mean_norm_mps2 = st.sum_norm_mps2 / static_cast<double>(g.samples);
  g.nearest_axis = nearest_signed_axis(g.up_sensor);
  g.off_nearest_deg = angle_from_axis_deg(g, g.nearest_axis);
  g.t_s = st.window.front().t_s;
  g.since_first_s = g.t_s - st.first_t_s.value_or(g.t_s);
  g.duration_s = st.window.back().t_s - g.t_s;
  return g;
}

std::string nearest_signed_axis(const Eigen::Vector3d& direction) {
  Eigen::Index i = 0;
  direction.cwiseAbs().maxCoeff(&i);
  return std::string(direction[i] < 0.0 ? "-" : "+") + static_cast<char>('x' + i);
}

double angle_between_deg(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  // atan2 keeps its precision where acos of the dot product loses it (near 0 and 180 deg).
  return std::atan2(a.cross(b).norm(), a.dot(b)) * core::kRadToDeg;
}

double angle_from_axis_deg(const GravityAxis& gravity, const std::string& axis) {
  return angle_between_deg(gravity.up_sensor, parse_axis(axis));
}

std::optional<std::string> axes_warning(const GravityAxis& gravity, const SensorParams& sensor) {
  const double off_deg = angle_from_axis_deg(gravity, sensor.up_axis);
  if (off_deg <= kAxesWarningAngle_deg) return std::nullopt;
  const std::string measured = fixed(off_deg, 0) + " deg from up_axis = " + sensor.up_axis +
                               " while still at " + fixed(gravity.since_first_s, 1) + " s";
  if (gravity.off_nearest_deg > kAxesWarningAngle_deg) {
    // No up_axis can fix this: suggesting the nearest axis would trade one bad guess for another.
    return "gravity lies " + fixed(gravity.off_nearest_deg, 0) +
           " deg from the nearest sensor axis, " + gravity.nearest_axis + " (" + measured +
           "): no up_axis fits a sensor mounted this tilted; mount it with one axis vertical";
  }
  std::string line = "gravity lies along " + gravity.nearest_axis + " (" + measured +
                     "): write up_axis = " + gravity.nearest_axis + " in [sensor]";
  const char up_letter = gravity.nearest_axis[1];
  if (sensor.forward_axis.size() == 2 && sensor.forward_axis[1] == up_letter) {
    line += ", and a forward_axis perpendicular to it (" + axes_perpendicular_to(up_letter) +
            "; forward_axis = " + sensor.forward_axis + " is not)";
  }
  return line;
}

std::string describe_gravity_axis(const GravityAxis& gravity) {
  return gravity.nearest_axis + " (at " + fixed(gravity.since_first_s, 1) + " s, " +
         fixed(gravity.off_nearest_deg, 1) + " deg off)";
}

}  // namespace spinpdr::pdr
