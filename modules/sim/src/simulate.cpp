#include "spinpdr/sim/simulate.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "meta.h"
#include "spinpdr/sim/imu_errors.h"
#include "spinpdr/sim/route.h"

namespace spinpdr::sim {

World build_world(const Scenario& sc) {
  SmoothPath path;
  try {
    path = build_route(sc.route);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(sc.file + ": " + e.what());
  }
  World w;
  w.field.earth_uT = earth_field_enu_uT(sc.magnetic.intensity_uT, sc.magnetic.inclination_deg,
                                        sc.magnetic.declination_deg);
  w.field.dipoles = sc.anomalies.dipoles;
  Rng anomaly_rng(sc.seed, RandomStream::kAnomalies);
  for (const auto& d : place_random_dipoles(path, sc.anomalies, anomaly_rng))
    w.field.dipoles.push_back(d);
  Rng gait_rng(sc.seed, RandomStream::kGait);
  w.walker = std::make_unique<Walker>(std::move(path), sc.walker, sc.spin, sc.sensor, sc.timeline,
                                      gait_rng);
  return w;
}

SimFiles sim_files(const std::string& prefix) {
  return {prefix + ".rawlog", prefix + "_gt.txt", prefix + "_steps.txt", prefix + "_meta.json"};
}

namespace {

std::string ground_truth_comment(const Scenario& sc) {
  return "spinpdr sim ground truth of " + std::filesystem::path(sc.file).filename().string() +
         " (seed " + std::to_string(sc.seed) +
         ")\nt: true sampling time [s, UNIX]; x y: the torso's nominal path point, world ENU "
         "[m]\n(no lateral sway); phi: nominal torso heading, CCW from east [rad] (path "
         "direction while\nwalking, the turning body yaw during the spin; no step sway, no "
         "mounting yaw)";
}

}  // namespace

ImuErrorModel make_error_model(const Scenario& sc) {
  return ImuErrorModel(sc.noise, sc.magnetic.iron, 1.0 / sc.rate_hz,
                       Rng(sc.seed, RandomStream::kSensor));
}

SimCounts generate_samples(const Scenario& sc, const World& world, ImuErrorModel& errors,
                           const std::function<void(const SimSample&)>& emit) {
  const Walker& walker = *world.walker;
  const double dt = 1.0 / sc.rate_hz;
  Rng timing(sc.seed, RandomStream::kTiming);
  const double t0 = walker.start_s();
  const auto n = static_cast<std::uint64_t>(std::floor((walker.end_s() - t0) * sc.rate_hz)) + 1;
  SimCounts counts;
  SimSample out;
  for (std::uint64_t k = 0; k < n; ++k) {
    const double t = t0 + static_cast<double>(k) / sc.rate_hz;
    const SensorState state = walker.sensor_at(t);
    // Jitter and drop are drawn for every sample, so both streams stay aligned.
    const double jitter =
        std::clamp(sc.timing.jitter_sd_s * timing.normal(), -0.45 * dt, 0.45 * dt);
    const bool drop = timing.uniform() <= sc.timing.drop_fraction;
    out.imu = errors.measure(t + jitter, state, world.field.field_uT(state.position_m));
    if (drop && k > 0) {
      ++counts.dropped;
      continue;
    }
    out.t_true_s = t;
    out.truth = walker.nominal_at(t);
    emit(out);
    ++counts.kept;
  }
  return counts;
}

SimWalk simulate(const Scenario& sc, const World& world, const SimFiles& files,
                 const std::function<void(const SimSample&)>& emit) {
  ImuErrorModel errors = make_error_model(sc);
  const auto counts = generate_samples(sc, world, errors, emit);
  SimWalk walk;
  walk.samples = counts.kept;
  walk.dropped = counts.dropped;
  for (const auto& s : world.walker->steps()) walk.steps.push_back({s.t_s, s.length_m});
  walk.meta = make_meta(sc, world, errors, walk.samples, walk.dropped, files);
  walk.ground_truth_comment = ground_truth_comment(sc);
  walk.steps_comment =
      "spinpdr sim true steps: t = heel strike (the torso's lowest point, where its "
      "vertical\nacceleration peaks) [s, UNIX]; length = path distance since the "
      "previous heel strike [m]";
  return walk;
}

}  // namespace spinpdr::sim
