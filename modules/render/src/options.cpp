#include "spinpdr/render/options.h"

#include <algorithm>

#include "spinpdr/config/section.h"
#include "spinpdr/config/shown_text.h"
#include "spinpdr/render/palette.h"

namespace spinpdr::render {

const std::vector<std::string>& known_figures() {
  static const std::vector<std::string> names = {"map", "heading", "steps", "spin", "particles"};
  return names;
}

bool RenderOptions::enabled(const std::string& figure) const {
  return std::find(figures.begin(), figures.end(), figure) != figures.end();
}

bool RenderOptions::draws(const std::string& name) const {
  const auto has = [&](const std::string& n) {
    return std::find(algorithms.begin(), algorithms.end(), n) != algorithms.end();
  };
  const std::string base = base_algorithm(name);
  return has("all") || has(name) || (!base.empty() && has(base));
}

namespace {

// Throws, naming [render] key's line, when a name of `given` is not in `known`.
void check_names(const config::Ini& ini, const char* key, const std::vector<std::string>& given,
                 const std::vector<std::string>& known, const char* what) {
  for (const auto& g : given) {
    if (std::find(known.begin(), known.end(), g) != known.end()) continue;
    const auto near = config::nearest_name(g, known);
    throw config::ConfigError(ini.find("render", key)->origin + ": [render] " + key + ": unknown " +
                              what + " '" + config::shown_text(g) + "' (one of " +
                              config::joined(known) +
                              (near.empty() ? "" : "; did you mean '" + near + "'?") + ")");
  }
}

}  // namespace

RenderOptions RenderOptions::load(const config::Ini& ini) {
  RenderOptions o;
  config::Section s(ini, "render");
  // Below 480 x 320 the legend and the axis labels no longer fit beside the plot.
  s.get("width_px", o.width_px, 480, 8000);
  s.get("height_px", o.height_px, 320, 8000);
  std::vector<std::string> figures = o.figures;  // the defaults, for the key reference
  if (s.get_list("figures", figures)) {
    check_names(ini, "figures", figures, known_figures(), "figure");
    o.figures = figures;
  }
  std::vector<std::string> algorithms = o.algorithms;  // the defaults, for the key reference
  if (s.get_list("algorithms", algorithms)) {
    std::vector<std::string> known = {"all"};
    for (const auto& a : styled_algorithms()) known.push_back(a);
    check_names(ini, "algorithms", algorithms, known, "algorithm");
    if (algorithms.empty())
      throw config::ConfigError(ini.find("render", "algorithms")->origin +
                                ": [render] algorithms: empty (\"all\", or names of algorithms)");
    o.algorithms = algorithms;
  }
  if (s.get_list("map_algorithms", o.map_algorithms))
    check_names(ini, "map_algorithms", o.map_algorithms, styled_algorithms(), "algorithm");
  s.get("step_window_s", o.step_window_s, 0.0, 1e6);
  s.get("particle_snapshots", o.particle_snapshots, 1, 12);
  s.finish();
  return o;
}

}  // namespace spinpdr::render
