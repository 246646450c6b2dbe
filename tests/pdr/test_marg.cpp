// Madgwick and Mahony against the published reference algorithms, restated here in their
// scalar form (the C reference implementations' structure, in double precision with an exact
// square root), and their convergence from a wrong start.
#include "spinpdr/pdr/marg.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "spinpdr/core/angles.h"

namespace spinpdr::pdr {
namespace {

struct Q {
  double q0 = 1, q1 = 0, q2 = 0, q3 = 0;
};

void normalise(double& a, double& b, double& c) {
  const double n = 1.0 / std::sqrt(a * a + b * b + c * c);
  a *= n, b *= n, c *= n;
}

void normalise(Q& q) {
  const double n = 1.0 / std::sqrt(q.q0 * q.q0 + q.q1 * q.q1 + q.q2 * q.q2 + q.q3 * q.q3);
  q.q0 *= n, q.q1 *= n, q.q2 *= n, q.q3 *= n;
}

// Madgwick's MARG update, scalar form.
void madgwick_reference(Q& q, double gx, double gy, double gz, double ax, double ay, double az,
                        double mx, double my, double mz, double beta, double dt) {
  double q0 = q.q0, q1 = q.q1, q2 = q.q2, q3 = q.q3;
  double qd0 = 0.5 * (-q1 * gx - q2 * gy - q3 * gz);
  double qd1 = 0.5 * (q0 * gx + q2 * gz - q3 * gy);
  double qd2 = 0.5 * (q0 * gy - q1 * gz + q3 * gx);
  double qd3 = 0.5 * (q0 * gz + q1 * gy - q2 * gx);
  normalise(ax, ay, az);
  normalise(mx, my, mz);
  const double t0mx = 2 * q0 * mx, t0my = 2 * q0 * my, t0mz = 2 * q0 * mz, t1mx = 2 * q1 * mx;
  const double t0 = 2 * q0, t1 = 2 * q1, t2 = 2 * q2, t3 = 2 * q3;
  const double t0q2 = 2 * q0 * q2, t2q3 = 2 * q2 * q3;
  const double q0q0 = q0 * q0, q0q1 = q0 * q1, q0q2 = q0 * q2, q0q3 = q0 * q3, q1q1 = q1 * q1;
  const double q1q2 = q1 * q2, q1q3 = q1 * q3, q2q2 = q2 * q2, q2q3 = q2 * q3, q3q3 = q3 * q3;
  const double hx = mx * q0q0 - t0my * q3 + t0mz * q2 + mx * q1q1 + t1 * my * q2 + t1 * mz * q3 -
                    mx * q2q2 - mx * q3q3;
  const double hy = t0mx * q3 + my * q0q0 - t0mz * q1 + t1mx * q2 - my * q1q1 + my * q2q2 +
                    t2 * mz * q3 - my * q3q3;
  const double bx2 = std::sqrt(hx * hx + hy * hy);
  const double bz2 = -t0mx * q2 + t0my * q1 + mz * q0q0 + t1mx * q3 - mz * q1q1 + t2 * my * q3 -
                     mz * q2q2 + mz * q3q3;
  const double bx4 = 2 * bx2, bz4 = 2 * bz2;
  const double fx = bx2 * (0.5 - q2q2 - q3q3) + bz2 * (q1q3 - q0q2) - mx;
  const double fy = bx2 * (q1q2 - q0q3) + bz2 * (q0q1 + q2q3) - my;
  const double fz = bx2 * (q0q2 + q1q3) + bz2 * (0.5 - q1q1 - q2q2) - mz;
  const double g1 = 2 * q1q3 - t0q2 - ax, g2 = 2 * q0q1 + t2q3 - ay;
  const double g3 = 1 - 2 * q1q1 - 2 * q2q2 - az;
  double s0 = -t2 * g1 + t1 * g2 - bz2 * q2 * fx + (-bx2 * q3 + bz2 * q1) * fy + bx2 * q2 * fz;
  double s1 = t3 * g1 + t0 * g2 - 4 * q1 * g3 + bz2 * q3 * fx + (bx2 * q2 + bz2 * q0) * fy +
              (bx2 * q3 - bz4 * q1) * fz;
  double s2 = -t0 * g1 + t3 * g2 - 4 * q2 * g3 + (-bx4 * q2 - bz2 * q0) * fx +
              (bx2 * q1 + bz2 * q3) * fy + (bx2 * q0 - bz4 * q2) * fz;
  double s3 =
      t1 * g1 + t2 * g2 + (-bx4 * q3 + bz2 * q1) * fx + (-bx2 * q0 + bz2 * q2) * fy + bx2 * q1 * fz;
  const double n = 1.0 / std::sqrt(s0 * s0 + s1 * s1 + s2 * s2 + s3 * s3);
  s0 *= n, s1 *= n, s2 *= n, s3 *= n;
  qd0 -= beta * s0, qd1 -= beta * s1, qd2 -= beta * s2, qd3 -= beta * s3;
  q = {q0 + qd0 * dt, q1 + qd1 * dt, q2 + qd2 * dt, q3 + qd3 * dt};
  normalise(q);
}

// Mahony's MARG update (explicit complementary filter), scalar form.
void mahony_reference(Q& q, double gx, double gy, double gz, double ax, double ay, double az,
                      double mx, double my, double mz, double kp, double ki, double dt,
                      double integral[3]) {
  const double q0 = q.q0, q1 = q.q1, q2 = q.q2, q3 = q.q3;
  normalise(ax, ay, az);
  normalise(mx, my, mz);
  const double q0q0 = q0 * q0, q0q1 = q0 * q1, q0q2 = q0 * q2, q0q3 = q0 * q3, q1q1 = q1 * q1;
  const double q1q2 = q1 * q2, q1q3 = q1 * q3, q2q2 = q2 * q2, q2q3 = q2 * q3, q3q3 = q3 * q3;
  const double hx = 2 * (mx * (0.5 - q2q2 - q3q3) + my * (q1q2 - q0q3) + mz * (q1q3 + q0q2));
  const double hy = 2 * (mx * (q1q2 + q0q3) + my * (0.5 - q1q1 - q3q3) + mz * (q2q3 - q0q1));
  const double bx = std::sqrt(hx * hx + hy * hy);
  const double bz = 2 * (mx * (q1q3 - q0q2) + my * (q2q3 + q0q1) + mz * (0.5 - q1q1 - q2q2));
  const double vx = q1q3 - q0q2, vy = q0q1 + q2q3, vz = q0q0 - 0.5 + q3q3;  // half gravity
  const double wx = bx * (0.5 - q2q2 - q3q3) + bz * (q1q3 - q0q2);          // half field
  const double wy = bx * (q1q2 - q0q3) + bz * (q0q1 + q2q3);
  const double wz = bx * (q0q2 + q1q3) + bz * (0.5 - q1q1 - q2q2);
  const double ex = (ay * vz - az * vy) + (my * wz - mz * wy);  // half errors
  const double ey = (az * vx - ax * vz) + (mz * wx - mx * wz);
  const double ez = (ax * vy - ay * vx) + (mx * wy - my * wx);
  if (ki > 0) {
    integral[0] += 2 * ki * ex * dt, integral[1] += 2 * ki * ey * dt,
        integral[2] += 2 * ki * ez * dt;
    gx += integral[0], gy += integral[1], gz += integral[2];
  }
  gx += 2 * kp * ex, gy += 2 * kp * ey, gz += 2 * kp * ez;
  gx *= 0.5 * dt, gy *= 0.5 * dt, gz *= 0.5 * dt;
  q = {q0 + (-q1 * gx - q2 * gy - q3 * gz), q1 + (q0 * gx + q2 * gz - q3 * gy),
       q2 + (q0 * gy - q1 * gz + q3 * gx), q3 + (q0 * gz + q1 * gy - q2 * gx)};
  normalise(q);
}

struct Motion {
  std::vector<Eigen::Vector3d> gyr, acc, mag;
  std::vector<double> dt;
};

// Tumbling, jittered motion with noisy gravity and field so that every term is exercised.
Motion random_motion(int n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> u(0.008, 0.012);
  Motion m;
  for (int i = 0; i < n; ++i) {
    const double t = 0.01 * i;
    m.gyr.emplace_back(0.8 * std::sin(1.3 * t) + 0.05 * g(rng), 0.6 * std::cos(0.7 * t),
                       0.4 + 0.05 * g(rng));
    m.acc.emplace_back(1.0 + 0.3 * g(rng), -0.5 + 0.3 * g(rng), 9.6 + 0.3 * g(rng));
    m.mag.emplace_back(22.0 + g(rng), -4.0 + g(rng), -41.0 + g(rng));
    m.dt.push_back(u(rng));
  }
  return m;
}

double max_component_difference(const Eigen::Quaterniond& a, const Q& b) {
  return std::max({std::abs(a.w() - b.q0), std::abs(a.x() - b.q1), std::abs(a.y() - b.q2),
                   std::abs(a.z() - b.q3)});
}

TEST(Madgwick, ReproducesTheReferenceAlgorithm) {
  const auto m = random_motion(3000, 1);
  for (double beta : {0.005, 0.1, 1.0}) {
    Eigen::Quaterniond q(0.9, 0.1, -0.3, 0.2);
    q.normalize();
    Q ref{q.w(), q.x(), q.y(), q.z()};
    double worst = 0.0;
    for (std::size_t i = 0; i < m.dt.size(); ++i) {
      q = madgwick_step(q, m.gyr[i], m.acc[i], m.mag[i], beta, m.dt[i]);
      madgwick_reference(ref, m.gyr[i].x(), m.gyr[i].y(), m.gyr[i].z(), m.acc[i].x(), m.acc[i].y(),
                         m.acc[i].z(), m.mag[i].x(), m.mag[i].y(), m.mag[i].z(), beta, m.dt[i]);
      worst = std::max(worst, max_component_difference(q, ref));
    }
    EXPECT_LT(worst, 1e-6) << "beta " << beta;
  }
}

TEST(Mahony, ReproducesTheReferenceAlgorithm) {
  const auto m = random_motion(3000, 2);
  for (double ki : {0.0, 0.01}) {
    Eigen::Quaterniond q(0.9, 0.1, -0.3, 0.2);
    q.normalize();
    Q ref{q.w(), q.x(), q.y(), q.z()};
    Eigen::Vector3d integral = Eigen::Vector3d::Zero();
    double ref_integral[3] = {0, 0, 0};
    double worst = 0.0;
    for (std::size_t i = 0; i < m.dt.size(); ++i) {
      q = mahony_step(q, m.gyr[i], m.acc[i], m.mag[i], 0.5, ki, m.dt[i], integral);
      mahony_reference(ref, m.gyr[i].x(), m.gyr[i].y(), m.gyr[i].z(), m.acc[i].x(), m.acc[i].y(),
                       m.acc[i].z(), m.mag[i].x(), m.mag[i].y(), m.mag[i].z(), 0.5, ki, m.dt[i],
                       ref_integral);
      worst = std::max(worst, max_component_difference(q, ref));
    }
    EXPECT_LT(worst, 1e-6) << "ki " << ki;
  }
}

// A level, still sensor (x forward, z up) facing psi_true under a field with 60 deg dip; the
// filter starts 90 deg off. Returns the final heading error [rad].
double converge(MargHeading::Kind kind, double gain, double seconds) {
  const double psi_true = 0.4;
  const Eigen::Vector3d field_enu(20.0 * 0.5 * 0.0, 20.0, -34.6);  // north and down, no declination
  const Eigen::Matrix3d world_from_sensor =
      Eigen::AngleAxisd(psi_true, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  MargHeading h(kind, gain, 0.0, false, Eigen::Matrix3d::Identity(), 0.0);
  BodySample s;
  s.has_acc = s.has_gyr = s.has_mag = true;
  s.acc_mps2 = {0, 0, 9.81};
  s.mag_uT = world_from_sensor.transpose() * field_enu;
  // Identity start = facing magnetic north = psi 90 deg; the truth is 0.4 rad: 67 deg off.
  for (int i = 0; i <= static_cast<int>(seconds * 100); ++i) {
    s.t_s = i * 0.01;
    h.update(s);
  }
  return core::wrap_pi(*h.heading_rad() - psi_true);
}

TEST(Madgwick, ConvergesToTheTrueHeadingFromAWrongStart) {
  // beta = 0.005 rad/s turns the estimate at most 0.005 rad/s: 67 deg needs over 230 s.
  EXPECT_GT(std::abs(converge(MargHeading::Kind::kMadgwick, 0.005, 10.0)), 1.0);
  EXPECT_LT(std::abs(converge(MargHeading::Kind::kMadgwick, 0.005, 600.0)), 0.5 * M_PI / 180);
}

TEST(Mahony, ConvergesToTheTrueHeadingFromAWrongStart) {
  // kp = 0.03 acts on the cross product of unit vectors whose horizontal parts are cos(60 deg)
  // long here: the yaw error decays with a time constant near 1 / (0.03 * 0.25) = 133 s.
  EXPECT_GT(std::abs(converge(MargHeading::Kind::kMahony, 0.03, 10.0)), 1.0);
  EXPECT_LT(std::abs(converge(MargHeading::Kind::kMahony, 0.03, 1800.0)), 0.5 * M_PI / 180);
}

TEST(Marg, LevelledStartFacesTheMeasuredHeading) {
  const Eigen::Vector3d field_enu(3.0, 20.0, -34.6);
  for (double psi : {-2.0, 0.0, 1.0, 3.0}) {
    const Eigen::Matrix3d r = Eigen::AngleAxisd(psi, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const auto q = marg_levelled_attitude({0, 0, 9.81}, r.transpose() * field_enu);
    const double decl = std::atan2(3.0, 20.0);
    EXPECT_NEAR(core::wrap_pi(marg_heading_rad(q, Eigen::Vector3d::UnitX(), decl) - psi), 0.0,
                1e-12);
  }
}

}  // namespace
}  // namespace spinpdr::pdr
