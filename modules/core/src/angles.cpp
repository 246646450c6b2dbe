#include "spinpdr/core/angles.h"

namespace spinpdr::core {

double wrap_pi(double a) {
  // remainder() returns an angle in range unchanged; skipping the call for those (nearly every
  // heading difference) took it off the run's profile, where it was 5 %.
  if (a > -M_PI && a <= M_PI) return a;
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

}  // namespace spinpdr::core
