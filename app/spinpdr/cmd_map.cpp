#include <iostream>
#include <memory>
#include <string>

#include "commands.h"
#include "spinpdr/mapmatch/grid.h"
#include "spinpdr/mapmatch/map_file.h"

namespace spinpdr::app {
namespace {

struct MapArgs {
  std::string source;
  std::string out;
  double resolution_m = mapmatch::kSimplemapResolution_m;
  bool resolution_given = false;
};

int map_command(const MapArgs& args) {
  try {
    if (args.resolution_given && !mapmatch::is_simplemap(args.source)) {
      std::cerr << "spinpdr map: error: --resolution applies to simplemaps only; " << args.source
                << " keeps its own cells\n"
                << help_hint("map") << "\n";
      return 2;
    }
    const auto grid = mapmatch::is_simplemap(args.source)
                          ? mapmatch::build_grid_from_simplemap(args.source, args.resolution_m)
                          : mapmatch::load_map(args.source);
    create_output_folder(args.out);
    mapmatch::save_map_yaml(grid, args.out, args.source);
    std::cout << args.out << ": " << grid.getSizeX() << " x " << grid.getSizeY() << " cells of "
              << grid.getResolution() << " m, x " << grid.getXMin() << " .. " << grid.getXMax()
              << " m, y " << grid.getYMin() << " .. " << grid.getYMax() << " m, "
              << mapmatch::count_free_cells(grid, 0.5) << " free\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "spinpdr map: error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace

Action add_map_command(CLI::App& app) {
  auto args = std::make_shared<MapArgs>();
  auto* cmd = app.add_subcommand(
      "map", "Convert a floor plan (or build one from laser scans) into a ROS map_server map");
  cmd->footer(
      "SOURCE is any map [particle_filter] map takes: an MRPT .gridmap(.gz), a ROS .yaml, an\n"
      "image with its .ini, or an MRPT .simplemap(.gz) (poses with laser scans, e.g. Debian's\n"
      "/usr/share/mrpt/datasets/malaga-cs-fac-building.simplemap.gz), which is built into an\n"
      "occupancy grid with MRPT's own map building (--resolution cells, default 0.05 m;\n"
      "cells no scan reached are unknown and count as walls). Writes OUT.yaml and OUT.png\n"
      "beside it (probability of free space as grey, `mode: scale`), each through a\n"
      "temporary name; never over SOURCE. Exit status 1 when SOURCE cannot be read or OUT\n"
      "cannot be written, 2 for usage errors.");
  cmd->add_option("source", args->source, "Map or simplemap file")->required();
  cmd->add_option("-o,--out", args->out, "Output ROS map YAML (OUT.yaml; OUT.png beside it)")
      ->required();
  cmd->add_option("--resolution", args->resolution_m,
                  "Cell size for a simplemap, in metres (default 0.05)")
      ->check(CLI::Range(0.001, 10.0))
      ->each([args](const std::string&) { args->resolution_given = true; });
  return [args] { return map_command(*args); };
}

}  // namespace spinpdr::app
