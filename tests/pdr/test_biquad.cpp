#include "spinpdr/pdr/biquad.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace spinpdr::pdr {
namespace {

// Steady-state amplitude of a unit sinusoid at f_hz through the filter.
double gain(double f_hz, double cutoff_hz, double rate_hz) {
  const auto f = butterworth_lowpass(cutoff_hz, rate_hz);
  BiquadState s;
  double peak = 0.0;
  const int n = static_cast<int>(20.0 * rate_hz);
  for (int i = 0; i < n; ++i) {
    const double y = filter(f, s, std::sin(2.0 * M_PI * f_hz * i / rate_hz));
    if (i > n / 2) peak = std::max(peak, std::abs(y));
  }
  return peak;
}

TEST(Biquad, ButterworthHasUnitDcGainAndMinus3DbAtCutoff) {
  const auto f = butterworth_lowpass(5.0, 100.0);
  EXPECT_NEAR(f.b0 + f.b1 + f.b2, 1.0 + f.a1 + f.a2, 1e-12);  // DC gain 1
  // Sampling the sine's peak is exact to about 1 - cos(pi f / rate): 1e-3 at 5 Hz.
  EXPECT_NEAR(gain(5.0, 5.0, 100.0), 1.0 / std::sqrt(2.0), 2e-3);
  EXPECT_NEAR(gain(0.5, 5.0, 100.0), 1.0, 2e-3);
  // Two poles: -40 dB per decade; at 25 Hz the bilinear transform gives less than 0.06.
  EXPECT_LT(gain(25.0, 5.0, 100.0), 0.06);
}

TEST(Biquad, PrimesToTheFirstSample) {
  const auto f = butterworth_lowpass(5.0, 100.0);
  BiquadState s;
  for (int i = 0; i < 10; ++i) EXPECT_NEAR(filter(f, s, 9.81), 9.81, 1e-12);
}

TEST(Biquad, RejectsCutoffsOutsideTheBand) {
  EXPECT_THROW(butterworth_lowpass(0.0, 100.0), std::invalid_argument);
  EXPECT_THROW(butterworth_lowpass(50.0, 100.0), std::invalid_argument);
}

}  // namespace
}  // namespace spinpdr::pdr
