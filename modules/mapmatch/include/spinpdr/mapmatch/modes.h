#pragma once
#include <cstdint>
#include <optional>
#include <vector>

#include "spinpdr/mapmatch/grid.h"
#include "spinpdr/mapmatch/params.h"
#include "spinpdr/mapmatch/particle_filter.h"

namespace spinpdr::mapmatch {

/// One mode of a particle cloud: its share of the weight, weighted mean and weighted RMS
/// distance from that mean.
struct Mode {
  double weight = 0.0;
  double x_m = 0.0, y_m = 0.0;
  double spread_m = 0.0;
};

/// The filter's own view of how sure it is after a step, without the truth.
struct Confidence {
  std::size_t step = 0;
  double t_s = 0.0;
  std::size_t particles = 0;
  Mode main;                   ///< the heaviest mode
  std::optional<Mode> second;  ///< the next heaviest, when there is one
  std::size_t modes = 0;
  double spread_m = 0.0;  ///< the whole cloud's weighted RMS distance from its mean
  bool settled = false;   ///< main.weight >= converged_weight, spread_m <= converged_spread_m
  /// The cloud's PDR errors are within_priors: a cloud that settled on errors its priors make
  /// unlikely may have settled on the wrong place, and does not call itself converged.
  bool plausible = false;
  bool converged = false;  ///< settled and plausible
};

/// Splits clouds into modes: particles in 8-connected cells of 1 m (a corridor's width, so
/// that one corridor's hypotheses form one mode and the next corridor's, behind at least a
/// metre of nobody, another). One finder per map: it keeps a cell grid over the map's extent.
class ModeFinder {
 public:
  ModeFinder(const OccupancyBitmap& map, const FilterParams& params);
  Confidence find(const ParticleFilter& pf);

 private:
  static constexpr double kCell_m = 1.0;
  std::size_t cell_of(double x_m, double y_m) const;
  /// Labels the 8-connected components of the filled cells; returns each one's weight.
  std::vector<double> label_components();
  /// Weight, mean and spread of the particles in components `first` and `second`.
  void summarise(const CloudView& c, std::int32_t first, std::int32_t second, Mode (&top)[2]) const;

  double x0_m_, y0_m_;
  int width_, height_;
  FilterParams params_;                ///< converged_weight, converged_spread_m and the priors
  std::vector<double> weight_;         ///< per cell, 0 outside the cloud
  std::vector<std::int32_t> label_;    ///< per cell: component, -1 unlabelled
  std::vector<std::uint32_t> filled_;  ///< cells with weight, in order of filling
  std::vector<std::uint32_t> queue_;
  std::vector<std::uint32_t> cells_;  ///< per particle
};

/// The first step from which `converged` holds at every later step, with at least
/// `hold_steps` of them; none if it never does (or only at the very end).
std::optional<std::size_t> converged_step(const std::vector<Confidence>& steps,
                                          std::size_t hold_steps = 20);

}  // namespace spinpdr::mapmatch
