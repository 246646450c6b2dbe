#pragma once

namespace spinpdr::pdr {

/// Coefficients of a biquad y = b0 x + b1 x1 + b2 x2 - a1 y1 - a2 y2 (a0 normalised to 1).
struct Biquad {
  double b0 = 1.0, b1 = 0.0, b2 = 0.0, a1 = 0.0, a2 = 0.0;
};

/// Second-order Butterworth low-pass by the bilinear transform with pre-warping.
/// Throws std::invalid_argument unless 0 < cutoff_hz < sample_rate_hz / 2.
Biquad butterworth_lowpass(double cutoff_hz, double sample_rate_hz);

/// Filter memory. The first sample primes it to the steady state of that value, so that a
/// signal starting at 9.81 m/s^2 does not ring up from zero.
struct BiquadState {
  double x1 = 0.0, x2 = 0.0, y1 = 0.0, y2 = 0.0;
  bool primed = false;
};

double filter(const Biquad& f, BiquadState& s, double x);

}  // namespace spinpdr::pdr
