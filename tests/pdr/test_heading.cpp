#include "spinpdr/pdr/heading.h"

#include <gtest/gtest.h>

#include <cmath>

#include "spinpdr/core/angles.h"
#include "spinpdr/pdr/angles.h"
#include "spinpdr/pdr/dead_reckoning.h"

namespace spinpdr::pdr {
namespace {

// The body-frame horizontal field of a level walker facing psi (CCW from east) under a field
// of horizontal strength h_uT pointing declination_deg east of north.
Eigen::Vector2d field_facing(double psi_rad, double h_uT, double declination_rad) {
  const Eigen::Vector2d north_en(std::sin(declination_rad), std::cos(declination_rad));
  const Eigen::Vector2d forward(std::cos(psi_rad), std::sin(psi_rad));
  const Eigen::Vector2d left(-std::sin(psi_rad), std::cos(psi_rad));
  return h_uT * Eigen::Vector2d(north_en.dot(forward), north_en.dot(left));
}

TEST(Heading, FieldFormulaRecoversEveryHeading) {
  for (double decl_deg : {0.0, 12.0, -7.5}) {
    const double decl = decl_deg * M_PI / 180.0;
    for (int k = -18; k < 18; ++k) {
      const double psi = k * 10.0 * M_PI / 180.0;
      const auto m = field_facing(psi, 20.0, decl);
      EXPECT_NEAR(core::wrap_pi(heading_from_field_rad(m.x(), m.y(), decl) - psi), 0.0, 1e-12)
          << "psi " << psi << " decl " << decl_deg;
    }
  }
  // Facing north with no declination: the field points forward.
  EXPECT_NEAR(heading_from_field_rad(1.0, 0.0, 0.0), M_PI / 2, 1e-15);
}

TEST(Heading, MagneticHeadingAppliesTheCalibration) {
  HorizontalCalibration cal;
  cal.centre_uT = {15.0, -8.0};
  cal.matrix << 1.0 / 1.3, 0.0, 0.0, 1.0;  // undoes a 1.3x stretch along forward
  MagneticHeading h(cal, 0.0);
  EXPECT_FALSE(h.heading_rad());
  const double psi = 0.7;
  const auto m = field_facing(psi, 20.0, 0.0);
  BodySample s;
  s.has_mag = true;
  s.mag_uT << 1.3 * m.x() + 15.0, m.y() - 8.0, -30.0;
  h.update(s);
  ASSERT_TRUE(h.heading_rad());
  EXPECT_NEAR(*h.heading_rad(), psi, 1e-12);
  h.reset();
  EXPECT_FALSE(h.heading_rad());
}

TEST(Angles, CircularMean) {
  CircularMean m;
  m.add(M_PI - 0.1);
  m.add(-M_PI + 0.1);
  EXPECT_NEAR(std::abs(m.mean_rad()), M_PI, 1e-12);  // not 0, as an arithmetic mean would say
  EXPECT_NEAR(m.resultant(), 2.0 * std::cos(0.1), 1e-12);
  // Weighted: 0 and pi/2 weighted 3 and 1 lean to 0 by atan(1/3); opposite angles cancel.
  CircularMean w;
  w.add(0.0, 3.0);
  w.add(M_PI / 2, 1.0);
  EXPECT_NEAR(w.mean_rad(), std::atan(1.0 / 3.0), 1e-12);
  CircularMean cancel;
  EXPECT_EQ(cancel.resultant(), 0.0);
  cancel.add(0.5, 2.0);
  cancel.add(0.5 + M_PI, 2.0);
  EXPECT_NEAR(cancel.resultant(), 0.0, 1e-12);
}

TEST(DeadReckoning, SquareWalkClosesAndSumsDistance) {
  DeadReckoning dr;
  core::Track track = {dr.start(0.0, 0.0)};
  double t = 0.0;
  for (int side = 0; side < 4; ++side) {
    for (int k = 0; k < 10; ++k) {
      dr.add_heading(side * M_PI / 2);
      track.push_back(dr.step(t += 0.5, 0.7));
    }
  }
  EXPECT_EQ(dr.pose().t_s, track.back().t_s);
  ASSERT_EQ(track.size(), 41u);
  EXPECT_NEAR(track[10].pose.x(), 7.0, 1e-12);
  EXPECT_NEAR(track.back().pose.x(), 0.0, 1e-9);
  EXPECT_NEAR(track.back().pose.y(), 0.0, 1e-9);
  EXPECT_NEAR(dr.distance_m(), 28.0, 1e-12);
}

}  // namespace
}  // namespace spinpdr::pdr
