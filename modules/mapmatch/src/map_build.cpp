// Grids built from MRPT simplemaps, and grids written as ROS map_server maps.

#include <mrpt/img/CImage.h>
#include <mrpt/maps/CSimpleMap.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "serialised_file.h"
#include "spinpdr/core/atomic_file.h"
#include "spinpdr/core/errors.h"
#include "spinpdr/mapmatch/map_file.h"

namespace spinpdr::mapmatch {
namespace {

// Probability of free space to a grey level. Rounding alone would put some cells at exactly
// 0.5 on the wrong side of make_bitmap's `> 0.5` test; keeping 0.5 and below at <= 127 and
// above at >= 128 makes the round trip exact for that threshold.
std::uint8_t grey_of(float p_free) {
  const long v = std::lround(static_cast<double>(p_free) * 255.0);
  const long lo = p_free > 0.5f ? 128 : 0, hi = p_free > 0.5f ? 255 : 127;
  return static_cast<std::uint8_t>(std::clamp(v, lo, hi));
}

// MRPT keeps grid geometry in floats; the shortest form that reads back to the same float.
std::string number(float v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

void write_png(const mrpt::maps::COccupancyGridMap2D& grid, const std::string& png_path) {
  const auto w = static_cast<int>(grid.getSizeX()), h = static_cast<int>(grid.getSizeY());
  mrpt::img::CImage img(w, h, mrpt::img::CH_GRAY);
  for (int cy = 0; cy < h; ++cy)
    for (int cx = 0; cx < w; ++cx)
      *img.ptr<std::uint8_t>(cx, h - 1 - cy) =
          grey_of(grid.getCell(static_cast<unsigned>(cx), static_cast<unsigned>(cy)));
  core::write_atomically(png_path, [&](const std::string& tmp) {
    if (!img.saveToFile(tmp)) throw core::IoError(png_path, "cannot be written");
  });
}

void write_text(const std::string& path, const std::string& text) {
  core::write_atomically(path, [&](const std::string& tmp) {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.close();
    if (out.fail()) throw core::IoError(path, "cannot be written");
  });
}

bool same_file(const std::string& a, const std::string& b) {
  std::error_code ec;
  return !b.empty() && std::filesystem::exists(a, ec) && std::filesystem::equivalent(a, b, ec);
}

}  // namespace

mrpt::maps::COccupancyGridMap2D build_grid_from_simplemap(const std::string& path,
                                                          double resolution_m) {
  if (!(resolution_m >= 1e-3 && resolution_m <= 10.0))
    throw core::IoError(
        path, "grid resolution " + std::to_string(resolution_m) + " m is outside [0.001, 10]");
  const auto simplemap = detail::read_serialised<mrpt::maps::CSimpleMap>(path, "an MRPT simplemap");
  // A small grid around the origin; inserting laser scans grows it to whatever they cover.
  const auto r = static_cast<float>(resolution_m);
  mrpt::maps::COccupancyGridMap2D grid(-1.0f, 1.0f, -1.0f, 1.0f, r);
  try {
    grid.loadFromSimpleMap(simplemap);
  } catch (const std::exception& e) {
    throw core::IoError(path, "cannot build a grid: " + core::brief_message(e.what()));
  }
  if (grid.isEmpty())
    throw core::IoError(path, "holds no observation that builds an occupancy grid (" +
                                  std::to_string(simplemap.size()) + " poses)");
  return grid;
}

void save_map_yaml(const mrpt::maps::COccupancyGridMap2D& grid, const std::string& yaml_path,
                   const std::string& protect) {
  const std::filesystem::path yaml(yaml_path);
  if (yaml.extension() != ".yaml")
    throw core::IoError(yaml_path, "a ROS map_server map needs a name ending in .yaml");
  const auto png = (yaml.parent_path() / (yaml.stem().string() + ".png")).string();
  for (const auto& out : {yaml_path, png})
    if (same_file(out, protect)) throw core::IoError(out, "is the source map: not overwritten");
  std::error_code ec;
  const bool png_existed = std::filesystem::exists(png, ec);
  write_png(grid, png);
  // Cell (0, 0)'s outer corner is the image's lower-left corner: ROS's origin.
  const std::string text =
      "image: " + yaml.stem().string() + ".png\n" + "resolution: " + number(grid.getResolution()) +
      "\n" + "origin: [" + number(grid.getXMin()) + ", " + number(grid.getYMin()) + ", 0.0]\n" +
      "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n" + "mode: scale\n";
  try {
    write_text(yaml_path, text);
  } catch (...) {
    if (!png_existed) std::filesystem::remove(png, ec);
    throw;
  }
}

}  // namespace spinpdr::mapmatch
