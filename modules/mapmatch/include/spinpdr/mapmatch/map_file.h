#pragma once
#include <mrpt/maps/COccupancyGridMap2D.h>

#include <string>

namespace spinpdr::mapmatch {

/// Reads a floor plan as an occupancy grid, by file name:
/// - `.gridmap` / `.gridmap.gz`: MRPT's serialised COccupancyGridMap2D (gzip or plain);
/// - `.simplemap` / `.simplemap.gz`: an MRPT CSimpleMap (poses with laser scans), built into a
///   grid of kSimplemapResolution_m cells by build_grid_from_simplemap;
/// - `.yaml`: a ROS map_server YAML with its image (`image`, `resolution`, `origin`, ...);
/// - `.ini`: a small INI with one section `[map]`: `image` (relative to the INI),
///   `resolution_m`, and `origin_x_m`, `origin_y_m`, the world position of the image's
///   lower-left corner (the ROS convention); white is free, black is wall.
/// Throws core::IoError naming the file (config::ConfigError for a bad `.ini` key).
mrpt::maps::COccupancyGridMap2D load_map(const std::string& path);

/// True for the names load_map builds from a CSimpleMap (`.simplemap`, `.simplemap.gz`).
bool is_simplemap(const std::string& path);

/// MRPT's default grid cell for maps built from a simplemap: 5 cm, finer than a door frame.
inline constexpr double kSimplemapResolution_m = 0.05;

/// Builds an occupancy grid from an MRPT CSimpleMap file with MRPT's own map building (each
/// scan inserted at its pose, the grid growing to fit). Cells no scan reached stay unknown
/// (0.5), which make_bitmap's free threshold of 0.5 treats as wall. Throws core::IoError.
mrpt::maps::COccupancyGridMap2D build_grid_from_simplemap(const std::string& path,
                                                          double resolution_m);

/// Writes `grid` as a ROS map_server map: `yaml_path` and beside it the image named like it
/// with `.png` (one grey pixel a cell, top row = largest y, value = probability of free space
/// x 255, `mode: scale`, so that load_map reads every cell back to within 1/255, with the
/// 0.5 of unknown cells kept on its side of make_bitmap's threshold). The image is written
/// first, each file through a temporary name; when the YAML cannot be written the image is
/// removed again. Throws core::IoError; refuses to write over `protect` (the source map).
void save_map_yaml(const mrpt::maps::COccupancyGridMap2D& grid, const std::string& yaml_path,
                   const std::string& protect = "");

}  // namespace spinpdr::mapmatch
