#pragma once
// Barometer samples, shared by the importers (which write them), the floor detector (which
// reads them) and the run.
#include <vector>

namespace spinpdr::core {

/// One barometer reading.
struct PressureSample {
  double t_s = 0.0;           ///< [s], on the clock of the rawlog's IMU samples
  double pressure_hpa = 0.0;  ///< [hPa] (= mbar)
};
using PressureSeries = std::vector<PressureSample>;  ///< increasing t_s

}  // namespace spinpdr::core
