#include "foothold/patch/sampling.h"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "support/random_patch.h"

namespace foothold {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Expects the world point to lie on the patch: inside its boundary and at height zl(u).
void ExpectOnPatch(const Patch& p, const Eigen::Vector3d& p_W, double tolerance) {
  const Eigen::Vector3d q = p.pose().ToLocal(p_W);
  const Eigen::Vector2d u = q.head<2>();
  const double scale = p.boundary().CircumscribedRadius();
  EXPECT_LE(p.boundary().Implicit(u), p.boundary().IsPolygon() ? tolerance : tolerance / scale)
      << ToString(p.surface()) << " u " << u.transpose();
  const double z = p.Height(u);
  ASSERT_TRUE(std::isfinite(z)) << ToString(p.surface()) << " u " << u.transpose();
  // Near a vertical rim a tiny error in u is a large error in z: compare along the normal.
  const Eigen::Vector3d n = p.NormalLocal(u);
  EXPECT_LT(std::abs(n.z() * (q.z() - z)), tolerance) << ToString(p.surface());
}

// Gauss-Legendre nodes and weights on [0, 1] (Newton on P_n, Golub-Welsch not needed for n ~ 40).
void GaussLegendre01(int n, std::vector<double>& x, std::vector<double>& w) {
  x.resize(n);
  w.resize(n);
  for (int i = 0; i < n; ++i) {
    double t = std::cos(M_PI * (i + 0.75) / (n + 0.5));
    double dp = 0.0;
    for (int it = 0; it < 100; ++it) {
      double p0 = 1.0;
      double p1 = t;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2 * k - 1) * t * p1 - (k - 1) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      dp = n * (t * p1 - p0) / (t * t - 1.0);
      const double step = p1 / dp;
      t -= step;
      if (std::abs(step) < 1e-16) break;
    }
    x[i] = 0.5 * (1.0 + t);
    w[i] = 1.0 / ((1.0 - t * t) * dp * dp);  // 2 / ((1 - t^2) P'^2), halved for [0, 1]
  }
}

// The surface area of the bounded patch (m^2): closed forms where they exist, else quadrature of
// sqrt(1 + |grad zl|^2) over the ellipse in stretched polar coordinates.
double SurfaceArea(const Patch& p) {
  const std::span<const double> d = p.boundary().parameters();
  const double kx = p.k().x();
  const double ky = p.k().y();
  switch (p.surface()) {
    case SurfaceType::kPlane:
      return p.boundary().Area();
    case SurfaceType::kSphere:  // cap of height h on a sphere of radius 1/|k|: 2 pi R h
      return 2 * M_PI / std::abs(kx) * std::abs(p.Height(Eigen::Vector2d(d[0], 0)));
    case SurfaceType::kCylinder:  // length 2 dx times the arc 2 R asin(|k| dy)
      return 2 * d[0] * 2 * std::asin(std::abs(ky) * d[1]) / std::abs(ky);
    case SurfaceType::kCircularParaboloid: {
      // Integral of 2 pi r sqrt(1 + k^2 r^2) dr from 0 to r.
      const double k2 = kx * kx;
      return 2 * M_PI / (3 * k2) * (std::pow(1 + k2 * d[0] * d[0], 1.5) - 1);
    }
    case SurfaceType::kCylindricParaboloid: {
      // Length 2 a along the axis times the parabola's arc 2 (b sqrt(1 + k^2 b^2) + asinh(|k|
      // b)/|k|)/2.
      const double k = std::abs(kx) > 0 ? std::abs(kx) : std::abs(ky);
      const double a = std::abs(kx) > 0 ? d[1] : d[0];
      const double b = std::abs(kx) > 0 ? d[0] : d[1];
      return 2 * a * (b * std::sqrt(1 + k * k * b * b) + std::asinh(k * b) / k);
    }
    default: {
      std::vector<double> x, w;
      GaussLegendre01(40, x, w);
      const int na = 400;
      double area = 0.0;
      for (int i = 0; i < na; ++i) {
        const double a = 2 * M_PI * i / na;
        for (int j = 0; j < 40; ++j) {
          const Eigen::Vector2d u(d[0] * x[j] * std::cos(a), d[1] * x[j] * std::sin(a));
          area += w[j] * x[j] * std::sqrt(1 + p.HeightGradient(u).squaredNorm());
        }
      }
      return area * d[0] * d[1] * 2 * M_PI / na;
    }
  }
}

TEST(Sampling, GaussLegendreIntegratesPolynomialsExactly) {
  std::vector<double> x, w;
  GaussLegendre01(40, x, w);
  for (int power : {0, 1, 7, 40, 79}) {
    double sum = 0.0;
    for (int i = 0; i < 40; ++i) sum += w[i] * std::pow(x[i], power);
    EXPECT_NEAR(sum, 1.0 / (power + 1), 1e-14) << power;
  }
}

TEST(Sampling, GridPointsAreOnTheGridInsideAndOnTheSurface) {
  std::mt19937_64 rng(41);
  for (const Patch& p : test::RandomPatches(5, rng)) {
    const double s = p.boundary().CircumscribedRadius() / 7.3;
    const std::vector<Eigen::Vector3d> grid = SampleGrid(p, s);
    // Brute force: every integer node in a generous square.
    std::size_t expected = 0;
    for (int j = -20; j <= 20; ++j) {
      for (int i = -20; i <= 20; ++i)
        expected += p.boundary().Contains(Eigen::Vector2d(i * s, j * s));
    }
    EXPECT_EQ(grid.size(), expected) << ToString(p.surface());
    for (const Eigen::Vector3d& p_W : grid) {
      ExpectOnPatch(p, p_W, 1e-12);
      const Eigen::Vector2d ij = p.pose().ToLocal(p_W).head<2>() / s;
      EXPECT_NEAR(ij.x(), std::round(ij.x()), 1e-9);
      EXPECT_NEAR(ij.y(), std::round(ij.y()), 1e-9);
    }
    // The apex is a grid node.
    bool apex = false;
    for (const Eigen::Vector3d& p_W : grid) apex |= p_W == p.apex_W();
    EXPECT_TRUE(apex);
  }
}

TEST(Sampling, GridCountApproachesAreaOverSpacingSquared) {
  const Patch p(SurfaceType::kPlane, {0, 0}, Boundary::Quad(0.3, 0.2, 0.25, 0.1, 0.6), Pose());
  const double s = 0.002;
  const double n = static_cast<double>(SampleGrid(p, s).size());
  EXPECT_NEAR(n * s * s, p.boundary().Area(), 0.01 * p.boundary().Area());
  // A spacing larger than the patch leaves only the apex.
  EXPECT_EQ(SampleGrid(p, 10.0).size(), 1u);
}

TEST(Sampling, GridRejectsBadSpacing) {
  const Patch p(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.5), Pose());
  for (double bad : {0.0, -0.01, kNaN, kInf}) {
    EXPECT_THROW(SampleGrid(p, bad), std::invalid_argument) << bad;
  }
  try {
    SampleGrid(p, 1e-6);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("spacing_m"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("1e8"), std::string::npos) << e.what();
  }
}

TEST(Sampling, UniformPointsAreInsideAndOnTheSurface) {
  std::mt19937_64 rng(42);
  for (const Patch& p : test::RandomPatches(5, rng)) {
    const std::vector<Eigen::Vector3d> pts = SampleUniform(p, 300, rng);
    ASSERT_EQ(pts.size(), 300u);
    for (const Eigen::Vector3d& p_W : pts) ExpectOnPatch(p, p_W, 1e-12);
  }
  const Patch p(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.5), Pose());
  EXPECT_TRUE(SampleUniform(p, 0, rng).empty());
  EXPECT_THROW(SampleUniform(p, -1, rng), std::invalid_argument);
  EXPECT_THROW(SampleBoundaryUniform(p.boundary(), -5, rng), std::invalid_argument);
}

// Uniform density: the fraction of samples in a sub-region equals its share of the area.
TEST(Sampling, UniformPointsHaveUniformDensity) {
  std::mt19937_64 rng(43);
  const int n = 40000;
  for (BoundaryType type : {BoundaryType::kCircle, BoundaryType::kEllipse, BoundaryType::kRectangle,
                            BoundaryType::kQuad}) {
    for (int trial = 0; trial < 3; ++trial) {
      const Boundary b = test::RandomBoundary(type, rng);
      const std::vector<Eigen::Vector2d> u = SampleBoundaryUniform(b, n, rng);
      // The boundary scaled by 1/2 about the origin holds 1/4 of the area (it is star-shaped).
      int half = 0;
      for (const Eigen::Vector2d& p : u) {
        ASSERT_TRUE(b.Contains(p, 1e-12)) << ToString(type);
        half += b.Contains(2.0 * p);
      }
      const double sigma = std::sqrt(0.25 * 0.75 / n);
      EXPECT_NEAR(static_cast<double>(half) / n, 0.25, 5 * sigma) << ToString(type);
      // Sectors: quadrants for the symmetric shapes, the fan triangles for polygons.
      std::vector<double> share;
      std::vector<int> count;
      if (b.IsPolygon()) {
        const std::vector<Eigen::Vector2d> v = b.Vertices();
        count.assign(4, 0);
        for (int i = 0; i < 4; ++i) share.push_back(0.5 * Cross(v[i], v[(i + 1) % 4]) / b.Area());
        for (const Eigen::Vector2d& p : u) {
          for (int i = 0; i < 4; ++i) {
            if (Cross(v[i], p) >= 0 && Cross(p, v[(i + 1) % 4]) > 0) {
              ++count[i];
              break;
            }
          }
        }
      } else {
        share.assign(4, 0.25);
        count.assign(4, 0);
        for (const Eigen::Vector2d& p : u) ++count[(p.x() < 0) + 2 * (p.y() < 0)];
      }
      int total = 0;
      for (int i = 0; i < 4; ++i) {
        const double sd = std::sqrt(share[i] * (1 - share[i]) / n);
        EXPECT_NEAR(static_cast<double>(count[i]) / n, share[i], 5 * sd + 1e-12)
            << ToString(type) << " sector " << i;
        total += count[i];
      }
      EXPECT_EQ(total, n);
    }
  }
}

TEST(Sampling, SamplingIsReproducibleFromTheSeed) {
  const Patch p(SurfaceType::kEllipticParaboloid, {2, 5}, Boundary::Ellipse(0.3, 0.2), Pose());
  std::mt19937_64 a(7);
  std::mt19937_64 b(7);
  EXPECT_EQ(SampleUniform(p, 100, a), SampleUniform(p, 100, b));
}

TEST(Sampling, MeshHasTheDocumentedLayout) {
  std::mt19937_64 rng(44);
  for (const Patch& p : test::RandomPatches(2, rng)) {
    for (int r : {1, 2, 5}) {
      const TriangleMesh mesh = MakeMesh(p, r);
      const int m = 8 * r;
      ASSERT_EQ(mesh.vertices_W.size(), static_cast<std::size_t>(1 + r * m));
      ASSERT_EQ(mesh.triangles.size(), static_cast<std::size_t>(m * (2 * r - 1)));
      EXPECT_EQ(mesh.vertices_W[0], p.apex_W());
      // The outer ring is the boundary samples, exactly on the boundary.
      const std::vector<Eigen::Vector2d> perimeter = p.boundary().SamplePerimeter(m);
      for (int j = 0; j < m; ++j) {
        const Eigen::Vector3d& v = mesh.vertices_W[static_cast<std::size_t>(1 + (r - 1) * m + j)];
        EXPECT_EQ(v, p.SurfacePointWorld(perimeter[static_cast<std::size_t>(j)]));
        const double f = p.boundary().Implicit(p.pose().ToLocal(v).head<2>());
        EXPECT_NEAR(f, 0.0, 1e-12) << ToString(p.surface());
      }
      for (const Eigen::Vector3d& v : mesh.vertices_W) ExpectOnPatch(p, v, 1e-12);
      for (const std::array<int, 3>& t : mesh.triangles) {
        for (int i : t) {
          EXPECT_GE(i, 0);
          EXPECT_LT(i, static_cast<int>(mesh.vertices_W.size()));
        }
      }
    }
  }
}

TEST(Sampling, MeshTrianglesFaceOutOfTheSurface) {
  std::mt19937_64 rng(45);
  for (const Patch& p : test::RandomPatches(3, rng)) {
    const TriangleMesh mesh = MakeMesh(p, 12);
    for (const std::array<int, 3>& t : mesh.triangles) {
      const Eigen::Vector3d& a = mesh.vertices_W[static_cast<std::size_t>(t[0])];
      const Eigen::Vector3d& b = mesh.vertices_W[static_cast<std::size_t>(t[1])];
      const Eigen::Vector3d& c = mesh.vertices_W[static_cast<std::size_t>(t[2])];
      const Eigen::Vector3d n = (b - a).cross(c - a);
      // Seen from the local +z side the triangle is counter-clockwise.
      EXPECT_GT(n.dot(p.apex_normal_W()), 0.0) << ToString(p.surface());
    }
  }
}

TEST(Sampling, PlaneMeshAreaIsTheBoundaryArea) {
  std::mt19937_64 rng(46);
  for (BoundaryType type : {BoundaryType::kCircle, BoundaryType::kEllipse, BoundaryType::kRectangle,
                            BoundaryType::kQuad}) {
    for (int trial = 0; trial < 5; ++trial) {
      const Patch p(SurfaceType::kPlane, {0, 0}, test::RandomBoundary(type, rng),
                    test::RandomPose(rng));
      for (int r : {1, 3, 16}) {
        const double area = MeshArea(MakeMesh(p, r));
        const double exact = p.boundary().Area();
        if (p.boundary().IsPolygon()) {
          // The fan covers the polygon exactly.
          EXPECT_NEAR(area, exact, 1e-12 * exact) << ToString(type) << " r " << r;
        } else {
          // The inscribed M-gon of the ellipse: its area is pi dx dy sin(2 pi / M) / (2 pi / M).
          const double a = 2 * M_PI / (8 * r);
          EXPECT_NEAR(area, exact * std::sin(a) / a, 1e-12 * exact) << ToString(type) << " r " << r;
        }
      }
    }
  }
}

TEST(Sampling, MeshAreaConvergesToTheSurfaceArea) {
  std::mt19937_64 rng(47);
  for (const Patch& p : test::RandomPatches(3, rng)) {
    const double exact = SurfaceArea(p);
    ASSERT_GT(exact, 0.0);
    EXPECT_GE(exact, p.boundary().Area() * (1 - 1e-12));  // a curved surface has more area
    // Faceting and the polygonized conic boundary both give errors of O(1/r^2); the rim of a
    // full hemisphere or half-cylinder, where the surface turns vertical, gives O(1/r^1.5). The
    // error may change sign between coarse resolutions, so compare against the coarsest ones.
    std::vector<double> errors;
    for (int r : {4, 8, 16, 32, 64}) {
      errors.push_back(std::abs(MeshArea(MakeMesh(p, r)) - exact) / exact);
    }
    const double coarse = std::max(errors[0], errors[1]);
    EXPECT_LT(errors[4], 0.05 * coarse + 1e-12) << ToString(p.surface());
    // From r = 16 to 64: a factor 16 for O(1/r^2), 8 for O(1/r^1.5).
    EXPECT_LT(errors[4], errors[2] / 6 + 1e-12) << ToString(p.surface());
    EXPECT_LT(errors[4], 1e-3) << ToString(p.surface());
  }
}

TEST(Sampling, MeshRejectsBadResolution) {
  const Patch p(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.5), Pose());
  for (int bad : {0, -1, 1025}) EXPECT_THROW(MakeMesh(p, bad), std::invalid_argument) << bad;
}

TEST(Sampling, PatchCloudWithoutNoiseLiesOnThePatches) {
  std::mt19937_64 rng(48);
  const std::vector<Patch> patches = test::RandomPatches(2, rng);
  const PointCloud cloud = SamplePatchCloud(patches, 200, 0.0, rng);
  ASSERT_EQ(cloud.size(), patches.size() * 200);
  EXPECT_EQ(cloud.width, cloud.size());
  EXPECT_EQ(cloud.height, 1u);
  EXPECT_FALSE(cloud.IsOrganized());
  ASSERT_EQ(cloud.fields.size(), 3u);
  EXPECT_EQ(cloud.fields[0].name, "x");
  EXPECT_EQ(cloud.fields[2].name, "z");
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Patch& p = patches[i / 200];
    // float storage: a relative error of about 6e-8 of the coordinates (a few meters).
    ExpectOnPatch(p, cloud.points[i].cast<double>(), 2e-6);
  }
}

TEST(Sampling, PatchCloudNoiseIsGaussianAlongTheNormal) {
  std::mt19937_64 rng(49);
  const double sigma = 0.01;
  const Patch plane(SurfaceType::kPlane, {0, 0}, Boundary::Rectangle(0.5, 0.3),
                    Pose(Eigen::Vector3d(0.4, -0.3, 0.2), Eigen::Vector3d(0.1, 0.2, 0.3)));
  const std::vector<Patch> patches = {plane};
  const int n = 20000;
  const PointCloud cloud = SamplePatchCloud(patches, n, sigma, rng);
  double sum = 0.0;
  double sum2 = 0.0;
  int within = 0;
  for (const Eigen::Vector3f& p : cloud.points) {
    const Eigen::Vector3d q = plane.pose().ToLocal(p.cast<double>());
    EXPECT_TRUE(plane.boundary().Contains(q.head<2>(), 1e-6));  // no tangential noise
    sum += q.z();
    sum2 += q.z() * q.z();
    within += std::abs(q.z()) <= sigma;
  }
  const double mean = sum / n;
  const double sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(mean, 0.0, 5 * sigma / std::sqrt(n));
  EXPECT_NEAR(sd, sigma, 5 * sigma / std::sqrt(2.0 * n));
  EXPECT_NEAR(static_cast<double>(within) / n, 0.6827, 0.015);  // Gaussian one-sigma mass
}

TEST(Sampling, PatchCloudRejectsBadArguments) {
  std::mt19937_64 rng(50);
  const std::vector<Patch> patches = {
      Patch(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.5), Pose())};
  EXPECT_THROW(SamplePatchCloud(patches, -1, 0.0, rng), std::invalid_argument);
  for (double bad : {-0.01, kNaN, kInf}) {
    try {
      SamplePatchCloud(patches, 10, bad, rng);
      ADD_FAILURE() << "no throw for " << bad;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("noise_sigma_m"), std::string::npos);
    }
  }
  EXPECT_EQ(SamplePatchCloud(patches, 0, 0.0, rng).size(), 0u);
  EXPECT_EQ(SamplePatchCloud({}, 10, 0.0, rng).size(), 0u);
}

}  // namespace
}  // namespace foothold
