// Counter-based random numbers for the depth camera: every draw is a pure function of
// (seed, pixel, draw index), so scans are reproducible on every platform and in any pixel order.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>

namespace foothold::internal {

/// The SplitMix64 finalizer (Steele, Lea and Flood, "Fast splittable pseudorandom number
/// generators", OOPSLA 2014): a bijective 64-bit mix.
inline std::uint64_t SplitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}

/// The random stream of one pixel.
class PixelRandom {
 public:
  PixelRandom(std::uint64_t seed, std::uint64_t pixel)
      : key_(SplitMix64(SplitMix64(seed) ^ (pixel * 0xD1B54A32D192ED03ULL))) {}

  /// Uniform in [0, 1), 53 bits.
  double Uniform() {
    key_ += 0x9E3779B97F4A7C15ULL;
    return static_cast<double>(SplitMix64(key_) >> 11) * 0x1.0p-53;
  }

  /// Standard normal by Box-Muller (the cosine branch only).
  double Normal() {
    const double u1 = 1.0 - Uniform();  // (0, 1]
    const double u2 = Uniform();
    return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  }

 private:
  std::uint64_t key_;
};

}  // namespace foothold::internal
