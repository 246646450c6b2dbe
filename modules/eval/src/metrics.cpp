#include "spinpdr/eval/metrics.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace spinpdr::eval {

double path_length_m(const io::Track& track) {
  double d = 0.0;
  for (std::size_t i = 1; i < track.size(); ++i)
    d += std::hypot(track[i].pose.x() - track[i - 1].pose.x(),
                    track[i].pose.y() - track[i - 1].pose.y());
  return d;
}

double closure_error_m(const io::Track& track) {
  if (track.size() < 2) return 0.0;
  return std::hypot(track.back().pose.x() - track.front().pose.x(),
                    track.back().pose.y() - track.front().pose.y());
}

std::optional<mrpt::poses::CPose2D> interpolate(const io::Track& track, double t_s) {
  if (track.empty() || t_s < track.front().t_s || t_s > track.back().t_s) return std::nullopt;
  const auto hi = std::lower_bound(track.begin(), track.end(), t_s,
                                   [](const io::TimedPose& p, double t) { return p.t_s < t; });
  if (hi->t_s == t_s || hi == track.begin()) return hi->pose;
  const auto lo = hi - 1;
  const double u = (t_s - lo->t_s) / (hi->t_s - lo->t_s);
  const double dphi = std::remainder(hi->pose.phi() - lo->pose.phi(), 2.0 * M_PI);
  return mrpt::poses::CPose2D(lo->pose.x() + u * (hi->pose.x() - lo->pose.x()),
                              lo->pose.y() + u * (hi->pose.y() - lo->pose.y()),
                              lo->pose.phi() + u * dphi);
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

TrackErrors compare_to_ground_truth(const io::Track& estimate, const io::Track& truth) {
  TrackErrors e;
  std::vector<Eigen::Vector2d> est, ref;
  for (const auto& p : estimate) {
    if (const auto g = interpolate(truth, p.t_s)) {
      est.emplace_back(p.pose.x(), p.pose.y());
      ref.emplace_back(g->x(), g->y());
    }
  }
  e.matched = est.size();
  if (est.empty()) return e;
  // The estimate starts at its own origin: move it onto the truth at its first matched pose.
  const Eigen::Vector2d shift = ref.front() - est.front();
  e.final_error_m = (est.back() + shift - ref.back()).norm();
  if (const auto a = align_se2(est, ref)) {
    double sum = 0.0;
    for (std::size_t i = 0; i < est.size(); ++i) sum += (a->apply(est[i]) - ref[i]).squaredNorm();
    e.ate_rmse_m = std::sqrt(sum / static_cast<double>(est.size()));
  }
  return e;
}

std::optional<double> quantile(std::vector<double> v, double q) {
  if (v.empty()) return std::nullopt;
  std::sort(v.begin(), v.end());
  const double pos = q * static_cast<double>(v.size() - 1);
  const auto lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, v.size() - 1);
  return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
}

namespace {

void summarise(const std::vector<double>& e, std::optional<double>& mean,
               std::optional<double>& p75, std::optional<double>& max) {
  if (e.empty()) return;
  double sum = 0.0;
  for (double x : e) sum += x;
  mean = sum / static_cast<double>(e.size());
  p75 = quantile(e, 0.75);
  max = *std::max_element(e.begin(), e.end());
}

}  // namespace

WaypointErrors waypoint_errors(const io::Track& estimate,
                               const std::vector<io::Waypoint>& waypoints) {
  WaypointErrors w;
  std::vector<Eigen::Vector2d> est, ref;
  for (const auto& p : waypoints) {
    if (const auto e = interpolate(estimate, p.t_s)) {
      est.emplace_back(e->x(), e->y());
      ref.emplace_back(p.x_m, p.y_m);
    }
  }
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

}  // namespace spinpdr::eval
