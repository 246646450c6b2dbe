#include "spinpdr/mapmatch/map_file.h"

#include <filesystem>

#include "serialised_file.h"
#include "spinpdr/config/ini.h"
#include "spinpdr/config/section.h"
#include "spinpdr/core/errors.h"

namespace spinpdr::mapmatch {
namespace {

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

mrpt::maps::COccupancyGridMap2D load_image_ini(const std::string& path) {
  const auto ini = config::Ini::load(path);
  ini.check_sections({"map"});
  std::string image;
  double resolution_m = 0.0, origin_x_m = 0.0, origin_y_m = 0.0;
  config::Section s(ini, "map");
  s.get_path("image", image);
  s.get("resolution_m", resolution_m, 1e-3, 10.0);
  s.get("origin_x_m", origin_x_m);
  s.get("origin_y_m", origin_y_m);
  s.finish();
  if (image.empty() || resolution_m <= 0.0)
    throw core::IoError(path, "[map] needs image and resolution_m");
  mrpt::maps::COccupancyGridMap2D grid;
  // MRPT wants the pixel (x from the left, y from the bottom) that lands on the world origin.
  const mrpt::math::TPoint2D origin_px(-origin_x_m / resolution_m, -origin_y_m / resolution_m);
  if (!grid.loadFromBitmapFile(image, static_cast<float>(resolution_m), origin_px))
    throw core::IoError(image, "cannot read the map image (named in " + path + ")");
  return grid;
}

}  // namespace

mrpt::maps::COccupancyGridMap2D load_map(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw core::IoError(path, "no such map file");
  if (ends_with(path, ".ini")) return load_image_ini(path);
  if (ends_with(path, ".yaml") || ends_with(path, ".yml")) {
    mrpt::maps::COccupancyGridMap2D grid;
    bool ok = false;
    std::string why = "not a ROS map_server YAML with a readable image";
    try {
      ok = grid.loadFromROSMapServerYAML(path);
    } catch (const std::exception& e) {
      why += ": " + core::brief_message(e.what());
    }
    if (!ok) throw core::IoError(path, why);
    return grid;
  }
  if (ends_with(path, ".gridmap") || ends_with(path, ".gridmap.gz"))
    return detail::read_serialised<mrpt::maps::COccupancyGridMap2D>(path, "an MRPT occupancy grid");
  if (is_simplemap(path)) return build_grid_from_simplemap(path, kSimplemapResolution_m);
  throw core::IoError(path,
                      "unknown map format (.gridmap, .gridmap.gz, .simplemap, .simplemap.gz, "
                      ".yaml or .ini)");
}

bool is_simplemap(const std::string& path) {
  return ends_with(path, ".simplemap") || ends_with(path, ".simplemap.gz");
}

}  // namespace spinpdr::mapmatch
