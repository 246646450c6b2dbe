// The calibration motion and re-calibration jumps, on series written here.
#include "spinpdr/magcal/motion_window.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

namespace spinpdr::magcal {
namespace {

TEST(MotionWindow, FirstLongStretchOfFastRotationDespitePauses) {
  std::vector<double> t, rate;
  for (int i = 0; i < 10000; ++i) {  // 100 s at 100 Hz
    const double ts = i * 0.01;
    double r = 0.05;                                                // still
    if (ts >= 3.0 && ts < 30.0 && !(ts >= 12 && ts < 15)) r = 5.0;  // a tumble with a pause
    if (ts >= 60.0 && ts < 62.0) r = 2.0;                           // a quick walking turn
    t.push_back(ts);
    rate.push_back(r);
  }
  const auto w = detect_motion_window(t, rate, 1.0, 1.0, 5.0, 5.0);
  ASSERT_TRUE(w);
  // The 1 s centred average exceeds 1 rad/s once 0.19 s of the 5 rad/s are inside it
  // (5 f + 0.05 (1 - f) = 1): 0.31 s before the tumble starts and after it ends. One sample.
  EXPECT_NEAR(w->start_s, 2.69, 0.011);
  EXPECT_NEAR(w->end_s, 30.31, 0.011);
  EXPECT_EQ(w->end_index - w->first_index,
            static_cast<std::size_t>(std::lround((w->end_s - w->start_s) / 0.01)) + 1);
  // The 3 s pause is 2.4 s below 1 rad/s on average: a 2 s gap limit splits the tumble there,
  // and its first part (9.6 s) still qualifies.
  EXPECT_NEAR(detect_motion_window(t, rate, 1.0, 1.0, 2.0, 5.0)->end_s, 12.31, 0.011);
  // Only the walking turn left: too short to be a calibration.
  std::vector<double> turn_t(t.begin() + 5000, t.end()), turn_rate(rate.begin() + 5000, rate.end());
  EXPECT_FALSE(detect_motion_window(turn_t, turn_rate, 1.0, 1.0, 5.0, 5.0));
}

TEST(FieldJump, RotationIsExplainedAndAnOffsetJumpIsNot) {
  const Eigen::Vector3d world(0.0, 20.0, -35.0);
  const Eigen::Vector3d w(2.0, -3.0, 4.0);  // rad/s, a fast tumble
  std::vector<double> t;
  std::vector<Eigen::Vector3d> gyr, field;
  for (int i = 0; i < 500; ++i) {
    const double ts = i * 0.02;  // 50 Hz
    // A body turning at constant w sees the fixed field as R(t)^T h.
    const Eigen::Matrix3d r = Eigen::AngleAxisd(w.norm() * ts, w.normalized()).toRotationMatrix();
    Eigen::Vector3d h = r.transpose() * world;
    if (ts >= 4.0) h += Eigen::Vector3d(-30.0, 10.0, 25.0);  // the phone re-calibrated
    t.push_back(ts);
    gyr.push_back(w);
    field.push_back(h);
  }
  // 5.4 rad/s over 20 ms turns 40 uT by 4.3 uT; the first-order prediction leaves
  // |w dt|^2 / 2 * 40 = 0.24 uT.
  EXPECT_LT(unexplained_field_change_uT(field[10], field[11], gyr[10], gyr[11], 0.02), 0.5);
  const auto jump = last_field_jump(t, gyr, field, 0, t.size(), 20.0);
  ASSERT_TRUE(jump);
  EXPECT_EQ(*jump, 200u);
  EXPECT_FALSE(last_field_jump(t, gyr, field, 0, 200, 20.0));
  EXPECT_FALSE(last_field_jump(t, gyr, field, 201, t.size(), 20.0));
}

}  // namespace
}  // namespace spinpdr::magcal
