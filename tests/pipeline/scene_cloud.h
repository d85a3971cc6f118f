// The built-in simulated scene (scene/simulate_scan.h) for the pipeline's tests, rendered once
// per size and seed per test executable.
#pragma once

#include <cstdint>
#include <map>
#include <tuple>

#include "foothold/scene/simulate_scan.h"
#include "foothold/scene/terrain.h"

namespace foothold::test {

/// The scan of DefaultTerrain() at width x height pixels with noise seed `seed`.
inline const SimulatedScan& SceneScan(int width, int height, std::uint64_t seed = 1) {
  static std::map<std::tuple<int, int, std::uint64_t>, SimulatedScan> scans;
  const auto key = std::make_tuple(width, height, seed);
  auto it = scans.find(key);
  if (it == scans.end()) {
    DepthCamera camera;
    camera.intrinsics = CameraIntrinsics::Scaled(width, height);
    it = scans.emplace(key, SimulateScan(DefaultTerrain(), camera, seed)).first;
  }
  return it->second;
}

}  // namespace foothold::test
