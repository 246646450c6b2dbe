#pragma once

namespace spinpdr::core {

/// Standard gravity [m/s^2]: the "g" of accelerometer units, and the simulator's gravity.
constexpr double kStandardGravity_mps2 = 9.80665;

}  // namespace spinpdr::core
