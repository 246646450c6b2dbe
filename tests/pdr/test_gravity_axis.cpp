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
  // Turns the sensor about body x at rate_degps for duration_s, from where it stands now.
  void turn(double rate_degps, double duration_s) {
    for (int i = 0; i < static_cast<int>(duration_s * kRate_hz); ++i) {
      tilt_rad_ += rate_degps * M_PI / 180.0 / kRate_hz;
      add_body({0.0, kG_mps2 * std::sin(tilt_rad_), kG_mps2 * std::cos(tilt_rad_)});
    }
  }

  std::vector<core::ImuSample> samples;

 private:
  Eigen::Matrix3d sensor_from_body_;
  double tilt_rad_ = 0.0;
};

const std::vector<std::string> kLevel = {"spincal", "magnetic"};  // as the run passes them
const std::vector<std::string> kNone;

// A measured direction `tilt_deg` from +z towards +y, as a phone held in front of the face.
GravityAxis tilted_from_z(double tilt_deg) {
  GravityAxis g;
  const double r = tilt_deg * M_PI / 180.0;
  g.up_sensor = Eigen::Vector3d(0.0, std::sin(r), std::cos(r));
  g.nearest_axis = nearest_signed_axis(g.up_sensor);
  g.off_nearest_deg = angle_from_axis_deg(g, g.nearest_axis);
  g.duration_s = 200.0;
  return g;
}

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
  EXPECT_NEAR(g->direction_spread_deg, 0.0, 1e-4);
  EXPECT_EQ(g->blocks, 1u);  // 2 s: one complete block, the second still open
  EXPECT_NEAR(g->t_s, kT0_s, 1e-9);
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
    EXPECT_FALSE(axes_warning(*g, sensor(up, fwd), kLevel)) << up;
  }
}

TEST(GravityAxis, AWalkAveragesToGravityAndItsStepsAreNoSpread) {
  // Whole seconds of steps at 1.8 Hz: the surge and sway average out over the 20 blocks
  // (0.2 of a period at most is left over per block), and each block points up.
  Recording r("+z", "+y");
  r.walk(21.0);
  const auto g = r.check();
  ASSERT_TRUE(g);
  EXPECT_EQ(g->nearest_axis, "+z");
  EXPECT_LT(g->off_nearest_deg, 2.0);
  EXPECT_LT(g->direction_spread_deg, 3.0);
  EXPECT_EQ(g->blocks, 20u);
  EXPECT_FALSE(axes_warning(*g, sensor("+z", "+y"), kLevel));
}

TEST(GravityAxis, GravityAlongPlusYWithUpAxisPlusXWarnsNamingPlusY) {
  Recording r("+y", "-z");  // how the sensor really sits
  r.walk(12.0);
  r.still(2.5);
  const auto g = r.check();
  ASSERT_TRUE(g);
  EXPECT_EQ(g->nearest_axis, "+y");
  EXPECT_NEAR(angle_from_axis_deg(*g, "+x"), 90.0, 2.0);
  EXPECT_NEAR(g->duration_s, 14.0, 0.02);  // 14 complete blocks
  const auto w = axes_warning(*g, sensor("+x", "-z"), kNone);
  ASSERT_TRUE(w);
  EXPECT_EQ(w->rfind("gravity lies along +y (", 0), 0u) << *w;
  EXPECT_NE(w->find(" deg from up_axis = +x on average over the first 14 s)"), std::string::npos)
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
  const auto w = axes_warning(*g, sensor("+z", "+y"), kNone);  // the sign is wrong: 180 deg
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
  const auto w = axes_warning(*g, sensor("+x", "+z"), kNone);
  ASSERT_TRUE(w);
  EXPECT_NE(w->find("write up_axis = +z in [sensor], and a forward_axis perpendicular to it "
                    "(+x, -x, +y or -y; forward_axis = +z is not)"),
            std::string::npos)
      << *w;
}

TEST(GravityAxis, AHandHeldPhoneIsTiltedNotWrong) {
  // A phone held in front of the face leans 20-60 deg from its screen normal: not a wrong
  // up_axis (no line to write), but the level methods that are run are told they suffer.
  for (const double tilt_deg : {35.0, 55.0, 65.0}) {
    const auto g = tilted_from_z(tilt_deg);
    const auto w = axes_warning(g, sensor("+z", "+y"), kLevel);
    ASSERT_TRUE(w) << tilt_deg;
    EXPECT_EQ(w->rfind("the sensor leans " + std::to_string(static_cast<int>(tilt_deg)) +
                           " deg from up_axis = +z (a phone held in the hand?): spincal and "
                           "magnetic take its two horizontal axes as level",
                       0),
              0u)
        << *w;
    EXPECT_EQ(w->find("write up_axis"), std::string::npos) << *w;
    // Without a level method in the run the tilt harms nothing: no word.
    EXPECT_FALSE(axes_warning(g, sensor("+z", "+y"), kNone)) << tilt_deg;
  }
  const auto one = axes_warning(tilted_from_z(40.0), sensor("+z", "+y"), {"magnetic"});
  ASSERT_TRUE(one);
  EXPECT_NE(one->find("magnetic takes its two horizontal axes as level and its heading is"),
            std::string::npos)
      << *one;
  // The remedy, when the run names the methods the tilt does not bias.
  const auto remedy =
      axes_warning(tilted_from_z(40.0), sensor("+z", "+y"), kLevel, {"spincal3d", "live"});
  ASSERT_TRUE(remedy);
  EXPECT_NE(remedy->find("biased by the tilt; spincal3d and live undo it"), std::string::npos)
      << *remedy;
  EXPECT_EQ(one->find("undo it"), std::string::npos) << *one;
}

TEST(GravityAxis, ThresholdsAreThirtyDegreesTiltedAndSeventyWrong) {
  EXPECT_FALSE(axes_warning(tilted_from_z(29.0), sensor("+z", "+y"), kLevel));
  const auto tilted = axes_warning(tilted_from_z(31.0), sensor("+z", "+y"), kLevel);
  ASSERT_TRUE(tilted);
  EXPECT_EQ(tilted->rfind("the sensor leans 31 deg", 0), 0u) << *tilted;
  const auto at69 = axes_warning(tilted_from_z(69.0), sensor("+z", "+x"), kLevel);
  ASSERT_TRUE(at69);
  EXPECT_EQ(at69->find("write up_axis"), std::string::npos) << *at69;
  const auto at71 = axes_warning(tilted_from_z(71.0), sensor("+z", "+x"), kNone);
  ASSERT_TRUE(at71);
  EXPECT_NE(at71->find("gravity lies along +y (71 deg from up_axis = +z"), std::string::npos)
      << *at71;
  EXPECT_NE(at71->find("write up_axis = +y in [sensor]"), std::string::npos) << *at71;
}

TEST(GravityAxis, SensorTiltedBetweenAxesSaysNoAxisFits) {
  GravityAxis g;
  g.up_sensor = Eigen::Vector3d(1.0, 1.0, 0.0).normalized();
  g.nearest_axis = nearest_signed_axis(g.up_sensor);
  g.off_nearest_deg = angle_from_axis_deg(g, g.nearest_axis);
  g.duration_s = 4.0;
  EXPECT_NEAR(g.off_nearest_deg, 45.0, 1e-9);
  const auto w = axes_warning(g, sensor("+z", "+x"), kNone);
  ASSERT_TRUE(w);
  EXPECT_NE(w->find("no up_axis fits"), std::string::npos) << *w;
  EXPECT_NE(w->find("(90 deg from up_axis = +z on average over the first 4 s)"), std::string::npos)
      << *w;
}

TEST(GravityAxis, ASensorThatTurnsOverIsNotJudged) {
  // Turned over twice about x at 60 deg/s (a phone tumbling in a pocket): the blocks point
  // every way, and their mean says nothing about which axis is up. Held 90 deg over instead, the
  // sensor is steady and the wrong axis is named.
  Recording over("+z", "+y");
  over.turn(60.0, 12.0);
  const auto g = over.check();
  ASSERT_TRUE(g);
  EXPECT_GT(g->direction_spread_deg, kSteadyDirectionSpread_deg);
  EXPECT_FALSE(axes_warning(*g, sensor("+z", "+y"), kLevel));

  Recording held("+z", "+y");
  held.turn(90.0, 1.0);
  held.turn(0.0, 10.0);
  const auto h = held.check();
  ASSERT_TRUE(h);
  EXPECT_LT(h->direction_spread_deg, kSteadyDirectionSpread_deg);
  EXPECT_TRUE(axes_warning(*h, sensor("+z", "+y"), kNone));
}

TEST(GravityAxis, StillHandWithTremorPointsUp) {
  // A phone held in front of the body: white noise of 0.1 m/s^2 per axis (sensor noise and
  // tremor above 20 Hz), a 10 Hz physiological tremor of 0.15 m/s^2 amplitude per axis, and the
  // hand swaying by 5 deg at 0.3 Hz.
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
  EXPECT_LT(g->off_nearest_deg, 5.0);  // within the sway; the noise averages out
  EXPECT_LT(g->direction_spread_deg, 5.0);
  EXPECT_FALSE(axes_warning(*g, sensor("+z", "+y"), kLevel));
}

TEST(GravityAxis, NonFiniteAndBackwardSamplesAreSkipped) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  // A NaN every 0.5 s: the rest still point along +x.
  Recording r("+x", "+z");
  r.still(5.0);
  for (std::size_t i = 0; i < r.samples.size(); i += 50) r.samples[i].acc_mps2.y() = nan;
  const auto g = r.check();
  ASSERT_TRUE(g);
  EXPECT_EQ(g->nearest_axis, "+x");
  EXPECT_TRUE(g->up_sensor.allFinite());
  EXPECT_EQ(g->samples, 400u - 8u);  // four complete blocks, two NaN in each
  // A sample back in time is dropped, not taken as the start of a new clock.
  Recording back = r;
  back.samples.insert(back.samples.begin() + 250, back.samples[10]);
  ASSERT_TRUE(back.check());
  EXPECT_EQ(back.check()->samples, g->samples);
  // All NaN, and NaN or Inf times: nothing.
  Recording bad("+x", "+z");
  bad.still(3.0);
  for (auto& s : bad.samples) s.acc_mps2 = Eigen::Vector3d::Constant(nan);
  EXPECT_FALSE(bad.check());
  for (auto& s : r.samples) s.t_s = inf;
  EXPECT_FALSE(r.check());
}

TEST(GravityAxis, UnitsDoNotMatterButSparseOrShortRecordingsGiveNothing) {
  // A file in g instead of m/s^2 points the same way.
  Recording in_g("+x", "+z");
  in_g.still(3.0);
  for (auto& s : in_g.samples) s.acc_mps2 /= kG_mps2;
  ASSERT_TRUE(in_g.check());
  EXPECT_EQ(in_g.check()->nearest_axis, "+x");
  EXPECT_NEAR(in_g.check()->mean_norm_mps2, 1.0, 1e-9);
  // Samples 0.3 s apart: no block holds enough of them to average a step out.
  Recording sparse("+x", "+z");
  sparse.still(5.0);
  std::vector<core::ImuSample> kept;
  for (std::size_t i = 0; i < sparse.samples.size(); i += 30) kept.push_back(sparse.samples[i]);
  sparse.samples = kept;
  EXPECT_FALSE(sparse.check());
  // Under a second: no complete block; and no samples at all.
  Recording short_one("+x", "+z");
  short_one.still(0.9);
  EXPECT_FALSE(short_one.check());
  EXPECT_FALSE(Recording("+x", "+z").check());
}

TEST(GravityAxis, OnlyTheSpanIsAveragedAndResetForgetsIt) {
  // Right for the first 300 s, then the sensor falls over: the check is done by then.
  Recording r("+y", "+x");
  r.still(301.0);
  Recording fallen("+x", "+y");
  fallen.still(100.0);
  GravityAxisCheck c;
  for (const auto& s : r.samples) c.update(s);
  for (auto s : fallen.samples) {
    s.t_s += 301.0;
    c.update(s);
  }
  EXPECT_TRUE(c.done());
  ASSERT_TRUE(c.result());
  EXPECT_EQ(c.result()->nearest_axis, "+y");
  EXPECT_NEAR(c.result()->off_nearest_deg, 0.0, 1e-9);
  EXPECT_NEAR(c.result()->duration_s, 299.99, 0.011);  // 300 complete blocks
  // Samples without an accelerometer are skipped; reset forgets everything.
  core::ImuSample mag_only;
  mag_only.t_s = kT0_s - 2.0;
  GravityAxisCheck d;
  d.update(mag_only);
  for (const auto& s : fallen.samples) d.update(s);
  ASSERT_TRUE(d.result());
  EXPECT_NEAR(d.result()->t_s, kT0_s, 1e-9);
  d.reset();
  EXPECT_FALSE(d.result());
  EXPECT_FALSE(d.done());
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
  g.duration_s = 299.99;
  g.off_nearest_deg = 0.84;
  EXPECT_EQ(describe_gravity_axis(g), "+y (0.8 deg off, mean over 300.0 s)");
}

}  // namespace
}  // namespace spinpdr::pdr
