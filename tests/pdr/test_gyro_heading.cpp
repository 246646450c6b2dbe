#include "spinpdr/pdr/gyro_heading.h"

#include <gtest/gtest.h>

#include <cmath>

#include "spinpdr/core/angles.h"
#include "spinpdr/pdr/attitude.h"

namespace spinpdr::pdr {
namespace {

BodySample still(double t, const Eigen::Vector3d& gyr) {
  BodySample s;
  s.t_s = t;
  s.acc_mps2 = {0, 0, 9.81};
  s.gyr_radps = gyr;
  s.has_acc = s.has_gyr = true;
  return s;
}

TEST(RotationVector, ConstantRateIntegratesExactly) {
  // 3 rad/s about the vertical for 2 s at 100 Hz: 6 rad.
  RotationVectorHeading h;
  h.update(still(0.0, {0, 0, 3.0}));
  for (int i = 1; i <= 200; ++i) h.update(still(i * 0.01, {0, 0, 3.0}));
  const auto q = h.attitude();
  ASSERT_TRUE(q);
  const Eigen::Quaterniond want(Eigen::AngleAxisd(6.0, Eigen::Vector3d::UnitZ()));
  EXPECT_LT(q->angularDistance(want), 1e-6);
  EXPECT_NEAR(core::wrap_pi(*h.heading_rad() - 6.0), 0.0, 1e-6);
}

TEST(RotationVector, ConingTermVanishesOnOneAxis) {
  const Eigen::Vector3d da(0.01, -0.02, 0.005);
  EXPECT_EQ(coning_rotation_vector(da, 2.0 * da), 2.0 * da);
  EXPECT_EQ(coning_rotation_vector(Eigen::Vector3d::Zero(), da), da);
}

// Classic coning: q(t) = Rz(w t) Rx(alpha) Rz(-w t). Its body rate, integrated exactly over
// each sampling interval (Simpson, 64 sub-steps), is what an ideal integrating gyro reports.
Eigen::Quaterniond coning_truth(double t, double alpha, double w) {
  return Eigen::AngleAxisd(w * t, Eigen::Vector3d::UnitZ()) *
         Eigen::AngleAxisd(alpha, Eigen::Vector3d::UnitX()) *
         Eigen::AngleAxisd(-w * t, Eigen::Vector3d::UnitZ());
}

Eigen::Vector3d body_rate(double t, double alpha, double w) {
  const double h = 1e-6;
  const Eigen::Quaterniond q = coning_truth(t, alpha, w);
  const Eigen::Quaterniond qp = coning_truth(t + h, alpha, w), qm = coning_truth(t - h, alpha, w);
  const Eigen::Vector4d dq = (qp.coeffs() - qm.coeffs()) / (2 * h);
  const Eigen::Quaterniond q_dot(dq[3], dq[0], dq[1], dq[2]);
  return 2.0 * (q.conjugate() * q_dot).vec();
}

Eigen::Vector3d increment(double t0, double t1, double alpha, double w) {
  const int n = 64;
  const double h = (t1 - t0) / n;
  Eigen::Vector3d sum = body_rate(t0, alpha, w) + body_rate(t1, alpha, w);
  for (int k = 1; k < n; ++k) sum += (k % 2 ? 4.0 : 2.0) * body_rate(t0 + k * h, alpha, w);
  return sum * h / 3.0;
}

TEST(RotationVector, ConingCorrectionMattersOnAConingMotion) {
  const double alpha = 0.1, w = 2.0 * M_PI * 2.0, dt = 0.01;
  const int n = 1000;  // 10 s
  Eigen::Quaterniond with = coning_truth(0, alpha, w), without = with;
  Eigen::Vector3d previous = Eigen::Vector3d::Zero();
  for (int k = 1; k <= n; ++k) {
    const Eigen::Vector3d da = increment((k - 1) * dt, k * dt, alpha, w);
    with =
        (with * quaternion_from_rotation_vector(coning_rotation_vector(previous, da))).normalized();
    without = (without * quaternion_from_rotation_vector(da)).normalized();
    previous = da;
  }
  const Eigen::Quaterniond truth = coning_truth(n * dt, alpha, w);
  const double err_with = with.angularDistance(truth), err_without = without.angularDistance(truth);
  // Without the correction the attitude drifts about the cone axis (coning error ~ alpha^2 w
  // dt-order per step); the two-sample term removes most of it.
  EXPECT_GT(err_without, 1e-3);
  EXPECT_LT(err_with, err_without / 10.0) << err_with << " vs " << err_without;
}

TEST(RotationVector, DriftEqualsBiasTimesTime) {
  // Standing still, no magnetometer, a 0.01 rad/s bias on the vertical gyro: after 100 s the
  // heading has turned by 1 rad.
  RotationVectorHeading h;
  for (int i = 0; i <= 10000; ++i) h.update(still(i * 0.01, {0, 0, 0.01}));
  const double start = heading_of(Eigen::Quaterniond::Identity(), Eigen::Vector3d::UnitX());
  EXPECT_NEAR(core::wrap_pi(*h.heading_rad() - start), 1.0, 1e-9);
}

TEST(RotationVector, AlignHeadingSetsTheCurrentHeading) {
  RotationVectorHeading h;
  EXPECT_TRUE(h.relative());
  EXPECT_FALSE(h.heading_rad());
  h.update(still(0.0, {0, 0, 0}));
  h.align_heading(1.2);
  EXPECT_NEAR(*h.heading_rad(), 1.2, 1e-12);
  for (int i = 1; i <= 100; ++i) h.update(still(i * 0.01, {0, 0, 0.5}));
  EXPECT_NEAR(*h.heading_rad(), 1.7, 1e-9);
}

}  // namespace
}  // namespace spinpdr::pdr
