#include "spinpdr/pdr/gravity_axis.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "spinpdr/config/shown_text.h"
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

std::string wrong_axis_warning(const GravityAxis& gravity, const SensorParams& sensor,
                               const std::string& measured) {
  if (gravity.off_nearest_deg > kTiltedAngle_deg) {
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

}  // namespace

GravityAxisCheck::GravityAxisCheck(GravityAxisParams params) : params_(params) {}

void GravityAxisCheck::reset() {
  state_ = State{};
}

void GravityAxisCheck::update(const core::ImuSample& s) {
  auto& st = state_;
  if (st.done || !s.has_acc || !std::isfinite(s.t_s) || !s.acc_mps2.allFinite()) return;
  if (st.block_last_s && s.t_s < *st.block_last_s) return;
  const double first_s = st.first_t_s.value_or(st.block_start_s.value_or(s.t_s));
  if (s.t_s - first_s > params_.span_s) {
    st.done = true;
    return;
  }
  if (st.block_start_s && s.t_s - *st.block_start_s >= params_.block_s) close_block();
  if (!st.block_start_s) st.block_start_s = s.t_s;
  st.block_last_s = s.t_s;
  st.block.acc_mps2 += s.acc_mps2;
  st.block.norm_mps2 += s.acc_mps2.norm();
  ++st.block.samples;
}

void GravityAxisCheck::close_block() {
  auto& st = state_;
  const auto min_samples = static_cast<std::uint64_t>(std::max(params_.min_block_samples, 1));
  if (st.block.samples >= min_samples && st.block.acc_mps2.norm() > 0.0) {
    if (!st.first_t_s) st.first_t_s = st.block_start_s;
    st.last_t_s = st.block_last_s;
    st.sum_block_up += st.block.acc_mps2.normalized();
    ++st.blocks;
    st.total.acc_mps2 += st.block.acc_mps2;
    st.total.norm_mps2 += st.block.norm_mps2;
    st.total.samples += st.block.samples;
  }
  st.block = Sums{};
  st.block_start_s.reset();
}

std::optional<GravityAxis> GravityAxisCheck::result() const {
  const auto& st = state_;
  if (st.blocks == 0 || st.total.acc_mps2.norm() <= 0.0) return std::nullopt;
  GravityAxis g;
  g.up_sensor = st.total.acc_mps2.normalized();
  g.samples = st.total.samples;
  g.blocks = st.blocks;
  g.mean_norm_mps2 = st.total.norm_mps2 / static_cast<double>(st.total.samples);
  g.nearest_axis = nearest_signed_axis(g.up_sensor);
  g.off_nearest_deg = angle_from_axis_deg(g, g.nearest_axis);
  const double coherence = std::min(1.0, st.sum_block_up.norm() / static_cast<double>(st.blocks));
  g.direction_spread_deg = std::acos(coherence) * core::kRadToDeg;
  g.t_s = *st.first_t_s;
  g.duration_s = *st.last_t_s - *st.first_t_s;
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

std::optional<std::string> axes_warning(const GravityAxis& gravity, const SensorParams& sensor,
                                        const std::vector<std::string>& level_algorithms,
                                        const std::vector<std::string>& tilt_compensated) {
  // A direction smeared over a turning sensor tells nothing about the axes.
  if (gravity.direction_spread_deg > kSteadyDirectionSpread_deg) return std::nullopt;
  const double off_deg = angle_from_axis_deg(gravity, sensor.up_axis);
  const std::string measured = fixed(off_deg, 0) + " deg from up_axis = " + sensor.up_axis +
                               " on average over the first " + fixed(gravity.duration_s, 0) + " s";
  if (off_deg > kWrongAxisAngle_deg) return wrong_axis_warning(gravity, sensor, measured);
  if (off_deg <= kTiltedAngle_deg || level_algorithms.empty()) return std::nullopt;
  const bool one = level_algorithms.size() == 1;
  return "the sensor leans " + fixed(off_deg, 0) + " deg from up_axis = " + sensor.up_axis +
         " (a phone held in the hand?): " + config::listed(level_algorithms) +
         (one ? " takes" : " take") + " its two horizontal axes as level and " +
         (one ? "its heading is" : "their headings are") + " biased by the tilt" +
         (tilt_compensated.empty() ? "" : "; " + config::listed(tilt_compensated) + " undo it");
}

std::string describe_gravity_axis(const GravityAxis& gravity) {
  return gravity.nearest_axis + " (" + fixed(gravity.off_nearest_deg, 1) + " deg off, mean over " +
         fixed(gravity.duration_s, 1) + " s)";
}

}  // namespace spinpdr::pdr
