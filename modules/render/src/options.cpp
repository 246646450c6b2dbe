#include "spinpdr/render/options.h"

#include <algorithm>

#include "spinpdr/config/section.h"
#include "spinpdr/config/shown_text.h"

namespace spinpdr::render {

const std::vector<std::string>& known_figures() {
  static const std::vector<std::string> names = {"map", "heading", "steps", "spin", "particles"};
  return names;
}

bool RenderOptions::enabled(const std::string& figure) const {
  return std::find(figures.begin(), figures.end(), figure) != figures.end();
}

RenderOptions RenderOptions::load(const config::Ini& ini) {
  RenderOptions o;
  config::Section s(ini, "render");
  // Below 480 x 320 the legend and the axis labels no longer fit beside the plot.
  s.get("width_px", o.width_px, 480, 8000);
  s.get("height_px", o.height_px, 320, 8000);
  std::vector<std::string> figures = o.figures;  // the defaults, for the key reference
  if (s.get_list("figures", figures)) {
    const auto& known = known_figures();
    for (const auto& f : figures) {
      if (std::find(known.begin(), known.end(), f) != known.end()) continue;
      const auto near = config::nearest_name(f, known);
      throw config::ConfigError(ini.find("render", "figures")->origin +
                                ": [render] figures: unknown figure '" + config::shown_text(f) +
                                "' (one of map, heading, steps, spin, particles" +
                                (near.empty() ? "" : "; did you mean '" + near + "'?") + ")");
    }
    o.figures = figures;
  }
  s.get("step_window_s", o.step_window_s, 0.0, 1e6);
  s.get("particle_snapshots", o.particle_snapshots, 1, 12);
  s.finish();
  return o;
}

}  // namespace spinpdr::render
