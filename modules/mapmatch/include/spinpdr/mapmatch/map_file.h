#pragma once
#include <mrpt/maps/COccupancyGridMap2D.h>

#include <string>

namespace spinpdr::mapmatch {

/// Reads a floor plan as an occupancy grid, by file name:
/// - `.gridmap` / `.gridmap.gz`: MRPT's serialised COccupancyGridMap2D (gzip or plain);
/// - `.yaml`: a ROS map_server YAML with its image (`image`, `resolution`, `origin`, ...);
/// - `.ini`: a small INI with one section `[map]`: `image` (relative to the INI),
///   `resolution_m`, and `origin_x_m`, `origin_y_m`, the world position of the image's
///   lower-left corner (the ROS convention); white is free, black is wall.
/// Throws io::IoError naming the file (config::ConfigError for a bad `.ini` key).
mrpt::maps::COccupancyGridMap2D load_map(const std::string& path);

}  // namespace spinpdr::mapmatch
