#include "spinpdr/pdr/biquad.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace spinpdr::pdr {

Biquad butterworth_lowpass(double cutoff_hz, double sample_rate_hz) {
  if (!(cutoff_hz > 0.0) || !(cutoff_hz < 0.5 * sample_rate_hz))
    throw std::invalid_argument("low-pass cut-off " + std::to_string(cutoff_hz) +
                                " Hz must lie between 0 and half the sample rate (" +
                                std::to_string(sample_rate_hz) + " Hz)");
  const double k = std::tan(M_PI * cutoff_hz / sample_rate_hz);
  const double q = 1.0 / std::sqrt(2.0);
  const double norm = 1.0 / (1.0 + k / q + k * k);
  Biquad f;
  f.b0 = k * k * norm;
  f.b1 = 2.0 * f.b0;
  f.b2 = f.b0;
  f.a1 = 2.0 * (k * k - 1.0) * norm;
  f.a2 = (1.0 - k / q + k * k) * norm;
  return f;
}

double filter(const Biquad& f, BiquadState& s, double x) {
  if (!s.primed) {
    // A low-pass with unit DC gain: input and output history equal to x is its steady state.
    s.x1 = s.x2 = s.y1 = s.y2 = x;
    s.primed = true;
  }
  const double y = f.b0 * x + f.b1 * s.x1 + f.b2 * s.x2 - f.a1 * s.y1 - f.a2 * s.y2;
  s.x2 = s.x1;
  s.x1 = x;
  s.y2 = s.y1;
  s.y1 = y;
  return y;
}

}  // namespace spinpdr::pdr
