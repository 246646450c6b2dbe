#include "spinpdr/pdr/mounting.h"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <stdexcept>

#include "spinpdr/config/section.h"

namespace spinpdr::pdr {
namespace {

TEST(Mounting, EveryPerpendicularPairIsARotation) {
  const std::vector<std::string> axes = {"+x", "-x", "+y", "-y", "+z", "-z"};
  int pairs = 0;
  for (const auto& up : axes) {
    for (const auto& fwd : axes) {
      if (up[1] == fwd[1]) {
        EXPECT_THROW(body_from_sensor(up, fwd), std::invalid_argument) << up << " " << fwd;
        continue;
      }
      const auto r = body_from_sensor(up, fwd);
      EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
      EXPECT_TRUE((r * r.transpose()).isIdentity(1e-12));
      EXPECT_EQ(r * parse_axis(up), Eigen::Vector3d(0, 0, 1));
      EXPECT_EQ(r * parse_axis(fwd), Eigen::Vector3d(1, 0, 0));
      ++pairs;
    }
  }
  EXPECT_EQ(pairs, 24);
}

TEST(Mounting, PaperChestMountMapsSensorXUpAndZForward) {
  const auto r = body_from_sensor("+x", "+z");
  core::ImuSample s;
  s.acc_mps2 = {9.81, 0.0, 0.0};
  s.mag_uT = {-40.0, 5.0, 20.0};
  s.has_acc = s.has_mag = true;
  const auto b = to_body(s, r);
  EXPECT_EQ(b.acc_mps2, Eigen::Vector3d(0, 0, 9.81));
  // forward = sensor z, left = up x forward = x x z = -y, up = sensor x
  EXPECT_EQ(b.mag_uT, Eigen::Vector3d(20.0, -5.0, -40.0));
  EXPECT_TRUE(b.has_acc && b.has_mag && !b.has_gyr);
}

TEST(Mounting, SensorSectionIsValidated) {
  EXPECT_THROW(parse_axis("x"), std::invalid_argument);
  EXPECT_THROW(parse_axis("+w"), std::invalid_argument);
  const auto ok = config::Ini::parse("[sensor]\nup_axis = -z\nforward_axis = +y\n", "r.ini", ".");
  const auto p = SensorParams::load(ok);
  EXPECT_EQ(p.up_axis, "-z");
  const auto bad = config::Ini::parse("[sensor]\nup_axis = +x\nforward_axis = -x\n", "r.ini", ".");
  EXPECT_THROW(SensorParams::load(bad), config::ConfigError);
  const auto typo = config::Ini::parse("[sensor]\nup_axes = +x\n", "r.ini", ".");
  EXPECT_THROW(SensorParams::load(typo), config::ConfigError);
}

}  // namespace
}  // namespace spinpdr::pdr
