#pragma once
#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "spinpdr/core/imu_sample.h"
#include "spinpdr/core/track.h"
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

/// The four outputs of one simulation (written by study::write_simulation: the simulator
/// itself writes no file).
struct SimFiles {
  std::string rawlog;        ///< PREFIX.rawlog
  std::string ground_truth;  ///< PREFIX_gt.txt
  std::string steps;         ///< PREFIX_steps.txt
  std::string meta;          ///< PREFIX_meta.json
};
SimFiles sim_files(const std::string& prefix);

/// Everything of a simulation apart from its samples: what the files beside the rawlog hold.
struct SimWalk {
  std::uint64_t samples = 0;  ///< kept, each passed to `emit`
  std::uint64_t dropped = 0;
  std::vector<core::TrueStep> steps;  ///< heel strikes, length: path since the previous one
  nlohmann::json meta;                ///< naming the files it was given
  /// The header comments of the ground truth and steps files: what a simulated true pose and
  /// true step are.
  std::string ground_truth_comment, steps_comment;
};

/// The whole simulation of the scenario in the world build_world made for it, without any
/// file: every kept sample goes to `emit` (generate_samples), then the true steps and the meta
/// data, which name `files`, are returned. Deterministic: the same scenario and seed give the
/// same samples and the same SimWalk.
SimWalk simulate(const Scenario& scenario, const World& world, const SimFiles& files,
                 const std::function<void(const SimSample&)>& emit);

}  // namespace spinpdr::sim
