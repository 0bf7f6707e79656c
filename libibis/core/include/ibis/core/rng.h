#pragma once
/// Deterministic random streams. Every stream of an episode is derived from (world, seed, stream
/// name) only (episodeRng + child): common random numbers. Two episodes of one world and seed
/// draw the same sensor noise whatever their run name, episode index, fault list, worker or
/// shard, so a factor's effect is not mixed with noise, and adding a sensor never changes the
/// numbers another sensor draws. Portable across standard
/// libraries: the engine is std::mt19937_64 (fixed by the standard) and the distributions are
/// written here (std::normal_distribution is implementation-defined).
#include <cstdint>
#include <random>
#include <string>
#include <string_view>

namespace ibis {

[[nodiscard]] std::uint64_t splitmix64(std::uint64_t x);
[[nodiscard]] std::uint64_t fnv1a64(std::string_view s);

class Rng;
/// The root stream of an episode: keyed by the world's name and the seed, nothing else.
[[nodiscard]] Rng episodeRng(std::string_view world_name, std::uint64_t seed);

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : engine_(seed), seed_(seed) {}
  /// An independent stream named `stream` derived from this stream's seed (not its state).
  [[nodiscard]] Rng child(std::string_view stream) const { return Rng(splitmix64(seed_ ^ fnv1a64(stream))); }
  [[nodiscard]] std::uint64_t seed() const { return seed_; }
  /// Uniform in [0, 1) with 53 bits.
  double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }
  /// Gaussian by Box-Muller (one value per call; the pair's twin is cached).
  double gaussian(double mean, double stddev);
  bool bernoulli(double p) { return uniform01() < p; }

 private:
  std::mt19937_64 engine_;
  std::uint64_t seed_;
  double cached_{0.0};
  bool has_cached_{false};
};

inline Rng episodeRng(std::string_view world_name, std::uint64_t seed) {
  return Rng(seed).child("world/" + std::string(world_name));
}

}  // namespace ibis
