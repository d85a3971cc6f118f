// Points and meshes on a bounded patch: for drawing, synthetic test clouds and coverage checks.
//
// All sampling is in the patch's local parameter u = (x, y) (m): a point u inside the boundary is
// lifted to the surface point (u, zl(u)) in L and mapped to the world by the patch pose X_WL.
// "Uniform" means uniform in u over the boundary (the density on a curved surface is higher where
// it is steep).
#pragma once

#include <array>
#include <random>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "foothold/cloud/point_cloud.h"
#include "foothold/patch/boundary.h"
#include "foothold/patch/patch.h"

namespace foothold {

/// World points (m) of the patch over the square grid u = (i s, j s), i and j integers, s =
/// spacing_m, that lie inside the boundary (Boundary::Contains). The grid passes through the apex.
/// Points are ordered by rows (j), then columns (i), both increasing.
/// @throws std::invalid_argument unless 0 < spacing_m < inf, or if the grid over the boundary's
///     bounding box would have more than 1e8 nodes.
std::vector<Eigen::Vector3d> SampleGrid(const Patch& patch, double spacing_m);

/// `n` local points u_L (m) drawn independently and uniformly from the region inside `boundary`.
/// Exact, without rejection: conics by u = (dx sqrt(s) cos a, dy sqrt(s) sin a) with s, a uniform;
/// polygons by picking one of the four triangles (origin, v_i, v_i+1) in proportion to its area
/// and a uniform point in it.
/// @throws std::invalid_argument if n < 0.
std::vector<Eigen::Vector2d> SampleBoundaryUniform(const Boundary& boundary, int n,
                                                   std::mt19937_64& rng);

/// `n` world points (m) of the patch, uniform in u over the boundary (SampleBoundaryUniform).
/// @throws std::invalid_argument if n < 0.
std::vector<Eigen::Vector3d> SampleUniform(const Patch& patch, int n, std::mt19937_64& rng);

/// A triangle mesh in the world frame.
struct TriangleMesh {
  std::vector<Eigen::Vector3d> vertices_W;  ///< Vertex positions (m), world frame.
  /// Vertex indices of each triangle, counter-clockwise seen from the patch's local +z side (so
  /// that the right-hand normals point out of the surface, toward the sensor).
  std::vector<std::array<int, 3>> triangles;
};

/// The total area (m^2) of the mesh's triangles.
double MeshArea(const TriangleMesh& mesh);

/// A mesh of the bounded patch for drawing. With R = resolution and M = 8 R points on the
/// boundary (Boundary::SamplePerimeter(M), which contains a polygon's vertices), the vertices are
/// the apex (index 0) and R rings u = (i / R) P_j, i = 1..R, j = 0..M-1 (index 1 + (i-1) M + j),
/// lifted to the surface: a polar grid for circles and ellipses, a fan of the polygon (it is
/// star-shaped about the origin) for rectangles and quads. The outer ring is exactly the boundary
/// samples, so those vertices lie on the boundary. 1 + R M vertices and M (2 R - 1) triangles.
/// For a plane with a polygon boundary the mesh covers the polygon exactly.
/// @throws std::invalid_argument unless 1 <= resolution <= 1024.
TriangleMesh MakeMesh(const Patch& patch, int resolution);

/// A synthetic cloud: `points_per_patch` points on each patch, uniform in u
/// (SampleBoundaryUniform), each moved along the patch's unit normal at that point by Gaussian
/// noise of standard deviation noise_sigma_m (m). Points are in the world frame, patch by patch,
/// as an unorganized cloud (width = size, height = 1) with fields x, y, z (float, 4 bytes).
/// @throws std::invalid_argument if points_per_patch < 0 or noise_sigma_m is negative or not
///     finite.
PointCloud SamplePatchCloud(std::span<const Patch> patches, int points_per_patch,
                            double noise_sigma_m, std::mt19937_64& rng);

}  // namespace foothold
