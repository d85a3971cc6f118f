// Shared by the mapper's tests: simulated frames of a walk, in the sensor frame, and the map's
// claims for the truth evaluation.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "foothold/cloud/transform_cloud.h"
#include "foothold/map/patch_map.h"
#include "foothold/scene/simulate_scan.h"
#include "foothold/scene/truth_evaluation.h"
#include "foothold/scene/walk.h"

namespace foothold::test {

/// A walk of `frames` frames through `terrain` at width x height pixels (scene/walk.h), with
/// its scans.
struct WalkFrames {
  WalkTruth truth;
  std::vector<SimulatedScan> scans;
};

inline WalkFrames MakeWalk(const WalkOptions& walk, int width, int height,
                           const Terrain& terrain = DefaultTerrain(), std::uint64_t seed = 1) {
  WalkFrames out;
  out.truth.terrain = terrain;
  for (const Pose& X_WC : WalkCameraPoses(walk)) {
    DepthCamera camera;
    camera.intrinsics = CameraIntrinsics::Scaled(width, height);
    camera.X_WC = X_WC;
    out.truth.cameras.push_back(camera);
    out.truth.seeds.push_back(seed + out.truth.seeds.size());
  }
  out.scans = SimulateWalk(out.truth);
  return out;
}

/// A scan's cloud in its camera's frame, as a sensor delivers it.
inline PointCloud SensorCloud(const SimulatedScan& scan, const Pose& X_WC) {
  PointCloud cloud = TransformCloud(scan.cloud, X_WC.Inverse());
  cloud.has_viewpoint = false;
  return cloud;
}

/// The 0.20 x 0.10 m soles of a map's footholds.
inline std::vector<SoleClaim> MapClaims(const PatchMap& map) {
  std::vector<SoleClaim> claims;
  for (const MapPatch& p : map.patches()) {
    claims.push_back(
        {p.contact->contact->X_WS, Eigen::Vector2d(0.10, 0.05), p.contact->contact->stable});
  }
  return claims;
}

/// Pairs of footholds of one surface (sole normals within 10 degrees, each centre within 3 cm of
/// the other's sole plane) whose centres are closer than `distance_m` on the ground: the same
/// place of the same surface held twice.
inline std::size_t DuplicatePairs(const PatchMap& map, double distance_m) {
  std::size_t pairs = 0;
  const std::vector<MapPatch>& p = map.patches();
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector3d ni = p[i].contact->contact->X_WS.R().col(2);
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const Eigen::Vector3d nj = p[j].contact->contact->X_WS.R().col(2);
      const Eigen::Vector3d d = p[j].p_W - p[i].p_W;
      if ((map.Ground(p[i].p_W) - map.Ground(p[j].p_W)).norm() >= distance_m) continue;
      if (ni.dot(nj) < std::cos(10.0 * M_PI / 180.0)) continue;
      if (std::abs(ni.dot(d)) > 0.03 || std::abs(nj.dot(d)) > 0.03) continue;
      ++pairs;
    }
  }
  return pairs;
}

}  // namespace foothold::test
