// What the written rawlog says, against what the physics demands (read back from the files).
#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>

#include "sim_test_util.h"

namespace spinpdr::sim {
namespace {

using test::SimRun;

Eigen::Vector3d vec3(const nlohmann::json& j) {
  return Eigen::Vector3d(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
}
Eigen::Matrix3d mat3(const nlohmann::json& j) {
  Eigen::Matrix3d m;
  for (int k = 0; k < 9; ++k) m(k / 3, k % 3) = j[k].get<double>();
  return m;
}

bool standing(const nlohmann::json& meta, double t) {
  const double s0 = meta["spin_window_s"][0], s1 = meta["spin_window_s"][1];
  const double w0 = meta["walk_start_s"], w1 = meta["walk_end_s"];
  return t < s0 - 0.05 || (t > s1 + 0.05 && t < w0 - 0.05) || t > w1 + 0.05;
}

TEST(SimulatedSensors, StandingStillTheAccelerometerReadsGWithinItsNoise) {
  const SimRun& run = test::simulated("paper_loop150");
  const double sd = run.meta["noise"]["acc_noise_mps2"];  // ellipse_n: 5 mg
  double sum = 0.0;
  int n = 0;
  for (const auto& s : run.samples) {
    if (!standing(run.meta, s.t_s)) continue;
    // |a| - g is the noise along the gravity direction, N(0, sd) to first order: 5 sd is
    // exceeded once in 1.7 million samples.
    ASSERT_NEAR(s.acc_mps2.norm(), 9.80665, 5.0 * sd) << s.t_s;
    sum += s.acc_mps2.norm();
    ++n;
  }
  ASSERT_GT(n, 600);  // 3 + 3 + 3 s at 100 Hz, less the margins
  EXPECT_NEAR(sum / n, 9.80665, 4.0 * sd / std::sqrt(n));
}

// The gyro projected on the vertical (the standing accelerometer's direction in sensor axes,
// which the spin keeps since it turns about the vertical), integrated over the spin window.
double integrated_vertical_rate(const SimRun& run) {
  Eigen::Vector3d up = Eigen::Vector3d::Zero();
  const double s0 = run.meta["spin_window_s"][0], s1 = run.meta["spin_window_s"][1];
  for (const auto& s : run.samples)
    if (s.t_s < s0 - 0.1) up += s.acc_mps2;
  up.normalize();
  double angle = 0.0;
  for (std::size_t k = 1; k < run.samples.size(); ++k) {
    const auto &a = run.samples[k - 1], &b = run.samples[k];
    if (b.t_s < s0 - 0.5 || a.t_s > s1 + 0.5) continue;
    angle += 0.5 * (a.gyr_radps + b.gyr_radps).dot(up) * (b.t_s - a.t_s);
  }
  return angle;
}

TEST(SimulatedSensors, SpinIntegratesToTurnsTimesTwoPiWithinOnePercent) {
  // ccw with the Ellipse-N profile; cw with a phone (0.5 deg/s bias, jitter, dropped samples).
  const SimRun& paper = test::simulated("paper_loop150");
  EXPECT_NEAR(integrated_vertical_rate(paper), 3 * 2 * M_PI, 0.01 * 3 * 2 * M_PI);
  const SimRun& indoor = test::simulated("indoor_disturbed");
  EXPECT_EQ(indoor.meta["spin_direction"], "cw");
  EXPECT_NEAR(integrated_vertical_rate(indoor), -3 * 2 * M_PI, 0.01 * 3 * 2 * M_PI);
}

std::vector<double> calibrated_norm_residuals(const SimRun& run) {
  const Eigen::Vector3d h = vec3(run.meta["hard_iron"]);
  const Eigen::Matrix3d S_inv = mat3(run.meta["soft_iron"]).inverse();
  const double F = run.meta["earth_field"]["intensity_uT"];
  std::vector<double> r;
  for (const auto& s : run.samples) r.push_back((S_inv * (s.mag_uT - h)).norm() - F);
  return r;
}

TEST(SimulatedSensors, MagnetometerNormIsConstantOnceTheTrueIronIsRemoved) {
  const SimRun& run = test::simulated("paper_loop150");
  ASSERT_TRUE(run.meta["anomalies"].empty());
  const double sd = run.meta["noise"]["mag_noise_uT"];
  // S^-1 stretches the noise by at most 1/0.97 here; 6 sd over 14000 samples.
  double sum2 = 0.0;
  const auto r = calibrated_norm_residuals(run);
  for (double x : r) {
    ASSERT_LT(std::abs(x), 6.0 * sd / 0.97);
    sum2 += x * x;
  }
  EXPECT_LT(std::sqrt(sum2 / r.size()), 1.2 * sd);
  // Without removing the iron the norm swings by tens of uT, so the check above has teeth.
  double lo = 1e9, hi = -1e9;
  for (const auto& s : run.samples)
    lo = std::min(lo, s.mag_uT.norm()), hi = std::max(hi, s.mag_uT.norm());
  EXPECT_GT(hi - lo, 10.0);
}

TEST(SimulatedSensors, AnomaliesDisturbTheCalibratedNorm) {
  const SimRun& run = test::simulated("indoor_disturbed");
  ASSERT_GE(run.meta["anomalies"].size(), 10u);
  double worst = 0.0;
  for (double x : calibrated_norm_residuals(run)) worst = std::max(worst, std::abs(x));
  EXPECT_GT(worst, 5.0);  // well above the 0.6 uT noise
}

TEST(SimulatedSensors, ClosedRouteGroundTruthEndsWithinOneCentimetreOfItsStart) {
  for (const char* name : {"paper_loop150", "indoor_disturbed"}) {
    const SimRun& run = test::simulated(name);
    ASSERT_TRUE(run.meta["route"]["closed"].get<bool>());
    const auto& a = run.truth.front().pose;
    const auto& b = run.truth.back().pose;
    EXPECT_LT(std::hypot(b.x() - a.x(), b.y() - a.y()), 0.01) << name;
    // The ground truth walks the stated distance (its chord sum, at 100 Hz, matches the
    // path length within a millimetre per corner).
    double length = 0.0;
    for (std::size_t k = 1; k < run.truth.size(); ++k)
      length += std::hypot(run.truth[k].pose.x() - run.truth[k - 1].pose.x(),
                           run.truth[k].pose.y() - run.truth[k - 1].pose.y());
    EXPECT_NEAR(length, run.meta["distance_m"].get<double>(), 0.01) << name;
  }
}

TEST(SimulatedSensors, GroundTruthHeadingIsTheDirectionOfTravelWhileWalking) {
  const SimRun& run = test::simulated("paper_loop150");
  int checked = 0;
  for (std::size_t k = 1; k + 1 < run.truth.size(); ++k) {
    const auto &a = run.truth[k - 1], &b = run.truth[k + 1];
    const double dx = b.pose.x() - a.pose.x(), dy = b.pose.y() - a.pose.y();
    if (std::hypot(dx, dy) / (b.t_s - a.t_s) < 0.5) continue;
    // Central chord of a curve bends from the tangent by under kappa * ds / 2 ~ 0.01 rad.
    ASSERT_NEAR(std::remainder(std::atan2(dy, dx) - run.truth[k].pose.phi(), 2 * M_PI), 0.0, 0.01);
    ++checked;
  }
  EXPECT_GT(checked, 10000);
}

TEST(SimulatedSensors, StepCountIsTheNumberOfStepCycles) {
  const SimRun& run = test::simulated("paper_loop150");
  const std::size_t steps = run.meta["steps"];
  EXPECT_EQ(run.steps.size(), steps);
  double sum = 0.0;
  for (const auto& s : run.steps) sum += *s.length_m;
  EXPECT_NEAR(sum, run.meta["distance_m"].get<double>(), 1e-9);
  // Count the cycles in the motion itself: the torso's vertical acceleration peaks above
  // 2 m/s^2 once per step (4 m/s^2 at heel strike; the second harmonic keeps mid-stance below
  // 0), each peak within 30 ms of the step time the steps file gives (10 ms but for the first
  // step, whose top is flattened by the fade-in). Tops closer than 0.2 s are one peak.
  const World world = build_world(test::load("paper_loop150", {"scenario.start_time_s=0"}));
  const Walker& w = *world.walker;
  std::vector<double> peaks;
  double prev = 0.0, prev2 = 0.0;
  for (double t = w.start_s(); t < w.end_s(); t += 0.001) {
    const double az = w.gait_at(t).vertical_m.dd;
    if (prev > 2.0 && prev >= prev2 && prev > az) {
      if (!peaks.empty() && t - peaks.back() < 0.2) peaks.pop_back();  // the later top wins
      peaks.push_back(t - 0.001);
    }
    prev2 = prev, prev = az;
  }
  ASSERT_EQ(peaks.size(), steps);
  for (std::size_t k = 0; k < steps; ++k)
    EXPECT_NEAR(peaks[k], w.steps()[k].t_s, k == 0 ? 0.030 : 0.010) << k;
}

}  // namespace
}  // namespace spinpdr::sim
