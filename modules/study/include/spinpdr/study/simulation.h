#pragma once
#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>

#include "spinpdr/sim/scenario.h"
#include "spinpdr/sim/simulate.h"

namespace spinpdr::study {

struct SimOptions {
  int gzip_level = 6;                ///< of the rawlog, 1 (fast) .. 9 (small)
  std::string sensor_label = "IMU";  ///< sensorLabel of the CObservationIMU entries
};

struct SimReport {
  sim::SimFiles files;
  std::uint64_t samples = 0;  ///< written to the rawlog (and the ground truth)
  std::uint64_t dropped = 0;
  nlohmann::json meta;  ///< as written to the meta file
};

/// Simulates the scenario (sim::simulate) and writes sim::sim_files(prefix): the rawlog (one
/// CObservationIMU per kept sample, with accelerometer, gyroscope and magnetometer), the ground
/// truth `t x y phi` (one line per kept sample, at its true sampling time), the true steps
/// `t length` and the meta JSON. Each file is written under a temporary name and renamed into
/// place. Deterministic: the same scenario and seed give byte-identical files. The one writer
/// of simulated walks, for `spinpdr sim`, the studies, the benchmarks and the tests.
SimReport write_simulation(const sim::Scenario& scenario, const std::string& prefix,
                           const SimOptions& options = {});

}  // namespace spinpdr::study
