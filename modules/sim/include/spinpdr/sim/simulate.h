#pragma once
#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "spinpdr/core/imu_sample.h"
#include "spinpdr/sim/imu_errors.h"
#include "spinpdr/sim/magnetic.h"
#include "spinpdr/sim/scenario.h"
#include "spinpdr/sim/walker.h"

namespace spinpdr::sim {

/// Everything a scenario and seed fix before the first sample: the walker on its path and the
/// magnetic field around it. The simulator and the tests use the same construction.
struct World {
  std::unique_ptr<Walker> walker;
  MagneticWorld field;
};
/// Throws std::runtime_error (prefixed with the scenario file) for a route that cannot be built.
World build_world(const Scenario& scenario);

/// The sensor error model of a scenario, seeded from its sensor stream.
ImuErrorModel make_error_model(const Scenario& scenario);

/// One kept sample: what the sensor reported (stamp with jitter), when it was really taken,
/// and the ground truth at that time.
struct SimSample {
  core::ImuSample imu;
  double t_true_s = 0.0;
  NominalPose truth;
};
struct SimCounts {
  std::uint64_t kept = 0;
  std::uint64_t dropped = 0;
};
/// The simulator's sample loop without any file: samples at start + k / rate_hz up to the end
/// of the walker's timeline, each passed to `emit` unless dropped (the first never is).
SimCounts generate_samples(const Scenario& scenario, const World& world, ImuErrorModel& errors,
                           const std::function<void(const SimSample&)>& emit);

struct SimOptions {
  int gzip_level = 6;                ///< of the rawlog, 1 (fast) .. 9 (small)
  std::string sensor_label = "IMU";  ///< sensorLabel of the CObservationIMU entries
};

/// The four outputs of one simulation.
struct SimFiles {
  std::string rawlog;        ///< PREFIX.rawlog
  std::string ground_truth;  ///< PREFIX_gt.txt
  std::string steps;         ///< PREFIX_steps.txt
  std::string meta;          ///< PREFIX_meta.json
};
SimFiles sim_files(const std::string& prefix);

struct SimReport {
  SimFiles files;
  std::uint64_t samples = 0;  ///< written to the rawlog (and the ground truth)
  std::uint64_t dropped = 0;
  nlohmann::json meta;  ///< as written to the meta file
};

/// Simulates the scenario and writes the rawlog (one CObservationIMU per kept sample, with
/// accelerometer, gyroscope and magnetometer), the ground truth `t x y phi` (one line per kept
/// sample, at its true sampling time), the true steps `t length` and the meta JSON. Each file
/// is written under a temporary name and renamed into place. Deterministic: the same scenario
/// and seed give byte-identical files.
SimReport simulate(const Scenario& scenario, const std::string& prefix,
                   const SimOptions& options = {});

}  // namespace spinpdr::sim
