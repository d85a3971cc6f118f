// A terrain: a list of labelled analytic primitives (see primitives.h) in the world frame W
// (meters, z up), and the built-in rough-terrain world.
#pragma once

#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "foothold/scene/primitives.h"
#include "foothold/scene/ray.h"

namespace foothold {

/// One primitive of a terrain with a label for people ("ground", "rock", "step", ...).
struct TerrainElement {
  std::string label;
  Primitive shape;
};

/// The nearest hit of a ray on a terrain, and which element it hit.
struct TerrainHit {
  RayHit hit;
  int element = -1;  ///< Index into Terrain::elements().
};

class Terrain {
 public:
  Terrain() = default;
  explicit Terrain(std::vector<TerrainElement> elements) : elements_(std::move(elements)) {}

  void Add(std::string label, Primitive shape);
  const std::vector<TerrainElement>& elements() const { return elements_; }

  /// The nearest crossing of any element's surface with t_min < t < t_max. Overlapping solids
  /// act as their union for rays that start outside them all.
  /// @throws std::invalid_argument for a ray that is not finite or has a zero direction.
  std::optional<TerrainHit> Intersect(const Ray& ray, double t_min = 0.0,
                                      double t_max = std::numeric_limits<double>::infinity()) const;

 private:
  std::vector<TerrainElement> elements_;
};

/// The built-in rough-terrain world, about 2.4 m x 2.0 m of features in front of the default
/// camera (depth_camera.h), in W with z up and the ground at z = 0:
///  - "ground": the plane z = 0, with a hole for the bowl;
///  - "bowl": a concave paraboloid, rim radius 0.25 m at (1.00, 0.40), 0.06 m deep
///    (curvature 1.92 1/m);
///  - "step 1".."step 3": a staircase of boxes 0.08, 0.16, 0.24 m high on the right (y < 0),
///    turned 10 degrees about z;
///  - "slope": a box tilted 15 degrees, rising away from the camera at the far left;
///  - "ridge": a half-cylinder of radius 0.07 m, 0.7 m long, lying on the ground near the
///    camera, its axis turned 30 degrees from the world y axis;
///  - "rock 1".."rock 6": spherical and ellipsoidal caps 4 to 6 cm high.
/// Every feature lies within x in [0.4, 2.3] m, y in [-0.9, 0.9] m.
Terrain DefaultTerrain();

}  // namespace foothold
