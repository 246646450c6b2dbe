#include "spinpdr/pdr/heuristic.h"

#include <gtest/gtest.h>

#include <cmath>

#include "spinpdr/config/ini.h"
#include "spinpdr/core/angles.h"

namespace spinpdr::pdr {
namespace {

constexpr double kDeg = M_PI / 180.0;

// A level walker on a square (4 sides of 40 s, 90 deg left turns of 2 s) starting east, seen
// by a gyro with a constant bias on the vertical axis and a +-3 deg stride sway of the yaw.
// Calls `check(t, true_heading, estimator)` once a second while walking straight.
template <typename Check>
void walk_square(HeadingEstimator& h, double bias_radps, Check check) {
  const double rate = 100.0, side_s = 40.0, turn_s = 2.0;
  double t = 0.0;
  auto sample = [&](double yaw_rate) {
    BodySample s;
    s.t_s = t;
    s.has_acc = s.has_gyr = true;
    s.acc_mps2 = {0, 0, 9.81};
    s.gyr_radps = {0, 0, yaw_rate + bias_radps};
    h.update(s);
    t += 1.0 / rate;
  };
  sample(0.0);
  h.align_heading(0.0);
  for (int side = 0; side < 4; ++side) {
    for (int i = 0; i < side_s * rate; ++i) {
      // sway: 3 deg amplitude at 0.9 Hz, as a rate
      sample(3 * kDeg * 2 * M_PI * 0.9 * std::cos(2 * M_PI * 0.9 * t));
      if (i % 100 == 0 && i > 1000) check(t, side * M_PI / 2, h);
    }
    for (int i = 0; i < turn_s * rate; ++i) sample(M_PI / 2 / turn_s);
  }
}

TEST(Heuristic, RemovesGyroDriftOnARectilinearWalk) {
  // 0.5 deg/s of bias: the plain gyro heading is 88 deg off after 176 s.
  HeuristicParams p;
  HeuristicHeading hde(p);
  double worst = 0.0;
  walk_square(hde, 0.5 * kDeg, [&](double, double truth, const HeadingEstimator& h) {
    worst = std::max(worst, std::abs(core::wrap_pi(*h.heading_rad() - truth)));
  });
  // Stride sway alone is +-3 deg; the residual pull lags the bias by about a degree.
  EXPECT_LT(worst, 6.0 * kDeg) << worst / kDeg << " deg";

  RotationVectorHeading gyro;
  double gyro_final = 0.0;
  walk_square(gyro, 0.5 * kDeg, [&](double, double truth, const HeadingEstimator& h) {
    gyro_final = std::abs(core::wrap_pi(*h.heading_rad() - truth));
  });
  EXPECT_GT(gyro_final, 60.0 * kDeg);
}

TEST(Heuristic, LeavesAnUnbiasedGyroAlone) {
  HeuristicHeading hde(HeuristicParams{});
  double worst = 0.0;
  walk_square(hde, 0.0, [&](double, double truth, const HeadingEstimator& h) {
    worst = std::max(worst, std::abs(core::wrap_pi(*h.heading_rad() - truth)));
  });
  // The 3 deg sway, plus the pull from 1 s block means that do not span whole sway cycles
  // (3 deg x |sin(pi f T) / (pi f T)| = 1 deg at f = 0.9 Hz, T = 1 s).
  EXPECT_LT(worst, 4.5 * kDeg) << worst / kDeg << " deg";
}

TEST(Heuristic, ParamsAreValidated) {
  const auto ok =
      config::Ini::parse("[heuristic]\ndirections = 8\ngrid_deg = 12.5\n", "r.ini", ".");
  const auto p = HeuristicParams::load(ok);
  EXPECT_EQ(p.directions, 8);
  EXPECT_EQ(p.grid_deg, "12.5");
  for (const char* bad : {"[heuristic]\ndirections = 6\n", "[heuristic]\ngrid_deg = north\n",
                          "[heuristic]\ngain = 2\n"}) {
    EXPECT_THROW(HeuristicParams::load(config::Ini::parse(bad, "r.ini", ".")), config::ConfigError)
        << bad;
  }
}

}  // namespace
}  // namespace spinpdr::pdr
