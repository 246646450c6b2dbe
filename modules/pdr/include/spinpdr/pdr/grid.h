#pragma once
#include <optional>
#include <string>
#include <vector>

#include "spinpdr/config/ini.h"
#include "spinpdr/config/section.h"
#include "spinpdr/pdr/heading.h"

namespace spinpdr::pdr {

/// [gridded]: heuristic drift elimination done offline on a finished walk (Borenstein, Ojeda &
/// Kwanmuang, J. Navigation 2009; with magnetically aided dominant directions, Jimenez et al.,
/// J. Location Based Services 2012): corridors run along a few dominant directions, so a
/// straight stretch of steps heading near one of them is taken to walk exactly along it. The
/// grid's orientation comes from the walk itself.
struct GridParams {
  int directions = 4;  ///< dominant directions: 4 (every 90 deg) or 8 (every 45 deg)
  /// A step is straight when the steps up to straight_steps before and after it all head
  /// within straight_deg of it ...
  int straight_steps = 2;
  double straight_deg = 10.0;  ///< ... [deg]
  /// A straight step further than this from every dominant direction is walking off the grid
  /// (a diagonal, a room) and is not snapped [deg].
  double max_error_deg = 10.0;

  static GridParams load(const config::Ini& ini);  ///< [gridded]
};

/// Reads `directions` through the section's `s`: 4 or 8, anything else an error naming the
/// file and line. [heuristic] and [gridded] both have it.
void get_directions(config::Section& s, int& directions);

/// How far psi_rad is from the nearest of the `directions` directions of a grid at grid_rad:
/// signed, within half their spacing.
double off_grid_rad(double psi_rad, double grid_rad, int directions);

/// The heading corrections that snap a walk's straight steps to the grid.
struct GridSnap {
  /// The grid's orientation (one of its directions, CCW from east) in (-pi/n, pi/n]; nullopt
  /// when no step is straight.
  std::optional<double> grid_rad;
  std::size_t straight_steps = 0;
  /// One knot per snapped step: its time and the correction that puts it on the grid.
  std::vector<double> t_s, correction_rad;
  /// The correction at t_s: linear between knots, held beyond the first and last; 0 without
  /// knots.
  double at(double t_s) const;
};

/// Straight steps (GridParams::straight_steps, straight_deg) of `steps`, in time order.
std::vector<bool> straight_steps(const std::vector<StepHeading>& steps, const GridParams& p);

/// The grid's orientation from the `chosen` steps: the length-weighted circular mean of
/// directions x psi over them, divided by directions, taken again over those of them within
/// max_error_deg of it until it settles; nullopt when none is chosen or their votes cancel.
std::optional<double> fit_grid(const std::vector<StepHeading>& steps,
                               const std::vector<bool>& chosen, const GridParams& p);

/// Snaps with the grid that fit_grid votes from the straight steps: each straight step within
/// max_error_deg of a direction gets the knot that turns it onto that direction; every other
/// step, turning or off the grid, takes the correction interpolated between its neighbours, so
/// that it keeps its heading relative to theirs.
GridSnap snap_to_grid(const std::vector<StepHeading>& steps, const GridParams& p);

}  // namespace spinpdr::pdr
