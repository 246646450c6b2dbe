#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "spinpdr/core/track.h"
#include "spinpdr/mapmatch/grid.h"
#include "spinpdr/mapmatch/params.h"

namespace spinpdr::mapmatch {

/// One detected step as PDR saw it.
struct StepInput {
  double t_s = 0.0;
  double length_m = 0.0;
  double heading_rad = 0.0;               ///< PDR heading of the step (ENU, from east)
  std::optional<double> mag_heading_rad;  ///< magnetometer evidence, when configured
};

/// The weighted mean of the cloud after a step.
struct Estimate {
  double t_s = 0.0;
  double x_m = 0.0, y_m = 0.0, phi_rad = 0.0;
  double spread_m = 0.0;  ///< weighted RMS distance of the particles from the mean
  /// The particles' heading bias (map minus PDR heading, heading_offset_deg included) and step
  /// scale (map over PDR length): weighted means and standard deviations.
  double bias_rad = 0.0, scale = 1.0;
  double bias_sd_rad = 0.0, scale_sd = 0.0;
  std::size_t particles = 0;  ///< the cloud's size (with KLD-sampling it changes)
};

/// The live cloud, without copies: n particles' positions and normalised weights.
struct CloudView {
  const double* x_m = nullptr;
  const double* y_m = nullptr;
  const double* w = nullptr;
  std::size_t n = 0;
};

/// All particles dead after a step: the cloud was re-seeded.
struct Reseed {
  std::size_t step = 0;  ///< 1 for the first step
  double t_s = 0.0;
  double spread_m = 0.0;
};

struct Snapshot {
  std::size_t step = 0;  ///< 0: the initial cloud
  double t_s = 0.0;
  std::vector<float> x_m, y_m, phi_rad, weight;
};

/// The map-constrained particle filter (model in params.h). Deterministic for
/// FilterParams::seed. The map must outlive the filter. Memory: 12 bytes per particle and
/// step for the ancestry behind smoothed(); the layers may differ in size (KLD-sampling).
class ParticleFilter {
 public:
  ParticleFilter(const FilterParams& params, const OccupancyBitmap& map);

  /// Particles around (x_m, y_m) with start_spread_m, in free cells; `heading_rad` is the
  /// PDR heading at the start.
  void reset_at(double t_s, double x_m, double y_m, double heading_rad);
  /// Particles uniform over the free cells (global localisation); the heading comes from
  /// the PDR heading with the bias spread.
  void reset_uniform(double t_s, double heading_rad);
  void step(const StepInput& in);

  /// The weighted-mean pose after each step, the initial one first.
  const std::vector<Estimate>& estimates() const { return state_.estimates; }
  core::Track mean_track() const;
  /// The ancestry of one final particle, step by step: every segment is one particle's
  /// surviving move, so it crosses no wall, except where a re-seed broke the ancestry (there
  /// the track jumps to the best particle before the re-seed). The final particle is the
  /// live one whose lineage stays closest (summed squared distance) to the smoothing mean,
  /// the weighted mean of all final particles' ancestors at each step: with flat weights after
  /// a resampling, "the heaviest" would be any particle, often one at the edge of the cloud.
  core::Track smoothed() const;
  const std::vector<Reseed>& reseeds() const { return state_.reseeds; }
  Snapshot snapshot() const;
  CloudView cloud() const;
  std::size_t particle_count() const { return state_.x.size(); }
  std::size_t steps() const { return state_.estimates.empty() ? 0 : state_.estimates.size() - 1; }

  /// The random engine: xoshiro256+ (fast, and the same stream on every platform).
  class Rng {
   public:
    using result_type = std::uint64_t;
    explicit Rng(std::uint64_t seed);
    static constexpr result_type min() { return 0; }
    static constexpr result_type max() { return ~result_type(0); }
    result_type operator()();
    double uniform();  ///< [0, 1)
    double normal();   ///< N(0, 1)
    /// Four N(0, 1) values from one draw, each the normal quantile at one of 4096 evenly
    /// spaced probabilities (tails cut at 3.5 sigma; 16 KiB, in L1 cache): the filter's per-step
    /// noise, about ten times cheaper than normal().
    void normal4(double out[4]);

   private:
    std::uint64_t s_[4];
    double spare_ = 0.0;
    bool has_spare_ = false;
  };

 private:
  static constexpr std::uint32_t kNoParent = 0xffffffffu;
  struct Ancestor {
    float x_m, y_m;
    std::uint32_t parent;  ///< index in the layer before, kNoParent after a (re-)seed
  };
  /// Layers packed in big blocks (huge pages where the kernel offers them): first touches of
  /// fresh memory, not the copying, are what the history costs.
  struct FreeBlock {
    void operator()(Ancestor* p) const;
  };
  using Block = std::unique_ptr<Ancestor[], FreeBlock>;
  /// All mutable state. Particles are stored as structure of arrays.
  struct State {
    std::vector<double> x, y, phi, bias, scale, w;
    std::vector<double> lik;            ///< this step's likelihood
    std::vector<std::uint32_t> origin;  ///< index in the last history layer
    std::vector<std::uint32_t> pick;    ///< resampling scratch
    std::vector<double> scratch;        ///< resampling scratch
    // History: layer k holds every particle after step k, packed into the blocks.
    std::vector<Block> blocks;
    std::size_t block_used = 0, block_capacity = 0;  ///< of the last block, in Ancestors
    std::vector<Ancestor*> layers;
    std::vector<std::uint32_t> layer_sizes;
    std::vector<std::uint64_t> kld_bins;  ///< KLD histogram: open addressing, 0 is empty
    std::vector<std::uint32_t> kld_used;  ///< its filled slots
    std::uint32_t layer_best = 0;  ///< the heaviest particle of the last layer, by its index there
    std::vector<std::uint32_t> best_before_reseed;  ///< per reseed: layer_best of layer k-1
    std::vector<Estimate> estimates;
    std::vector<Reseed> reseeds;
    int reseeds_in_row = 0;
    std::size_t steps_since_reseed = 0;
    double last_psi_rad = 0.0;
  };
  void record_layer(bool from_reseed);
  Ancestor* layer(std::size_t k) const { return state_.layers[k]; }
  std::size_t layer_size(std::size_t k) const { return state_.layer_sizes[k]; }
  void resize(std::size_t n);
  void push_estimate(double t_s);
  void resample_if_needed();
  /// The count Fox's bound asks for the bins the live cloud fills (see FilterParams).
  std::size_t kld_count();
  void resample_to(std::size_t n);
  void reseed(const StepInput& in);
  std::uint32_t best_index() const;
  std::uint32_t representative_final() const;  ///< see smoothed()
  void draw_free_around(std::size_t i, double x_m, double y_m, double spread_m);
  /// Draws particle i's heading bias and step scale and sets its heading and weight.
  void draw_errors(std::size_t i, double heading_rad);
  /// The end of both resets: the heading reference, the first ancestry layer and estimate.
  void finish_reset(double t_s, double heading_rad);

  FilterParams params_;
  const OccupancyBitmap& map_;
  std::vector<std::uint32_t> free_cells_;  ///< for uniform draws, built on demand
  Rng rng_;
  State state_;
};

/// The effective sample size 1 / sum(w^2) of normalised weights.
double effective_sample_size(const std::vector<double>& w);

/// Systematic resampling: `count` indices into `w` (normalised), from one offset u0 in
/// [0, 1/count). Writes into `out`.
void systematic_resample(const std::vector<double>& w, double u0, std::vector<std::uint32_t>& out);

}  // namespace spinpdr::mapmatch
