#pragma once
#include <cstdint>
#include <random>

namespace spinpdr::sim {

/// Independent random streams of one simulation, so that changing the noise profile does not
/// change the gait or the anomalies drawn with the same seed.
enum class RandomStream : std::uint64_t { kGait = 1, kSensor = 2, kAnomalies = 3, kTiming = 4 };

/// Deterministic random numbers that are the same on every platform: std::mt19937_64 is fully
/// specified by the standard, while std::normal_distribution and std::uniform_real_distribution
/// are not, so both are derived here from the raw 64-bit outputs.
class Rng {
 public:
  Rng(std::uint64_t seed, RandomStream stream);
  /// Uniform in (0, 1], 53 random bits.
  double uniform();
  /// Standard normal (Box-Muller; the second value of each pair is kept for the next call).
  double normal();

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

/// splitmix64 of seed and stream: well-separated engine seeds for nearby user seeds.
std::uint64_t mix_seed(std::uint64_t seed, std::uint64_t stream);

}  // namespace spinpdr::sim
