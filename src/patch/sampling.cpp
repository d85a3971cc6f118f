#include "foothold/patch/sampling.h"

#include <cmath>
#include <string>

#include "foothold/common/error.h"

namespace foothold {
namespace {

constexpr double kMaxGridNodes = 1e8;
constexpr int kMaxMeshResolution = 1024;

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

std::vector<Eigen::Vector3d> SampleGrid(const Patch& patch, double spacing_m) {
  RequireValue(std::isfinite(spacing_m) && spacing_m > 0.0, "spacing_m", spacing_m,
               "must be a finite grid spacing > 0 (m)");
  const auto [lo, hi] = patch.boundary().BoundingBox();
  const double i0 = std::ceil(lo.x() / spacing_m);
  const double i1 = std::floor(hi.x() / spacing_m);
  const double j0 = std::ceil(lo.y() / spacing_m);
  const double j1 = std::floor(hi.y() / spacing_m);
  const double nodes = (i1 - i0 + 1.0) * (j1 - j0 + 1.0);
  RequireValue(nodes <= kMaxGridNodes, "spacing_m", spacing_m,
               "gives more than 1e8 grid nodes over the boundary's bounding box");
  std::vector<Eigen::Vector3d> out;
  for (double j = j0; j <= j1; ++j) {
    for (double i = i0; i <= i1; ++i) {
      const Eigen::Vector2d u(i * spacing_m, j * spacing_m);
      if (patch.boundary().Contains(u)) out.push_back(patch.SurfacePointWorld(u));
    }
  }
  return out;
}

std::vector<Eigen::Vector2d> SampleBoundaryUniform(const Boundary& boundary, int n,
                                                   std::mt19937_64& rng) {
  RequireValue(n >= 0, "n", n, "must be >= 0 (number of points)");
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<Eigen::Vector2d> out;
  out.reserve(static_cast<std::size_t>(n));
  const std::span<const double> d = boundary.parameters();
  if (!boundary.IsPolygon()) {
    // The unit disc sampled with radius sqrt(s) (area element r dr da), stretched to the ellipse:
    // the affine map keeps the density uniform.
    const double dx = d[0];
    const double dy = boundary.type() == BoundaryType::kCircle ? d[0] : d[1];
    for (int i = 0; i < n; ++i) {
      const double r = std::sqrt(unit(rng));
      const double a = 2.0 * M_PI * unit(rng);
      out.emplace_back(dx * r * std::cos(a), dy * r * std::sin(a));
    }
    return out;
  }
  // The polygon is the union of the triangles (0, v_i, v_i+1) (the origin is inside).
  const std::vector<Eigen::Vector2d> v = boundary.Vertices();
  double cumulative[4];
  double total = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    total += 0.5 * Cross(v[i], v[(i + 1) % 4]);
    cumulative[i] = total;
  }
  for (int k = 0; k < n; ++k) {
    const double pick = unit(rng) * total;
    std::size_t t = 0;
    while (t < 3 && pick >= cumulative[t]) ++t;
    // Uniform in the parallelogram spanned by a and b, folded onto the triangle.
    double s1 = unit(rng);
    double s2 = unit(rng);
    if (s1 + s2 > 1.0) {
      s1 = 1.0 - s1;
      s2 = 1.0 - s2;
    }
    out.push_back(s1 * v[t] + s2 * v[(t + 1) % 4]);
  }
  return out;
}

std::vector<Eigen::Vector3d> SampleUniform(const Patch& patch, int n, std::mt19937_64& rng) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(static_cast<std::size_t>(std::max(n, 0)));
  for (const Eigen::Vector2d& u : SampleBoundaryUniform(patch.boundary(), n, rng)) {
    out.push_back(patch.SurfacePointWorld(u));
  }
  return out;
}

double MeshArea(const TriangleMesh& mesh) {
  double area = 0.0;
  for (const std::array<int, 3>& t : mesh.triangles) {
    const Eigen::Vector3d& a = mesh.vertices_W[static_cast<std::size_t>(t[0])];
    const Eigen::Vector3d& b = mesh.vertices_W[static_cast<std::size_t>(t[1])];
    const Eigen::Vector3d& c = mesh.vertices_W[static_cast<std::size_t>(t[2])];
    area += 0.5 * (b - a).cross(c - a).norm();
  }
  return area;
}

TriangleMesh MakeMesh(const Patch& patch, int resolution) {
  RequireValue(resolution >= 1 && resolution <= kMaxMeshResolution, "resolution", resolution,
               "must be in [1, 1024] (rings of the mesh)");
  const int rings = resolution;
  const int m = 8 * resolution;
  const std::vector<Eigen::Vector2d> perimeter = patch.boundary().SamplePerimeter(m);
  TriangleMesh mesh;
  mesh.vertices_W.reserve(1 + static_cast<std::size_t>(rings) * static_cast<std::size_t>(m));
  mesh.vertices_W.push_back(patch.SurfacePointWorld(Eigen::Vector2d::Zero()));
  for (int i = 1; i <= rings; ++i) {
    const double s = static_cast<double>(i) / rings;  // exactly 1 on the outer ring
    for (const Eigen::Vector2d& p : perimeter)
      mesh.vertices_W.push_back(patch.SurfacePointWorld(s * p));
  }
  auto index = [m](int ring, int j) { return 1 + (ring - 1) * m + (j % m); };
  mesh.triangles.reserve(static_cast<std::size_t>(m) * static_cast<std::size_t>(2 * rings - 1));
  for (int j = 0; j < m; ++j) mesh.triangles.push_back({0, index(1, j), index(1, j + 1)});
  for (int i = 2; i <= rings; ++i) {
    for (int j = 0; j < m; ++j) {
      mesh.triangles.push_back({index(i - 1, j), index(i, j), index(i, j + 1)});
      mesh.triangles.push_back({index(i - 1, j), index(i, j + 1), index(i - 1, j + 1)});
    }
  }
  return mesh;
}

PointCloud SamplePatchCloud(std::span<const Patch> patches, int points_per_patch,
                            double noise_sigma_m, std::mt19937_64& rng) {
  RequireValue(points_per_patch >= 0, "points_per_patch", points_per_patch, "must be >= 0");
  RequireValue(std::isfinite(noise_sigma_m) && noise_sigma_m >= 0.0, "noise_sigma_m", noise_sigma_m,
               "must be a finite standard deviation >= 0 (m)");
  PointCloud cloud;
  cloud.points.reserve(patches.size() * static_cast<std::size_t>(points_per_patch));
  std::normal_distribution<double> noise(0.0, 1.0);
  for (const Patch& patch : patches) {
    for (const Eigen::Vector2d& u :
         SampleBoundaryUniform(patch.boundary(), points_per_patch, rng)) {
      Eigen::Vector3d p_W = patch.SurfacePointWorld(u);
      if (noise_sigma_m > 0.0) p_W += noise_sigma_m * noise(rng) * patch.NormalWorld(u);
      cloud.points.push_back(p_W.cast<float>());
    }
  }
  cloud.width = static_cast<std::uint32_t>(cloud.points.size());
  cloud.height = 1;
  cloud.fields = {{"x", 'F', 4, 1}, {"y", 'F', 4, 1}, {"z", 'F', 4, 1}};
  return cloud;
}

}  // namespace foothold
