// The deterministic subsample of a neighborhood's indices. Private.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace foothold::internal {

// Keeps the L = indices->size() entries floor(i L / m), i = 0 .. m - 1, m = min(L, max_points)
// (max_points 0: all), in place: the k-th kept is at or after k, so no slot is read after it is
// written.
inline void KeepEveryKth(std::vector<std::size_t>* indices, std::size_t max_points) {
  const std::size_t found = indices->size();
  if (max_points == 0 || found <= max_points) return;
  for (std::size_t i = 0; i < max_points; ++i) {
    (*indices)[i] =
        (*indices)[static_cast<std::size_t>(static_cast<std::uint64_t>(i) * found / max_points)];
  }
  indices->resize(max_points);
}

}  // namespace foothold::internal
