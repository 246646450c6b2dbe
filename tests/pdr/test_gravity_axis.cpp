#include "spinpdr/pdr/gravity_axis.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "spinpdr/core/units.h"

namespace spinpdr::pdr {
namespace {

constexpr double kRate_hz = 100.0;
constexpr double kT0_s = 1700000000.0;  // UNIX-epoch times, as rawlogs hold them
constexpr double kG_mps2 = core::kStandardGravity_mps2;

// Builds sensor-frame samples from body-frame specific force (x forward, y left, z up) with the
// mounting's own rotation, so that the samples follow exactly the convention the pipeline
// undoes in to_body(): at rest the body reads (0, 0, +g).
class Recording {
 public:
  Recording(const std::string& up_axis, const std::string& forward_axis)
      : sensor_from_body_(body_from_sensor(up_axis, forward_axis).transpose()) {}

  void add_body(const Eigen::Vector3d& body_acc_mps2) {
    core::ImuSample s;
    s.t_s = kT0_s + static_cast<double>(samples.size()) / kRate_hz;
    s.acc_mps2 = sensor_from_body_ * body_acc_mps2;
    s.has_acc = true;
    samples.push_back(s);
  }
  void still(double duration_s) {
    for (int i = 0; i < static_cast<int>(duration_s * kRate_hz); ++i) add_body({0, 0, kG_mps2});
  }
  // Steps at 1.8 Hz: |a| swings by +-2.5 m/s^2 vertically with a forward surge, as a chest
  // sensor sees them (peaks near 12.3 m/s^2, over the paper's 11 m/s^2 step threshold).
  void walk(double duration_s) {
    for (int i = 0; i < static_cast<int>(duration_s * kRate_hz); ++i) {
      const double phase = 2.0 * M_PI * 1.8 * static_cast<double>(i) / kRate_hz;
      add_body({1.5 * std::sin(phase + 0.7), 0.4 * std::sin(0.5 * phase),
                kG_mps2 + 2.5 * std::sin(phase)});
    }
  }
  std::optional<GravityAxis> check() const {
    GravityAxisCheck c;
    for (const auto& s : samples) c.update(s);
    return c.result();
  }

  std::vector<core::ImuSample> samples;

 private:
  Eigen::Matrix3d sensor_from_body_;
};

SensorParams sensor(const std::string& up, const std::string& forward) {
  SensorParams p;
  p.up_axis = up;
  p.forward_axis = forward;
  return p;
}

TEST(GravityAxis, UpAxisIsTheAxisTheStillAccelerometerReadsPlusGOn) {
  // The paper's chest mount: the sensor's +x points up, so a still sensor reads +g on x.
  Recording r("+x", "+z");
  r.still(2.0);
  EXPECT_NEAR(r.samples[0].acc_mps2.x(), kG_mps2, 1e-12);
  const auto g = r.check();
  ASSERT_TRUE(g);
  EXPECT_EQ(g->nearest_axis, "+x");
  EXPECT_NEAR(g->off_nearest_deg, 0.0, 1e-9);
  EXPECT_NEAR(g->mean_norm_mps2, kG_mps2, 1e-9);
  // The pipeline's own frame change maps the measured direction onto body up (+z).
  const Eigen::Vector3d body_up = body_from_sensor("+x", "+z") * g->up_sensor;
  EXPECT_TRUE(body_up.isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
}

TEST(GravityAxis, CorrectAxesGiveNoWarning) {
  for (const auto& [up, fwd] : std::vector<std::pair<std::string, std::string>>{
           {"+x", "+z"}, {"+y", "-z"}, {"+z", "+y"}, {"-z", "+x"}, {"-y", "+x"}}) {
    Recording r(up, fwd);
    r.walk(3.0);
    r.still(1.5);
    r.walk(5.0);
    const auto g = r.check();
    ASSERT_TRUE(g) << up;
    EXPECT_EQ(g->nearest_axis, up);
    EXPECT_NEAR(angle_from_axis_deg(*g, up), 0.0, 1e-6);
    EXPECT_FALSE(axes_warning(*g, sensor(up, fwd))) << up;
  }
}

TEST(GravityAxis, GravityAlongPlusYWithUpAxisPlusXWarnsNamingPlusY) {
  Recording r("+y", "-z");  // how the sensor really sits
  r.walk(12.3);
  r.still(2.0);
  const auto g = r.check();
  ASSERT_TRUE(g);
  EXPECT_EQ(g->nearest_axis, "+y");
  EXPECT_NEAR(angle_from_axis_deg(*g, "+x"), 90.0, 1e-6);
  // The stretch starts where walking stops; the sliding window may take in the last few walking
  // samples that happen to lie near g (a step's zero crossing), so allow 0.3 s (half a step).
  EXPECT_NEAR(g->since_first_s, 12.3, 0.3);
  EXPECT_NEAR(g->t_s, kT0_s + g->since_first_s, 1e-6);
  const auto w = axes_warning(*g, sensor("+x", "-z"));
  ASSERT_TRUE(w);
  EXPECT_EQ(w->rfind("gravity lies along +y (90 deg from up_axis = +x while still at 12.", 0), 0u)
      << *w;
  EXPECT_NE(w->find("write up_axis = +y in [sensor]"), std::string::npos) << *w;
  EXPECT_EQ(w->find("forward_axis"), std::string::npos) << *w;  // -z is perpendicular to +y
  EXPECT_EQ(w->find('\n'), std::string::npos);
}

TEST(GravityAxis, GravityAlongMinusZWarnsNamingMinusZ) {
  Recording r("-z", "+y");
  r.still(1.5);
  const auto g = r.check();
  ASSERT_TRUE(g);
  EXPECT_EQ(g->nearest_axis, "-z");
  const auto w = axes_warning(*g, sensor("+z", "+y"));  // the sign is wrong: 180 deg
  ASSERT_TRUE(w);
  EXPECT_NE(w->find("(180 deg from up_axis = +z"), std::string::npos) << *w;
  EXPECT_NE(w->find("write up_axis = -z in [sensor]"), std::string::npos) << *w;
}

TEST(GravityAxis, SuggestedUpAlongForwardAxisSaysForwardMustChangeToo) {
  // Up and forward swapped: the sensor's +z is up, the config says up +x and forward +z.
  Recording r("+z", "+x");
  r.still(1.5);
  const auto g = r.check();
  ASSERT_TRUE(g);
  const auto w = axes_warning(*g, sensor("+x", "+z"));
  ASSERT_TRUE(w);
  EXPECT_NE(w->find("write up_axis = +z in [sensor], and a forward_axis perpendicular to it "
                    "(+x, -x, +y or -y; forward_axis = +z is not)"),
            std::string::npos)
      << *w;
}

TEST(GravityAxis, WalkWithoutAStillStretchGivesNothing) {
  Recording r("+x", "+z");
  r.walk(60.0);
  EXPECT_FALSE(r.check());
  EXPECT_FALSE(Recording("+x", "+z").check());  // and no samples at all
}

TEST(GravityAxis, StillHandWithTremorIsStill) {
  // A phone held in front of the body: white noise of 0.1 m/s^2 per axis (sensor noise and
  // tremor above 20 Hz), a 10 Hz physiological tremor of 0.15 m/s^2 amplitude per axis, and the
  // hand swaying by 5 deg at 0.3 Hz. |a| then spreads by about +-0.35 m/s^2 at worst.
  std::mt19937_64 rng(22);
  std::normal_distribution<double> noise(0.0, 0.1);
  const Eigen::Matrix3d sensor_from_body = body_from_sensor("+z", "+y").transpose();
  GravityAxisCheck check;
  for (int i = 0; i < 300; ++i) {
    const double t = static_cast<double>(i) / kRate_hz;
    const double sway_rad = 5.0 * M_PI / 180.0 * std::sin(2.0 * M_PI * 0.3 * t);
    const Eigen::Vector3d tilted =
        Eigen::AngleAxisd(sway_rad, Eigen::Vector3d::UnitX()) * Eigen::Vector3d(0, 0, kG_mps2);
    const double tremor = 0.15 * std::sin(2.0 * M_PI * 10.0 * t);
    const Eigen::Vector3d body = tilted + Eigen::Vector3d(tremor, -tremor, 0.5 * tremor) +
                                 Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    core::ImuSample s;
    s.t_s = kT0_s + t;
    s.acc_mps2 = sensor_from_body * body;
    s.has_acc = true;
    check.update(s);
  }
  const auto g = check.result();
  ASSERT_TRUE(g);
  EXPECT_EQ(g->nearest_axis, "+z");
  // The mean direction lies within the sway's 5 deg; the noise averages out over 100 samples.
  EXPECT_LT(g->off_nearest_deg, 5.0);
  EXPECT_NEAR(g->since_first_s, 0.0, 1e-9);  // still from the first sample
  EXPECT_FALSE(axes_warning(*g, sensor("+z", "+y")));
}

TEST(GravityAxis, NonFiniteSamplesRestartTheStretchAndDoNotCrash) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  // A NaN every 0.5 s: no NaN-free second, so no still stretch.
  Recording r("+x", "+z");
  r.still(5.0);
  for (std::size_t i = 0; i < r.samples.size(); i += 50) r.samples[i].acc_mps2.y() = nan;
  EXPECT_FALSE(r.check());
  // All NaN, and NaN or Inf times.
  Recording bad("+x", "+z");
  bad.still(3.0);
  for (auto& s : bad.samples) s.acc_mps2 = Eigen::Vector3d::Constant(nan);
  EXPECT_FALSE(bad.check());
  for (auto& s : r.samples) s.t_s = inf;
  EXPECT_FALSE(r.check());
  // A clean second after the damage is found, starting after the last NaN.
  Recording later("+x", "+z");
  later.still(3.0);
  for (std::size_t i = 0; i <= 100; i += 20) later.samples[i].acc_mps2.z() = nan;
  const auto g = later.check();
  ASSERT_TRUE(g);
  EXPECT_EQ(g->nearest_axis, "+x");
  EXPECT_GT(g->since_first_s, 1.0);
  EXPECT_TRUE(g->up_sensor.allFinite());
}

TEST(GravityAxis, NotStillWhenNotGravityOrTurningOrGappy) {
  // A file in g instead of m/s^2 reads |a| = 1: not a still stretch in SI units.
  Recording in_g("+x", "+z");
  in_g.still(3.0);
  for (auto& s : in_g.samples) s.acc_mps2 /= kG_mps2;
  EXPECT_FALSE(in_g.check());
  // Turning the phone over by 90 deg a second keeps |a| = g but moves gravity.
  Recording turning("+x", "+z");
  for (int i = 0; i < 300; ++i) {
    const double angle_rad = M_PI / 2.0 * static_cast<double>(i) / kRate_hz;
    turning.add_body({kG_mps2 * std::sin(angle_rad), 0.0, kG_mps2 * std::cos(angle_rad)});
  }
  EXPECT_FALSE(turning.check());
  // Samples 0.3 s apart: nothing is known about what happened in between.
  Recording sparse("+x", "+z");
  sparse.still(5.0);
  std::vector<core::ImuSample> kept;
  for (std::size_t i = 0; i < sparse.samples.size(); i += 30) kept.push_back(sparse.samples[i]);
  sparse.samples = kept;
  EXPECT_FALSE(sparse.check());
}

TEST(GravityAxis, ResetForgetsTheStretchAndSamplesWithoutAccAreSkipped) {
  Recording r("+y", "+x");
  r.still(1.5);
  GravityAxisCheck c;
  core::ImuSample mag_only;
  mag_only.t_s = kT0_s - 2.0;
  c.update(mag_only);  // the clock starts here, but it holds no accelerometer
  for (const auto& s : r.samples) c.update(s);
  ASSERT_TRUE(c.result());
  EXPECT_NEAR(c.result()->since_first_s, 2.0, 1e-6);
  EXPECT_NEAR(c.result()->duration_s, 1.0, 0.011);  // the shortest run spanning window_s
  c.reset();
  EXPECT_FALSE(c.result());
}

TEST(GravityAxis, SensorTiltedBetweenAxesSaysNoAxisFits) {
  GravityAxis g;
  g.up_sensor = Eigen::Vector3d(1.0, 1.0, 0.0).normalized();
  g.nearest_axis = nearest_signed_axis(g.up_sensor);
  g.off_nearest_deg = angle_from_axis_deg(g, g.nearest_axis);
  g.since_first_s = 4.0;
  EXPECT_NEAR(g.off_nearest_deg, 45.0, 1e-9);
  const auto w = axes_warning(g, sensor("+z", "+x"));
  ASSERT_TRUE(w);
  EXPECT_NE(w->find("no up_axis fits"), std::string::npos) << *w;
  EXPECT_NE(w->find("(90 deg from up_axis = +z while still at 4.0 s)"), std::string::npos) << *w;
}

TEST(GravityAxis, WarningThresholdIsThirtyDegrees) {
  GravityAxis g;
  g.nearest_axis = "+x";
  for (const double tilt_deg : {29.0, 31.0}) {
    g.up_sensor =
        Eigen::Vector3d(std::cos(tilt_deg * M_PI / 180), 0, std::sin(tilt_deg * M_PI / 180));
    g.off_nearest_deg = tilt_deg;
    // 31 deg from +x is still nearer +x than +z: the tilted-mount message.
    EXPECT_EQ(axes_warning(g, sensor("+x", "+z")).has_value(), tilt_deg > 30.0) << tilt_deg;
  }
}

TEST(GravityAxis, NearestAxisAndAngles) {
  EXPECT_EQ(nearest_signed_axis({0.1, -0.9, 0.3}), "-y");
  EXPECT_EQ(nearest_signed_axis({0.0, 0.0, 2.0}), "+z");
  EXPECT_EQ(nearest_signed_axis({-5.0, 1.0, 1.0}), "-x");
  EXPECT_NEAR(angle_between_deg({1, 0, 0}, {0, 3, 0}), 90.0, 1e-12);
  EXPECT_NEAR(angle_between_deg({1, 0, 0}, {-2, 0, 0}), 180.0, 1e-12);
  EXPECT_NEAR(angle_between_deg({1, 1e-9, 0}, {1, 0, 0}), 1e-9 * 180.0 / M_PI, 1e-18);
  GravityAxis g;
  g.nearest_axis = "+y";
  g.since_first_s = 12.34;
  g.off_nearest_deg = 0.84;
  EXPECT_EQ(describe_gravity_axis(g), "+y (at 12.3 s, 0.8 deg off)");
}

}  // namespace
}  // namespace spinpdr::pdr
