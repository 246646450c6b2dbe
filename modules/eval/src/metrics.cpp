#include "spinpdr/eval/metrics.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "spinpdr/stats/order.h"

namespace spinpdr::eval {

core::Track place_track(const core::Track& track, double x0_m, double y0_m, double offset_rad) {
  core::Track out;
  if (track.empty()) return out;
  const mrpt::poses::CPose2D start = track.front().pose;
  const double c = std::cos(offset_rad), s = std::sin(offset_rad);
  for (const auto& p : track) {
    const double dx = p.pose.x() - start.x(), dy = p.pose.y() - start.y();
    out.push_back(
        {p.t_s, {x0_m + c * dx - s * dy, y0_m + s * dx + c * dy, p.pose.phi() + offset_rad}});
  }
  return out;
}

bool is_map_filtered(const std::string& algorithm) {
  for (const std::string tail : {kMapMeanSuffix, kMapSmoothSuffix})
    if (algorithm.size() > tail.size() &&
        algorithm.compare(algorithm.size() - tail.size(), tail.size(), tail) == 0)
      return true;
  return false;
}

double path_length_m(const core::Track& track) {
  double d = 0.0;
  for (std::size_t i = 1; i < track.size(); ++i)
    d += std::hypot(track[i].pose.x() - track[i - 1].pose.x(),
                    track[i].pose.y() - track[i - 1].pose.y());
  return d;
}

double closure_error_m(const core::Track& track) {
  if (track.size() < 2) return 0.0;
  return std::hypot(track.back().pose.x() - track.front().pose.x(),
                    track.back().pose.y() - track.front().pose.y());
}

std::optional<mrpt::poses::CPose2D> interpolate(const core::Track& track, double t_s) {
  if (track.empty() || t_s < track.front().t_s || t_s > track.back().t_s) return std::nullopt;
  return interpolate_in(track.begin(), track.end(), t_s);
}

mrpt::poses::CPose2D interpolate_between(const core::TimedPose& lo, const core::TimedPose& hi,
                                         double t_s) {
  const double u = (t_s - lo.t_s) / (hi.t_s - lo.t_s);
  const double dphi = std::remainder(hi.pose.phi() - lo.pose.phi(), 2.0 * M_PI);
  return mrpt::poses::CPose2D(lo.pose.x() + u * (hi.pose.x() - lo.pose.x()),
                              lo.pose.y() + u * (hi.pose.y() - lo.pose.y()),
                              lo.pose.phi() + u * dphi);
}

std::optional<Se2Alignment> align_se2(const std::vector<Eigen::Vector2d>& from,
                                      const std::vector<Eigen::Vector2d>& to) {
  if (from.size() != to.size() || from.size() < 2) return std::nullopt;
  // Dynamic-size matrices: with Matrix2Xd, GCC 12 warns falsely inside Eigen::umeyama
  // (-Wstringop-overread).
  Eigen::MatrixXd src(2, from.size()), dst(2, to.size());
  for (std::size_t i = 0; i < from.size(); ++i) {
    src.col(static_cast<Eigen::Index>(i)) = from[i];
    dst.col(static_cast<Eigen::Index>(i)) = to[i];
  }
  const Eigen::VectorXd centre = src.rowwise().mean();
  if ((src.colwise() - centre).norm() < 1e-12) return std::nullopt;  // one repeated point
  const Eigen::MatrixXd t = Eigen::umeyama(src, dst, false);
  Se2Alignment a;
  a.rotation = t.topLeftCorner<2, 2>();
  a.translation = t.topRightCorner<2, 1>();
  return a;
}

void TrackErrorAccumulator::add(const Eigen::Vector2d& est, const Eigen::Vector2d& ref) {
  if (s_.n == 0) {
    s_.first_est_m = est;
    s_.first_ref_m = ref;
  }
  ++s_.n;
  s_.last_est_m = est;
  s_.last_ref_m = ref;
  const Eigen::Vector2d p = est - s_.first_est_m, q = ref - s_.first_ref_m;
  s_.sum_p_m += p;
  s_.sum_q_m += q;
  s_.sum_pp_m2 += p.squaredNorm();
  s_.sum_qq_m2 += q.squaredNorm();
  s_.sum_dot_m2 += p.dot(q);
  s_.sum_cross_m2 += p.x() * q.y() - p.y() * q.x();
}

TrackErrors TrackErrorAccumulator::result() const {
  TrackErrors e;
  e.matched = s_.n;
  if (s_.n == 0) return e;
  // The estimate starts at its own origin: move it onto the truth at its first matched pose.
  e.final_error_m = (s_.last_est_m - s_.first_est_m + s_.first_ref_m - s_.last_ref_m).norm();
  const double n = static_cast<double>(s_.n);
  const Eigen::Vector2d mp = s_.sum_p_m / n, mq = s_.sum_q_m / n;
  // Centred sums; the rotation angle atan2(cross, dot) maximises sum q . R p, whose maximum is
  // hypot(dot, cross), so the aligned squared error needs no second pass.
  const double pp = s_.sum_pp_m2 - n * mp.squaredNorm();
  const double qq = s_.sum_qq_m2 - n * mq.squaredNorm();
  const double dot = s_.sum_dot_m2 - n * mp.dot(mq);
  const double cross = s_.sum_cross_m2 - n * (mp.x() * mq.y() - mp.y() * mq.x());
  if (s_.n < 2 || pp < 1e-24 * std::max(1.0, s_.sum_pp_m2)) return e;  // one repeated point
  e.ate_rmse_m = std::sqrt(std::max(0.0, pp + qq - 2.0 * std::hypot(dot, cross)) / n);
  return e;
}

TrackErrors compare_to_ground_truth(const core::Track& estimate, const core::Track& truth) {
  TrackErrorAccumulator acc;
  for (const auto& p : estimate)
    if (const auto g = interpolate(truth, p.t_s))
      acc.add({p.pose.x(), p.pose.y()}, {g->x(), g->y()});
  return acc.result();
}

namespace {

void summarise(const std::vector<double>& e, std::optional<double>& mean,
               std::optional<double>& p75, std::optional<double>& max) {
  if (e.empty()) return;
  double sum = 0.0;
  for (double x : e) sum += x;
  mean = sum / static_cast<double>(e.size());
  p75 = stats::quantile(e, 0.75);
  max = *std::max_element(e.begin(), e.end());
}

}  // namespace

WaypointAccumulator::WaypointAccumulator(std::vector<core::Waypoint> waypoints) {
  std::stable_sort(waypoints.begin(), waypoints.end(),
                   [](const core::Waypoint& a, const core::Waypoint& b) { return a.t_s < b.t_s; });
  s_.waypoints = std::move(waypoints);
}

void WaypointAccumulator::add(const core::TimedPose& p) {
  // As interpolate(): a waypoint takes the first pose at or after its time, interpolated from
  // the pose before unless the times are equal; waypoints before the first pose never match.
  auto& w = s_.waypoints;
  for (; s_.next < w.size() && w[s_.next].t_s <= p.t_s; ++s_.next) {
    const core::Waypoint& wp = w[s_.next];
    Eigen::Vector2d at(p.pose.x(), p.pose.y());
    if (wp.t_s != p.t_s) {
      if (!s_.last) continue;
      const auto& lo = s_.last->pose;
      const double u = (wp.t_s - s_.last->t_s) / (p.t_s - s_.last->t_s);
      at = Eigen::Vector2d(lo.x(), lo.y()) + u * (at - Eigen::Vector2d(lo.x(), lo.y()));
    }
    s_.est_m.push_back(at);
    s_.ref_m.emplace_back(wp.x_m, wp.y_m);
  }
  s_.last = p;
}

WaypointErrors WaypointAccumulator::result() const {
  WaypointErrors w;
  const auto& est = s_.est_m;
  const auto& ref = s_.ref_m;
  w.matched = est.size();
  if (est.empty()) return w;
  const Eigen::Vector2d shift = ref.front() - est.front();
  std::vector<double> errors, aligned;
  for (std::size_t i = 0; i < est.size(); ++i) errors.push_back((est[i] + shift - ref[i]).norm());
  summarise(errors, w.mean_m, w.p75_m, w.max_m);
  if (const auto a = align_se2(est, ref)) {
    for (std::size_t i = 0; i < est.size(); ++i)
      aligned.push_back((a->apply(est[i]) - ref[i]).norm());
    summarise(aligned, w.aligned_mean_m, w.aligned_p75_m, w.aligned_max_m);
  }
  return w;
}

WaypointErrors waypoint_errors(const core::Track& estimate,
                               const std::vector<core::Waypoint>& waypoints) {
  WaypointAccumulator acc(waypoints);
  for (const auto& p : estimate) acc.add(p);
  return acc.result();
}

}  // namespace spinpdr::eval
