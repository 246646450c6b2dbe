#pragma once
#include <string>
#include <vector>

#include "spinpdr/sim/magnetic.h"
#include "spinpdr/sim/path.h"
#include "spinpdr/sim/random.h"
#include "spinpdr/sim/scenario.h"

namespace spinpdr::sim {

/// The path of a route: the waypoint polyline (closed and repeated for laps, scaled to
/// length_m when given) with rounded corners, or a plan through the floor plan's free space.
/// Throws std::runtime_error (a route that does not fit) or core::IoError (an unreadable map).
SmoothPath build_route(const RouteParams& route);

/// Dipoles at random places beside the path (see AnomalyParams), none nearer the path than
/// random_offset_min_m nor nearer its start than keep_clear_of_start_m.
std::vector<Dipole> place_random_dipoles(const SmoothPath& path, const AnomalyParams& params,
                                         Rng& rng);

}  // namespace spinpdr::sim
