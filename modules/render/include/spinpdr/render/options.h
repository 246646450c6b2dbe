#pragma once
#include <string>
#include <vector>

#include "spinpdr/config/ini.h"

namespace spinpdr::render {

/// [render]: the size of every figure and which figures a report draws.
struct RenderOptions {
  int width_px = 1200;  ///< [px]
  int height_px = 800;  ///< [px]
  /// Which figures: map (tracks on the floor plan or a metric grid), heading (against time),
  /// steps (low-passed |a| with peaks and threshold), spin (the calibration's ellipse and
  /// circle), particles (particle-filter clouds, where it ran).
  std::vector<std::string> figures = {"map", "heading", "steps", "spin", "particles"};
  /// The step figure shows this long from the start of walking, so that single steps can be
  /// told apart; 0 shows the whole run [s].
  double step_window_s = 20.0;
  int particle_snapshots = 4;  ///< clouds drawn, evenly spaced over the filter's snapshots
  /// Which algorithms' tracks and headings the figures draw: "all", or names of
  /// styled_algorithms(); a derived track (`<algo>_pf`, `<algo>_pf_smooth`) follows its
  /// algorithm. The ground truth is drawn whenever the run has one.
  std::vector<std::string> algorithms = {"all"};
  /// The tracks the map figure of a walk with ground truth or waypoints is fitted to; empty:
  /// the reference and the two best by the run's own metric (waypoint p75, else ATE). The
  /// others are cut at the figure's edge, and every track is in a small overview figure.
  std::vector<std::string> map_algorithms;

  bool enabled(const std::string& figure) const;
  /// Whether the figures draw the algorithm `name` ([render] algorithms).
  bool draws(const std::string& name) const;
  /// Loads [render] (every key optional); throws config::ConfigError.
  static RenderOptions load(const config::Ini& ini);
};

/// The names `[render] figures` accepts.
const std::vector<std::string>& known_figures();

}  // namespace spinpdr::render
