// Two doubles in one register (SSE2 on x86-64, NEON on AArch64) through the GCC and Clang vector
// extensions, for the few inner loops that GCC does not vectorise by itself (selects, min/max
// reductions, two-dimensional blocks). Operators act per lane, a scalar operand is broadcast,
// and comparisons give all-ones (true) or zero lanes, which `?:` selects with. Private.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace foothold::internal {

constexpr int kLanes = 2;
using Lanes = double __attribute__((vector_size(sizeof(double) * kLanes)));
using Mask = std::int64_t __attribute__((vector_size(sizeof(double) * kLanes)));

inline Lanes Abs(Lanes v) { return v < 0.0 ? -v : v; }
/// The scalar twin, for code written once for a double and for Lanes.
inline double Abs(double v) { return std::abs(v); }
/// a > b ? a : b per lane.
inline Lanes Max(Lanes a, Lanes b) { return a > b ? a : b; }
/// a < b ? a : b per lane.
inline Lanes Min(Lanes a, Lanes b) { return a < b ? a : b; }

/// kLanes doubles from `p` (any alignment).
inline Lanes LoadLanes(const double* p) {
  Lanes v;
  std::memcpy(&v, p, sizeof(v));
  return v;
}

/// kLanes doubles to `p` (any alignment).
inline void StoreLanes(Lanes v, double* p) { std::memcpy(p, &v, sizeof(v)); }

}  // namespace foothold::internal
