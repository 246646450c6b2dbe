// The `truth` yardstick: the ground truth's heading at every sample time.
#include "spinpdr/pipeline/truth_heading.h"

#include <gtest/gtest.h>

#include <cmath>

namespace spinpdr::pipeline {
namespace {

pdr::BodySample at(double t_s) {
  pdr::BodySample s;
  s.t_s = t_s;
  return s;
}

core::Track truth_track() {
  // Through +/-pi between 1 and 2 s: 3.0 rad to -3.0 rad is a turn of 0.283 rad, not 6 rad.
  return {{0.0, mrpt::poses::CPose2D(0, 0, 0.0)},
          {1.0, mrpt::poses::CPose2D(1, 0, 3.0)},
          {2.0, mrpt::poses::CPose2D(2, 0, -3.0)}};
}

TEST(TruthHeading, InterpolatesAlongTheShorterArcAndIsUnknownOutsideTheTruth) {
  TruthHeading h(truth_track());
  h.update(at(-0.5));
  EXPECT_FALSE(h.heading_rad());
  h.update(at(0.5));
  ASSERT_TRUE(h.heading_rad());
  EXPECT_NEAR(*h.heading_rad(), 1.5, 1e-12);
  h.update(at(1.5));
  // halfway between 3.0 and -3.0 the short way round: pi
  EXPECT_NEAR(std::abs(*h.heading_rad()), M_PI, 1e-12);
  h.update(at(2.5));
  EXPECT_FALSE(h.heading_rad());
  h.reset();
  h.update(at(0.25));
  ASSERT_TRUE(h.heading_rad());
  EXPECT_NEAR(*h.heading_rad(), 0.75, 1e-12);
}

}  // namespace
}  // namespace spinpdr::pipeline
