#pragma once
#include <cmath>

namespace spinpdr::core {

constexpr double kDegToRad = M_PI / 180.0;
constexpr double kRadToDeg = 180.0 / M_PI;

/// The angle in (-pi, pi].
double wrap_pi(double angle_rad);

}  // namespace spinpdr::core
