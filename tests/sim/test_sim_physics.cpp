// The physics of the simulated walker: what the sensors read must follow from the motion.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>

#include "sim_test_util.h"
#include "spinpdr/core/units.h"
#include "spinpdr/sim/simulate.h"

namespace spinpdr::sim {
namespace {

// The scenarios with time starting at 0: at UNIX times near 1.7e9 a double resolves only
// 2.4e-7 s, which would swamp the finite-difference checks below.
Scenario at_epoch_zero(const char* name) {
  return test::load(name, {"scenario.start_time_s=0"});
}

// Times spread over the whole timeline (standing, spin, walk, corners, stop).
std::vector<double> probe_times(const Walker& w, double every_s) {
  std::vector<double> t;
  for (double x = w.start_s() + 0.05; x < w.end_s() - 0.1; x += every_s) t.push_back(x);
  return t;
}

// p(t+D) - 2 p(t) + p(t-D) equals the integral of (D - |tau|) a(t + tau) over [-D, D] for any
// twice-differentiable p: a check of the acceleration that needs no smoothness beyond what
// the simulator promises (its jerk may jump at step boundaries).
TEST(WalkerPhysics, AccelerationIntegratesToThePositionHistory) {
  for (const char* name : {"paper_loop150", "indoor_disturbed"}) {
    const World world = build_world(at_epoch_zero(name));
    const Walker& w = *world.walker;
    const double D = 0.05;
    const int n = 200;  // Simpson panels per side
    double worst = 0.0;
    for (double t : probe_times(w, 0.731)) {
      const Eigen::Vector3d second = w.sensor_at(t + D).position_m -
                                     2.0 * w.sensor_at(t).position_m +
                                     w.sensor_at(t - D).position_m;
      Eigen::Vector3d integral = Eigen::Vector3d::Zero();
      for (int side : {-1, 1}) {
        for (int i = 0; i <= n; ++i) {
          const double tau = side * D * i / n;
          const double weight = (i == 0 || i == n) ? 1.0 : (i % 2 ? 4.0 : 2.0);
          integral += weight * (D - std::abs(tau)) * w.sensor_at(t + tau).acceleration_mps2;
        }
      }
      integral *= D / n / 3.0;
      worst = std::max(worst, (second - integral).norm());
    }
    // The second difference is about a D^2 = 0.01 m while walking; Simpson with 200 panels
    // leaves ~1e-9 m, rounding of 100 m coordinates ~1e-13 m.
    EXPECT_LT(worst, 1e-7) << name;
  }
}

// R(t+D) = R(t-D) exp of the body rate integrated between (RK4 on the quaternion).
TEST(WalkerPhysics, GyroRateIntegratesToTheAttitudeHistory) {
  for (const char* name : {"paper_loop150", "indoor_disturbed"}) {
    const World world = build_world(at_epoch_zero(name));
    const Walker& w = *world.walker;
    const double D = 0.05;
    const int n = 100;
    const double h = 2.0 * D / n;
    double worst = 0.0;
    const auto qdot = [](const Eigen::Quaterniond& q, const Eigen::Vector3d& om) {
      const Eigen::Quaterniond d = q * Eigen::Quaterniond(0.0, om.x(), om.y(), om.z());
      return Eigen::Vector4d(0.5 * d.coeffs());
    };
    for (double t : probe_times(w, 0.731)) {
      Eigen::Quaterniond q(w.sensor_at(t - D).sensor_to_world);
      for (int i = 0; i < n; ++i) {
        const double a = t - D + i * h;
        const auto w0 = w.sensor_at(a).angular_rate_radps;
        const auto w1 = w.sensor_at(a + 0.5 * h).angular_rate_radps;
        const auto w2 = w.sensor_at(a + h).angular_rate_radps;
        const auto step = [&](const Eigen::Vector4d& c) {
          return Eigen::Quaterniond(Eigen::Vector4d(q.coeffs() + c));
        };
        const Eigen::Vector4d k1 = qdot(q, w0), k2 = qdot(step(0.5 * h * k1), w1),
                              k3 = qdot(step(0.5 * h * k2), w1), k4 = qdot(step(h * k3), w2);
        q = step(h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4));
        q.normalize();
      }
      const Eigen::Matrix3d end = w.sensor_at(t + D).sensor_to_world;
      worst = std::max(worst, Eigen::AngleAxisd(end.transpose() * q.toRotationMatrix()).angle());
    }
    // RK4 with 1 ms steps at rates below 6 rad/s leaves ~1e-12 rad.
    EXPECT_LT(worst, 1e-8) << name;
  }
}

TEST(WalkerPhysics, StandingStillMeasuresGravityOnly) {
  const World world = build_world(at_epoch_zero("indoor_disturbed"));
  const Walker& w = *world.walker;
  for (double t : {w.start_s() + 1.0, w.spin_end_s() + 1.0, w.end_s() - 0.5}) {
    const auto s = w.sensor_at(t);
    EXPECT_NEAR(s.specific_force_mps2.norm(), core::kStandardGravity_mps2, 1e-12);
    EXPECT_LT(s.angular_rate_radps.norm(), 1e-12);
    EXPECT_LT(s.acceleration_mps2.norm(), 1e-12);
  }
}

// The sensor's forward axis, seen from above, points left of the ground-truth heading by the
// mounting yaw as it looks on the leaning torso: atan(tan(yaw) / cos(lean)) (the mounting yaw
// turns about the torso's up axis, which leans forward).
TEST(WalkerPhysics, GroundTruthHeadingPlusMountingYawIsTheSensorsForwardAxis) {
  for (const char* name : {"paper_loop150", "indoor_disturbed"}) {
    const Scenario sc = at_epoch_zero(name);
    const World world = build_world(sc);
    const Walker& w = *world.walker;
    const Eigen::Vector3d fwd = signed_axis(sc.sensor.forward_axis);
    for (double t : {w.start_s() + 1.0, w.spin_end_s() + 1.0, w.end_s() - 0.5}) {
      const Eigen::Vector3d f = w.sensor_at(t).sensor_to_world * fwd;
      const double yaw = std::atan2(f.y(), f.x());
      const double yaw0 = sc.sensor.mounting_yaw_deg * M_PI / 180;
      const double lean = sc.walker.lean_deg * M_PI / 180;
      const double expected = w.nominal_at(t).phi_rad + std::atan(std::tan(yaw0) / std::cos(lean));
      EXPECT_NEAR(std::remainder(yaw - expected, 2 * M_PI), 0.0, 1e-9) << name << " " << t;
    }
  }
}

}  // namespace
}  // namespace spinpdr::sim
