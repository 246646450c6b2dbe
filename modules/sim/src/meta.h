#pragma once
// The meta JSON of a simulation (private to the simulator).
#include <nlohmann/json.hpp>

#include <cstdint>

#include "spinpdr/sim/imu_errors.h"
#include "spinpdr/sim/scenario.h"
#include "spinpdr/sim/simulate.h"

namespace spinpdr::sim {

nlohmann::json make_meta(const Scenario& sc, const World& world, const ImuErrorModel& errors,
                         std::uint64_t samples, std::uint64_t dropped, const SimFiles& files);

}  // namespace spinpdr::sim
