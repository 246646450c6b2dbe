#include "spinpdr/sim/path.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>

#include "spinpdr/core/angles.h"
#include "spinpdr/sim/jet.h"

namespace spinpdr::sim {
namespace {

constexpr int kGaussPoints = 16;

// Gauss-Legendre nodes and weights on [-1, 1] by Golub-Welsch: the eigenvalues of the Jacobi
// matrix of the Legendre recurrence are the nodes, the squared first eigenvector components
// (times 2) the weights.
struct GaussLegendre {
  std::array<double, kGaussPoints> node{}, weight{};
  GaussLegendre() {
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(kGaussPoints, kGaussPoints);
    for (int k = 1; k < kGaussPoints; ++k) {
      const double b = k / std::sqrt(4.0 * k * k - 1.0);
      J(k, k - 1) = J(k - 1, k) = b;
    }
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(J);
    for (int k = 0; k < kGaussPoints; ++k) {
      node[k] = es.eigenvalues()(k);
      weight[k] = 2.0 * es.eigenvectors()(0, k) * es.eigenvectors()(0, k);
    }
  }
};
const GaussLegendre& gauss() {
  static const GaussLegendre g;
  return g;
}

// Heading profile of a corner at fraction u of its length.
double corner_heading(double psi0, double turn, double u) {
  return psi0 + turn * smootherstep(u).v;
}

// Displacement along the first `s` metres of a corner of length `len`.
Eigen::Vector2d corner_displacement(double psi0, double turn, double len, double s) {
  const auto& g = gauss();
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  for (int k = 0; k < kGaussPoints; ++k) {
    const double sk = 0.5 * s * (g.node[k] + 1.0);
    const double psi = corner_heading(psi0, turn, sk / len);
    sum += g.weight[k] * Eigen::Vector2d(std::cos(psi), std::sin(psi));
  }
  return 0.5 * s * sum;
}

constexpr double kMaxTurnRad = 175.0 * core::kDegToRad;
// A slight turn still takes a corner as long as a 30 degree one: r |Delta| would shrink a
// 0.2 degree kink to millimetres, where the curvature's rate of change (the yaw acceleration)
// is enormous.
constexpr double kMinCornerTurnRad = 30.0 * core::kDegToRad;

double corner_length_per_radius(double turn_rad) {
  return turn_rad == 0.0 ? 0.0 : std::max(std::abs(turn_rad), kMinCornerTurnRad);
}

}  // namespace

double turn_angle(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
}

double corner_setback_per_radius(double turn_rad) {
  const double len = corner_length_per_radius(turn_rad);
  if (len == 0.0) return 0.0;
  const Eigen::Vector2d d = corner_displacement(0.0, turn_rad, len, len);
  // The corner is symmetric about the bisector, so its chord is setback * (u_in + u_out).
  return d.norm() / (2.0 * std::cos(0.5 * turn_rad));
}

std::vector<double> max_corner_radii(const std::vector<Eigen::Vector2d>& v) {
  std::vector<double> out;
  for (std::size_t k = 1; k + 1 < v.size(); ++k) {
    const Eigen::Vector2d a = v[k] - v[k - 1], b = v[k + 1] - v[k];
    const double per_r = corner_setback_per_radius(turn_angle(a, b));
    const double room_a = (k == 1 ? 1.0 : 0.5) * a.norm();
    const double room_b = (k + 2 == v.size() ? 1.0 : 0.5) * b.norm();
    out.push_back(per_r > 0.0 ? std::min(room_a, room_b) / per_r : 1e9);
  }
  return out;
}

SmoothPath::SmoothPath(const std::vector<Eigen::Vector2d>& vertices,
                       const std::vector<double>& corner_radius_m)
    : vertices_(vertices) {
  const std::size_t n = vertices.size();
  if (n < 2) throw std::invalid_argument("a path needs at least two points");
  if (corner_radius_m.size() != n - 2)
    throw std::invalid_argument("one corner radius per interior point is needed");
  std::vector<Eigen::Vector2d> dir(n - 1);
  for (std::size_t j = 0; j + 1 < n; ++j) {
    const Eigen::Vector2d seg = vertices[j + 1] - vertices[j];
    if (seg.norm() < 1e-9)
      throw std::invalid_argument("points " + std::to_string(j) + " and " + std::to_string(j + 1) +
                                  " coincide");
    dir[j] = seg.normalized();
  }
  // turn[k] and setback[k] belong to vertex k (zero at the two ends).
  std::vector<double> turn(n, 0.0), setback(n, 0.0), radius(n, 0.0);
  for (std::size_t k = 1; k + 1 < n; ++k) {
    turn[k] = turn_angle(dir[k - 1], dir[k]);
    if (std::abs(turn[k]) > kMaxTurnRad)
      throw std::invalid_argument("the turn at point " + std::to_string(k) +
                                  " is sharper than 175 degrees");
    radius[k] = corner_radius_m[k - 1];
    if (radius[k] < 0.0) throw std::invalid_argument("negative corner radius");
    setback[k] = radius[k] * corner_setback_per_radius(turn[k]);
  }
  double s = 0.0;
  double psi = std::atan2(dir[0].y(), dir[0].x());
  for (std::size_t j = 0; j + 1 < n; ++j) {
    const double seg = (vertices[j + 1] - vertices[j]).norm();
    const double straight = seg - setback[j] - setback[j + 1];
    if (straight < -1e-9)
      throw std::invalid_argument("the rounded corners at points " + std::to_string(j) + " and " +
                                  std::to_string(j + 1) + " overlap: they need " +
                                  std::to_string(setback[j] + setback[j + 1]) + " m of a " +
                                  std::to_string(seg) + " m segment");
    if (straight > 0.0) {
      pieces_.push_back({s, straight, vertices[j] + setback[j] * dir[j], psi, 0.0, dir[j]});
      s += straight;
    }
    const std::size_t k = j + 1;
    if (k + 1 < n && turn[k] != 0.0 && radius[k] > 0.0) {
      const double len = radius[k] * corner_length_per_radius(turn[k]);
      pieces_.push_back({s, len, vertices[k] - setback[k] * dir[j], psi, turn[k], dir[j]});
      s += len;
    }
    psi += turn[k];  // zero at the last point
  }
  length_m_ = s;
}

const SmoothPath::Piece& SmoothPath::piece_at(double s) const {
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), s,
                             [](double v, const Piece& p) { return v < p.s0_m; });
  return *(it == pieces_.begin() ? it : std::prev(it));
}

PathPoint SmoothPath::at(double s_m) const {
  const double s = std::clamp(s_m, 0.0, length_m_);
  const Piece& p = piece_at(s);
  const double ds = std::min(s - p.s0_m, p.length_m);
  PathPoint out;
  if (p.turn_rad == 0.0) {
    out.psi_rad = p.psi0_rad;
    out.p_m = p.p0_m + ds * p.dir;
    return out;
  }
  const auto w = smootherstep(ds / p.length_m);
  out.psi_rad = p.psi0_rad + p.turn_rad * w.v;
  out.kappa_1pm = p.turn_rad * w.d / p.length_m;
  out.dkappa_1pm2 = p.turn_rad * w.dd / (p.length_m * p.length_m);
  out.p_m = p.p0_m + corner_displacement(p.psi0_rad, p.turn_rad, p.length_m, ds);
  return out;
}

double SmoothPath::max_curvature_1pm(double s0_m, double s1_m) const {
  const double a = std::clamp(s0_m, 0.0, length_m_), b = std::clamp(s1_m, a, length_m_);
  // A corner's |curvature| is |turn| w'(u) / length with w' = 30 u^2 (1 - u)^2, which rises to
  // its peak at u = 1/2 and falls: its largest value on an interval is at the peak if the
  // interval holds it, else at the nearer end.
  const auto w1 = [](double u) { return 30.0 * u * u * (1.0 - u) * (1.0 - u); };
  double most = 0.0;
  for (auto it = &piece_at(a); it != pieces_.data() + pieces_.size() && it->s0_m <= b; ++it) {
    if (it->turn_rad == 0.0) continue;
    const double u0 = std::clamp((a - it->s0_m) / it->length_m, 0.0, 1.0);
    const double u1 = std::clamp((b - it->s0_m) / it->length_m, 0.0, 1.0);
    const double w = u0 <= 0.5 && u1 >= 0.5 ? w1(0.5) : std::max(w1(u0), w1(u1));
    most = std::max(most, std::abs(it->turn_rad) * w / it->length_m);
  }
  return most;
}

}  // namespace spinpdr::sim
