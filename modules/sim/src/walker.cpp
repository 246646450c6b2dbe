#include "spinpdr/sim/walker.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "spinpdr/core/angles.h"
#include "spinpdr/core/units.h"

namespace spinpdr::sim {

Eigen::Vector3d signed_axis(const std::string& name) {
  if (name.size() == 2 && (name[0] == '+' || name[0] == '-')) {
    const double sign = name[0] == '+' ? 1.0 : -1.0;
    if (name[1] == 'x') return sign * Eigen::Vector3d::UnitX();
    if (name[1] == 'y') return sign * Eigen::Vector3d::UnitY();
    if (name[1] == 'z') return sign * Eigen::Vector3d::UnitZ();
  }
  throw std::invalid_argument("'" + name + "' is not one of +x, -x, +y, -y, +z, -z");
}

Eigen::Matrix3d sensor_to_torso(const SensorParams& sensor) {
  const Eigen::Vector3d up = signed_axis(sensor.up_axis);
  const Eigen::Vector3d fwd = signed_axis(sensor.forward_axis);
  if (up.dot(fwd) != 0.0)
    throw std::invalid_argument("up_axis " + sensor.up_axis + " and forward_axis " +
                                sensor.forward_axis + " are not perpendicular");
  const Eigen::Vector3d left = up.cross(fwd);
  // Rows: the torso's forward, left and up axes written in sensor coordinates.
  Eigen::Matrix3d torso_from_sensor;
  torso_from_sensor.row(0) = fwd.transpose();
  torso_from_sensor.row(1) = left.transpose();
  torso_from_sensor.row(2) = up.transpose();
  const Eigen::Matrix3d yaw =
      Eigen::AngleAxisd(sensor.mounting_yaw_deg * core::kDegToRad, Eigen::Vector3d::UnitZ())
          .toRotationMatrix();
  return yaw * torso_from_sensor;
}

double longest_step_m(const SmoothPath& path, double s_m, double budget_rad) {
  constexpr double kCap_m = 3.0;  // longer than any drawn step (1.5 x the mean, at most 1.5 m)
  // The product grows with the length, so bisection finds the longest that fits.
  const auto fits = [&](double l) {
    return l * path.max_curvature_1pm(s_m, s_m + l) <= budget_rad;
  };
  if (fits(kCap_m)) return kCap_m;
  double lo = 0.0, hi = kCap_m;
  for (int k = 0; k < 40; ++k) {
    const double mid = 0.5 * (lo + hi);
    (fits(mid) ? lo : hi) = mid;
  }
  return lo;
}

Walker::Walker(SmoothPath path, const WalkerParams& walker, const SpinParams& spin,
               const SensorParams& sensor, const TimelineParams& timeline, Rng& gait_rng)
    : path_(std::move(path)),
      walker_(walker),
      sensor_(sensor),
      timeline_(timeline),
      spin_(spin, timeline.start_time_s + timeline.stand_before_spin_s),
      sensor_to_torso_(sensor_to_torso(sensor)) {
  const int n = std::max(1, timeline.walking_bouts);
  double t = spin_.end_s() + timeline.stand_after_spin_s;
  const double budget_rad = walker.max_turn_rate_dps * core::kDegToRad * walker.step_period_s;
  for (int k = 0; k < n; ++k) {
    const double s0 = k * path_.length_m() / n;
    StepBound bound;
    if (budget_rad > 0.0)
      bound = [&, s0](double s) { return longest_step_m(path_, s0 + s, budget_rad); };
    bouts_.emplace_back(walker, t, path_.length_m() / n, gait_rng, bound);
    t = bouts_.back().end_s() + timeline.stand_between_bouts_s;
  }
  pivot_height_m_ = sensor.height_m - sensor.lever_arm_m.z();
}

GaitMotion Walker::gait_at(double t_s) const {
  GaitMotion sum = bouts_.front().at(t_s);
  for (std::size_t k = 1; k < bouts_.size(); ++k) {
    const GaitMotion g = bouts_[k].at(t_s);
    sum.s_m = sum.s_m + g.s_m;
    sum.vertical_m = sum.vertical_m + g.vertical_m;
    sum.lateral_m = sum.lateral_m + g.lateral_m;
    sum.yaw_rad = sum.yaw_rad + g.yaw_rad;
    sum.pitch_rad = sum.pitch_rad + g.pitch_rad;
    sum.roll_rad = sum.roll_rad + g.roll_rad;
  }
  return sum;
}

std::vector<GaitStep> Walker::steps() const {
  std::vector<GaitStep> out;
  for (const auto& b : bouts_) out.insert(out.end(), b.steps().begin(), b.steps().end());
  return out;
}

double Walker::walk_distance_m() const {
  double d = 0.0;
  for (const auto& b : bouts_) d += b.distance_m();
  return d;
}

SensorState Walker::sensor_at(double t_s) const {
  const GaitMotion g = gait_at(t_s);
  const SpinMotion sp = spin_.at(t_s);
  const PathPoint pp = path_.at(g.s_m.v);
  const ScalarJet& s = g.s_m;
  // Path heading and position as jets in time (chain rule through s(t)).
  const ScalarJet psi{pp.psi_rad, pp.kappa_1pm * s.d,
                      pp.dkappa_1pm2 * s.d * s.d + pp.kappa_1pm * s.dd};
  const Eigen::Vector3d tangent(std::cos(pp.psi_rad), std::sin(pp.psi_rad), 0.0);
  const Eigen::Vector3d normal(-tangent.y(), tangent.x(), 0.0);
  VectorJet pivot{Eigen::Vector3d(pp.p_m.x(), pp.p_m.y(), pivot_height_m_), s.d * tangent,
                  pp.kappa_1pm * s.d * s.d * normal + s.dd * tangent};
  const ScalarJet nx = constant_jet(0.0) - sin(psi), ny = cos(psi);
  pivot = pivot + g.lateral_m * VectorJet{Eigen::Vector3d(nx.v, ny.v, 0.0),
                                          Eigen::Vector3d(nx.d, ny.d, 0.0),
                                          Eigen::Vector3d(nx.dd, ny.dd, 0.0)};
  pivot = pivot + (g.vertical_m + sp.vertical_m) * Eigen::Vector3d::UnitZ();

  const ScalarJet yaw = psi + sp.yaw_rad + g.yaw_rad;
  const ScalarJet pitch =
      constant_jet(walker_.lean_deg * core::kDegToRad) + g.pitch_rad + sp.pitch_rad;
  const ScalarJet roll = g.roll_rad + sp.roll_rad;
  const MatrixJet torso_to_world = rotation_jet(Eigen::Vector3d::UnitZ(), yaw) *
                                   rotation_jet(Eigen::Vector3d::UnitY(), pitch) *
                                   rotation_jet(Eigen::Vector3d::UnitX(), roll);
  const VectorJet p = pivot + torso_to_world * sensor_.lever_arm_m;
  const MatrixJet R = torso_to_world * sensor_to_torso_;

  SensorState out;
  out.position_m = p.v;
  out.sensor_to_world = R.v;
  out.acceleration_mps2 = p.dd;
  out.specific_force_mps2 =
      R.v.transpose() * (p.dd + Eigen::Vector3d(0.0, 0.0, core::kStandardGravity_mps2));
  out.angular_rate_radps = body_rate(R);
  return out;
}

NominalPose Walker::nominal_at(double t_s) const {
  const PathPoint pp = path_.at(gait_at(t_s).s_m.v);
  return {pp.p_m.x(), pp.p_m.y(), core::wrap_pi(pp.psi_rad + spin_.at(t_s).yaw_rad.v)};
}

}  // namespace spinpdr::sim
