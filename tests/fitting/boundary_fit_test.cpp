#include "foothold/fitting/boundary_fit.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "fitting/convex_hull.h"
#include "foothold/geometry/so3.h"
#include "support/random_patch.h"

namespace foothold {
namespace {

using internal::ConvexHull;
using internal::PolygonArea;

constexpr int kPoints = 500;
constexpr int kTrials = 150;
constexpr double kP = kDefaultCoverageProbability;

using test::RandomPoseInBox;

// The min / max of a ratio over trials, for the summary line.
struct Range {
  double lo = std::numeric_limits<double>::infinity();
  double hi = -std::numeric_limits<double>::infinity();
  void Add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
};

void Report(const std::string& what, const Range& r) {
  std::printf("[ ratio    ] %-44s fitted/true in [%.3f, %.3f]\n", what.c_str(), r.lo, r.hi);
}

// A region of the local xy plane: uniform samples and its shape in its own frame, placed at
// `centre` with its x axis at angle `theta`.
enum class Region { kDisk, kEllipse, kRectangle, kQuad };

struct RegionSample {
  std::vector<Eigen::Vector2d> u_L;      // in the patch's local frame
  std::vector<Eigen::Vector2d> corners;  // polygon vertices in the local frame (rect, quad)
  double a = 0.0;                        // radius / radii / half-widths in the region frame
  double b = 0.0;
};

Eigen::Vector2d Rotate(double theta, const Eigen::Vector2d& v) {
  return Eigen::Vector2d(std::cos(theta) * v.x() - std::sin(theta) * v.y(),
                         std::sin(theta) * v.x() + std::cos(theta) * v.y());
}

RegionSample SampleRegion(Region region, double a, double b, const Boundary* quad,
                          const Eigen::Vector2d& centre, double theta, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RegionSample s;
  s.a = a;
  s.b = b;
  while (static_cast<int>(s.u_L.size()) < kPoints) {
    Eigen::Vector2d v;
    if (region == Region::kQuad) {
      const auto [lo, hi] = quad->BoundingBox();
      v = lo + (hi - lo).cwiseProduct(Eigen::Vector2d(0.5 * (u(rng) + 1), 0.5 * (u(rng) + 1)));
      if (!quad->Contains(v)) continue;
    } else {
      v = Eigen::Vector2d(a * u(rng), b * u(rng));
      if (region != Region::kRectangle &&
          (v.x() * v.x() / (a * a) + v.y() * v.y() / (b * b) > 1.0)) {
        continue;
      }
    }
    s.u_L.push_back(centre + Rotate(theta, v));
  }
  std::vector<Eigen::Vector2d> corners;
  if (region == Region::kRectangle) corners = {{a, b}, {-a, b}, {-a, -b}, {a, -b}};
  if (region == Region::kQuad) corners = quad->Vertices();
  for (const Eigen::Vector2d& c : corners) s.corners.push_back(centre + Rotate(theta, c));
  return s;
}

std::vector<Eigen::Vector3d> ToWorld(const Pose& X_WL, const std::vector<Eigen::Vector2d>& u,
                                     const Patch* surface, std::mt19937_64& rng) {
  std::normal_distribution<double> noise(0.0, 0.0005);
  std::vector<Eigen::Vector3d> p;
  for (const Eigen::Vector2d& v : u) {
    const double z = surface ? surface->Height(v) : 0.0;
    p.push_back(X_WL.ToWorld(Eigen::Vector3d(v.x(), v.y(), z + noise(rng))));
  }
  return p;
}

// World points of a fitted boundary's polygon (rect, quad).
std::vector<Eigen::Vector2d> FittedCornersInOldFrame(const BoundaryFit& fit, const Pose& X_WL) {
  std::vector<Eigen::Vector2d> out;
  for (const Eigen::Vector2d& v : fit.boundary.Vertices()) {
    out.push_back(X_WL.ToLocal(fit.X_WL.ToWorld(Eigen::Vector3d(v.x(), v.y(), 0.0))).head<2>());
  }
  return out;
}

// The largest distance from a vertex of one polygon to the nearest vertex of the other.
double VertexDistance(const std::vector<Eigen::Vector2d>& a,
                      const std::vector<Eigen::Vector2d>& b) {
  double worst = 0.0;
  for (const auto* pair : {&a, &b}) {
    const auto& from = *pair;
    const auto& to = pair == &a ? b : a;
    for (const Eigen::Vector2d& v : from) {
      double best = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector2d& w : to) best = std::min(best, (v - w).norm());
      worst = std::max(worst, best);
    }
  }
  return worst;
}

// The largest corner error of a fitted rectangle against the region's rectangle [-a, a] x [-b, b]
// at `centre`, angle `theta`: per axis of the region, as a fraction of that half-width.
double CornerError(const std::vector<Eigen::Vector2d>& fitted, const Eigen::Vector2d& centre,
                   double theta, double a, double b) {
  double worst = 0.0;
  for (const Eigen::Vector2d& f : fitted) {
    const Eigen::Vector2d v = Rotate(-theta, f - centre);
    double best = std::numeric_limits<double>::infinity();
    for (const Eigen::Vector2d& c : {Eigen::Vector2d(a, b), Eigen::Vector2d(-a, b),
                                     Eigen::Vector2d(-a, -b), Eigen::Vector2d(a, -b)}) {
      best = std::min(best, std::max(std::abs(v.x() - c.x()) / a, std::abs(v.y() - c.y()) / b));
    }
    worst = std::max(worst, best);
  }
  return worst;
}

// The fitted frame must stay a valid patch frame: same normal, origin in the old xy plane.
void ExpectInPlaneMove(const Pose& before, const Pose& after) {
  EXPECT_NEAR((before.R().col(2) - after.R().col(2)).norm(), 0.0, 1e-9);
  EXPECT_NEAR(before.ToLocal(after.t()).z(), 0.0, 1e-9);
}

TEST(FitBoundary, PlaneBoundariesMatchEvenlySpreadRegions) {
  std::mt19937_64 rng(21);
  std::uniform_real_distribution<double> size(0.03, 0.5);
  std::uniform_real_distribution<double> aspect(1.0, 4.0);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::uniform_real_distribution<double> offset(-0.3, 0.3);
  std::uniform_real_distribution<double> unit(0.5, 1.0);
  std::uniform_real_distribution<double> gamma(0.35, 1.22);
  Range circle, ellipse_x, ellipse_y, rect_x, rect_y, quad_area, quad_vertex, rect_vertex;
  for (int trial = 0; trial < kTrials; ++trial) {
    const Pose X_WL = RandomPoseInBox(rng, 2.0, Eigen::Vector3d::Ones());
    const Eigen::Vector2d centre(offset(rng), offset(rng));
    const double theta = angle(rng);
    const double a = size(rng);
    const double b = a / aspect(rng);
    // Disk -> circle.
    {
      const RegionSample s = SampleRegion(Region::kDisk, a, a, nullptr, centre, theta, rng);
      const BoundaryFit fit =
          FitBoundary(SurfaceType::kPlane, Eigen::Vector2d::Zero(), X_WL, BoundaryType::kCircle,
                      ToWorld(X_WL, s.u_L, nullptr, rng), kP);
      ExpectInPlaneMove(X_WL, fit.X_WL);
      const double r = fit.boundary.parameters()[0] / a;
      circle.Add(r);
      EXPECT_NEAR(r, 1.0, 0.25);
      EXPECT_LT((X_WL.ToLocal(fit.X_WL.t()).head<2>() - centre).norm(), 0.1 * a);
    }
    // Ellipse -> ellipse.
    {
      const RegionSample s = SampleRegion(Region::kEllipse, a, b, nullptr, centre, theta, rng);
      const BoundaryFit fit =
          FitBoundary(SurfaceType::kPlane, Eigen::Vector2d::Zero(), X_WL, BoundaryType::kEllipse,
                      ToWorld(X_WL, s.u_L, nullptr, rng), kP);
      ExpectInPlaneMove(X_WL, fit.X_WL);
      const double rx = fit.boundary.parameters()[0] / a;
      const double ry = fit.boundary.parameters()[1] / b;
      ellipse_x.Add(rx);
      ellipse_y.Add(ry);
      EXPECT_NEAR(rx, 1.0, 0.25);
      EXPECT_NEAR(ry, 1.0, 0.25);
      EXPECT_LT((X_WL.ToLocal(fit.X_WL.t()).head<2>() - centre).norm(), 0.1 * a);
      if (a > 1.5 * b) {  // the major axis must follow the region's
        const Eigen::Vector2d x_fit = X_WL.DirectionToLocal(fit.X_WL.R().col(0)).head<2>();
        EXPECT_GT(std::abs(x_fit.dot(Rotate(theta, Eigen::Vector2d::UnitX()))), std::cos(0.1));
      }
    }
    // Rectangle -> rectangle (squares included: the moments cannot orient those).
    {
      const double bb = trial % 4 == 0 ? a : b;
      const RegionSample s = SampleRegion(Region::kRectangle, a, bb, nullptr, centre, theta, rng);
      const BoundaryFit fit =
          FitBoundary(SurfaceType::kPlane, Eigen::Vector2d::Zero(), X_WL, BoundaryType::kRectangle,
                      ToWorld(X_WL, s.u_L, nullptr, rng), kP);
      ExpectInPlaneMove(X_WL, fit.X_WL);
      const double rx = fit.boundary.parameters()[0] / a;
      const double ry = fit.boundary.parameters()[1] / bb;
      rect_x.Add(rx);
      rect_y.Add(ry);
      EXPECT_NEAR(rx, 1.0, 0.25);
      EXPECT_NEAR(ry, 1.0, 0.25);
      // Corners per axis of the region (a tilted square's corners would be 0.41 off).
      const double vertex = CornerError(FittedCornersInOldFrame(fit, X_WL), centre, theta, a, bb);
      rect_vertex.Add(vertex);
      EXPECT_LT(vertex, 0.25) << "trial " << trial;
    }
    // Quad -> quad.
    {
      const Boundary truth =
          Boundary::Quad(a * unit(rng), a * unit(rng), a * unit(rng), a * unit(rng), gamma(rng));
      const RegionSample s = SampleRegion(Region::kQuad, 0, 0, &truth, centre, theta, rng);
      const BoundaryFit fit =
          FitBoundary(SurfaceType::kPlane, Eigen::Vector2d::Zero(), X_WL, BoundaryType::kQuad,
                      ToWorld(X_WL, s.u_L, nullptr, rng), kP);
      ExpectInPlaneMove(X_WL, fit.X_WL);
      const double linear = std::sqrt(fit.boundary.Area() / truth.Area());
      quad_area.Add(linear);
      EXPECT_NEAR(linear, 1.0, 0.25);
      const double vertex =
          VertexDistance(FittedCornersInOldFrame(fit, X_WL), s.corners) / std::sqrt(truth.Area());
      quad_vertex.Add(vertex);
      EXPECT_LT(vertex, 0.25) << "trial " << trial;
    }
  }
  Report("plane circle radius (disk)", circle);
  Report("plane ellipse dx (ellipse)", ellipse_x);
  Report("plane ellipse dy (ellipse)", ellipse_y);
  Report("plane rectangle dx (rectangle)", rect_x);
  Report("plane rectangle dy (rectangle)", rect_y);
  Report("plane rect corner error / half-width", rect_vertex);
  Report("plane quad sqrt(area ratio) (quad)", quad_area);
  Report("plane quad max vertex error / sqrt(area)", quad_vertex);
}

TEST(FitBoundary, CurvedBoundariesMatchEvenlySpreadRegions) {
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> size(0.03, 0.3);
  std::uniform_real_distribution<double> aspect(1.0, 3.0);
  std::uniform_real_distribution<double> curvature(0.5, 3.0);
  std::uniform_real_distribution<double> slide(-0.1, 0.1);
  Range circ, sphere, ell_x, ell_y, hyp_x, hyp_y, cyl_x, cyl_y, cylp_x, cylp_y;
  for (int trial = 0; trial < kTrials; ++trial) {
    const Pose X_WL = RandomPoseInBox(rng, 2.0, Eigen::Vector3d::Ones());
    const double a = size(rng);
    const double b = a / aspect(rng);
    const double sign = trial % 2 == 0 ? 1.0 : -1.0;
    const double k = sign * curvature(rng);
    // Circular paraboloid and sphere: disk about the apex.
    for (SurfaceType type : {SurfaceType::kCircularParaboloid, SurfaceType::kSphere}) {
      const double kk = type == SurfaceType::kSphere ? std::min(std::abs(k), 0.9 / a) * sign : k;
      const Patch surface(type, Eigen::Vector2d(kk, kk), Boundary::Circle(a), X_WL);
      const RegionSample s =
          SampleRegion(Region::kDisk, a, a, nullptr, Eigen::Vector2d::Zero(), 0, rng);
      const BoundaryFit fit = FitBoundary(type, surface.k(), X_WL, BoundaryType::kCircle,
                                          ToWorld(X_WL, s.u_L, &surface, rng), kP);
      EXPECT_NEAR((fit.X_WL.t() - X_WL.t()).norm(), 0.0, 1e-12);  // the apex stays
      const double r = fit.boundary.parameters()[0] / a;
      (type == SurfaceType::kSphere ? sphere : circ).Add(r);
      EXPECT_NEAR(r, 1.0, 0.25);
      EXPECT_NO_THROW(Patch(type, surface.k(), fit.boundary, fit.X_WL));
    }
    // Elliptic and hyperbolic paraboloids: axis-aligned ellipse about the apex.
    for (SurfaceType type :
         {SurfaceType::kEllipticParaboloid, SurfaceType::kHyperbolicParaboloid}) {
      const Eigen::Vector2d kv(k, type == SurfaceType::kEllipticParaboloid ? 1.7 * k : -1.7 * k);
      const Patch surface(type, kv, Boundary::Ellipse(a, b), X_WL);
      const bool swap = trial % 3 == 0;  // the long axis along y
      const RegionSample s = SampleRegion(Region::kEllipse, swap ? b : a, swap ? a : b, nullptr,
                                          Eigen::Vector2d::Zero(), 0, rng);
      const BoundaryFit fit = FitBoundary(type, kv, X_WL, BoundaryType::kEllipse,
                                          ToWorld(X_WL, s.u_L, &surface, rng), kP);
      EXPECT_NEAR((fit.X_WL.t() - X_WL.t()).norm(), 0.0, 1e-12);
      const double rx = fit.boundary.parameters()[0] / s.a;
      const double ry = fit.boundary.parameters()[1] / s.b;
      (type == SurfaceType::kEllipticParaboloid ? ell_x : hyp_x).Add(rx);
      (type == SurfaceType::kEllipticParaboloid ? ell_y : hyp_y).Add(ry);
      EXPECT_NEAR(rx, 1.0, 0.25);
      EXPECT_NEAR(ry, 1.0, 0.25);
      EXPECT_NO_THROW(Patch(type, kv, fit.boundary, fit.X_WL));
    }
    // Cylindric paraboloid and cylinder: rectangle off the apex along the axis.
    for (SurfaceType type : {SurfaceType::kCylindricParaboloid, SurfaceType::kCylinder}) {
      const double ky = type == SurfaceType::kCylinder ? std::min(std::abs(k), 0.9 / b) * sign : k;
      const Eigen::Vector2d kv(0.0, ky);
      const Patch surface(type, kv, Boundary::Rectangle(a, b), X_WL);
      const double shift = slide(rng);
      const RegionSample s =
          SampleRegion(Region::kRectangle, a, b, nullptr, Eigen::Vector2d(shift, 0), 0, rng);
      const BoundaryFit fit = FitBoundary(type, kv, X_WL, BoundaryType::kRectangle,
                                          ToWorld(X_WL, s.u_L, &surface, rng), kP);
      const Eigen::Vector3d moved = X_WL.ToLocal(fit.X_WL.t());
      EXPECT_NEAR(moved.x(), shift, 0.1 * a);  // slid along the axis to the centroid...
      EXPECT_NEAR(moved.y(), 0.0, 1e-12);      // ...and only along it
      EXPECT_NEAR(moved.z(), 0.0, 1e-12);
      EXPECT_NEAR((fit.X_WL.R() - X_WL.R()).norm(), 0.0, 1e-9);
      const double rx = fit.boundary.parameters()[0] / a;
      const double ry = fit.boundary.parameters()[1] / b;
      (type == SurfaceType::kCylinder ? cyl_x : cylp_x).Add(rx);
      (type == SurfaceType::kCylinder ? cyl_y : cylp_y).Add(ry);
      EXPECT_NEAR(rx, 1.0, 0.25);
      EXPECT_NEAR(ry, 1.0, 0.25);
      EXPECT_NO_THROW(Patch(type, kv, fit.boundary, fit.X_WL));
    }
  }
  Report("circular paraboloid radius (disk)", circ);
  Report("sphere radius (disk)", sphere);
  Report("elliptic paraboloid dx (ellipse)", ell_x);
  Report("elliptic paraboloid dy (ellipse)", ell_y);
  Report("hyperbolic paraboloid dx (ellipse)", hyp_x);
  Report("hyperbolic paraboloid dy (ellipse)", hyp_y);
  Report("cylindric paraboloid dx (rectangle)", cylp_x);
  Report("cylindric paraboloid dy (rectangle)", cylp_y);
  Report("cylinder dx (rectangle)", cyl_x);
  Report("cylinder dy (rectangle)", cyl_y);
}

TEST(FitBoundary, CylindricParaboloidAlongYSlidesAlongY) {
  std::mt19937_64 rng(3);
  const Pose X_WL = RandomPoseInBox(rng, 2.0, Eigen::Vector3d::Ones());
  const Eigen::Vector2d kv(2.0, 0.0);  // zero curvature along y: the axis is local y
  const RegionSample s =
      SampleRegion(Region::kRectangle, 0.05, 0.2, nullptr, Eigen::Vector2d(0, 0.07), 0, rng);
  const Patch surface(SurfaceType::kCylindricParaboloid, kv, Boundary::Rectangle(1, 1), X_WL);
  const BoundaryFit fit =
      FitBoundary(SurfaceType::kCylindricParaboloid, kv, X_WL, BoundaryType::kRectangle,
                  ToWorld(X_WL, s.u_L, &surface, rng), 1.0);
  const Eigen::Vector3d moved = X_WL.ToLocal(fit.X_WL.t());
  EXPECT_NEAR(moved.x(), 0.0, 1e-12);
  EXPECT_NEAR(moved.y(), 0.07, 0.01);
  EXPECT_NEAR(fit.boundary.parameters()[0], 0.05, 0.01);
  EXPECT_NEAR(fit.boundary.parameters()[1], 0.2, 0.03);
}

TEST(FitBoundary, QuadVerticesArePointsAndTheFrameIsCanonical) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (int trial = 0; trial < 50; ++trial) {
    const Pose X_WL = RandomPoseInBox(rng, 2.0, Eigen::Vector3d::Ones());
    std::vector<Eigen::Vector2d> local;
    for (int i = 0; i < 200; ++i) local.emplace_back(u(rng), 0.5 * u(rng) + 0.3 * u(rng));
    std::vector<Eigen::Vector3d> p;
    for (const Eigen::Vector2d& v : local)
      p.push_back(X_WL.ToWorld(Eigen::Vector3d(v.x(), v.y(), 0)));
    const BoundaryFit fit = FitBoundary(SurfaceType::kPlane, Eigen::Vector2d::Zero(), X_WL,
                                        BoundaryType::kQuad, p, 1.0);
    // With p = 1 every fitted vertex is one of the points (a hull vertex).
    for (const Eigen::Vector2d& v : fit.boundary.Vertices()) {
      const Eigen::Vector3d w = fit.X_WL.ToWorld(Eigen::Vector3d(v.x(), v.y(), 0.0));
      double best = std::numeric_limits<double>::infinity();
      for (const Eigen::Vector3d& q : p) best = std::min(best, (q - w).norm());
      EXPECT_LT(best, 1e-9);
    }
    // The largest quad inside the hull.
    const std::vector<Eigen::Vector2d> hull = ConvexHull(local);
    EXPECT_LE(fit.boundary.Area(), PolygonArea(hull) + 1e-12);
    // Of the four labelings, the smallest spin (at most 45 degrees).
    const Eigen::Vector3d x = X_WL.DirectionToLocal(fit.X_WL.R().col(0));
    EXPECT_LE(std::abs(std::atan2(x.y(), x.x())), M_PI / 4 + 1e-9);
  }
}

TEST(FitBoundary, CoverageProbabilityScalesLengthsBySqrtP) {
  std::mt19937_64 rng(8);
  const Pose X_WL = RandomPoseInBox(rng, 2.0, Eigen::Vector3d::Ones());
  const RegionSample s =
      SampleRegion(Region::kEllipse, 0.2, 0.1, nullptr, Eigen::Vector2d(0.05, 0), 0.3, rng);
  const std::vector<Eigen::Vector3d> p = ToWorld(X_WL, s.u_L, nullptr, rng);
  for (BoundaryType type : {BoundaryType::kCircle, BoundaryType::kEllipse, BoundaryType::kRectangle,
                            BoundaryType::kQuad}) {
    const BoundaryFit full =
        FitBoundary(SurfaceType::kPlane, Eigen::Vector2d::Zero(), X_WL, type, p, 1.0);
    const BoundaryFit part =
        FitBoundary(SurfaceType::kPlane, Eigen::Vector2d::Zero(), X_WL, type, p, 0.81);
    const std::size_t lengths = type == BoundaryType::kQuad ? 4 : full.boundary.parameters().size();
    for (std::size_t i = 0; i < lengths; ++i) {
      EXPECT_NEAR(part.boundary.parameters()[i], 0.9 * full.boundary.parameters()[i], 1e-12);
    }
    if (type == BoundaryType::kQuad) {
      EXPECT_DOUBLE_EQ(part.boundary.parameters()[4], full.boundary.parameters()[4]);
    }
    EXPECT_NEAR((part.X_WL.t() - full.X_WL.t()).norm(), 0.0, 1e-12);
  }
}

TEST(FitBoundary, OutliersDoNotInflateTheBoundary) {
  std::mt19937_64 rng(9);
  const Pose X_WL = RandomPoseInBox(rng, 2.0, Eigen::Vector3d::Ones());
  RegionSample s = SampleRegion(Region::kDisk, 0.1, 0.1, nullptr, Eigen::Vector2d::Zero(), 0, rng);
  for (int i = 0; i < 5; ++i) s.u_L.push_back(Rotate(i, Eigen::Vector2d(0.35, 0.0)));
  const std::vector<Eigen::Vector3d> p = ToWorld(X_WL, s.u_L, nullptr, rng);
  for (BoundaryType type : {BoundaryType::kCircle, BoundaryType::kQuad}) {
    const BoundaryFit fit =
        FitBoundary(SurfaceType::kPlane, Eigen::Vector2d::Zero(), X_WL, type, p, 1.0);
    EXPECT_LT(fit.boundary.CircumscribedRadius(), 0.11) << ToString(type);
  }
}

TEST(FitBoundary, SphereAndCylinderAreClampedToTheirRim) {
  std::mt19937_64 rng(10);
  const Pose X_WL = RandomPoseInBox(rng, 2.0, Eigen::Vector3d::Ones());
  // Points over a disk of radius 0.3 but a sphere of radius 1/k = 0.2: the radius is clamped.
  const RegionSample s =
      SampleRegion(Region::kDisk, 0.3, 0.3, nullptr, Eigen::Vector2d::Zero(), 0, rng);
  std::vector<Eigen::Vector3d> p = ToWorld(X_WL, s.u_L, nullptr, rng);
  const double k = 1.0 / 0.2;
  const BoundaryFit sphere =
      FitBoundary(SurfaceType::kSphere, Eigen::Vector2d(k, k), X_WL, BoundaryType::kCircle, p, 1.0);
  EXPECT_LE(k * sphere.boundary.parameters()[0], 1.0);
  EXPECT_NEAR(sphere.boundary.parameters()[0], 0.2, 1e-12);
  EXPECT_NO_THROW(Patch(SurfaceType::kSphere, Eigen::Vector2d(k, k), sphere.boundary, sphere.X_WL));
  for (double kk : {k, -k, 3.0, 1.0 / 0.2999999}) {
    const BoundaryFit cyl = FitBoundary(SurfaceType::kCylinder, Eigen::Vector2d(0, kk), X_WL,
                                        BoundaryType::kRectangle, p, 1.0);
    EXPECT_LE(std::abs(kk) * cyl.boundary.parameters()[1], 1.0);
    EXPECT_NO_THROW(Patch(SurfaceType::kCylinder, Eigen::Vector2d(0, kk), cyl.boundary, cyl.X_WL));
  }
}

TEST(FitBoundary, BadInputsThrow) {
  std::mt19937_64 rng(11);
  const Pose X;
  const Eigen::Vector2d k0 = Eigen::Vector2d::Zero();
  const RegionSample s =
      SampleRegion(Region::kDisk, 0.1, 0.1, nullptr, Eigen::Vector2d::Zero(), 0, rng);
  const std::vector<Eigen::Vector3d> good = ToWorld(X, s.u_L, nullptr, rng);
  const auto expect_throw = [&](SurfaceType st, Eigen::Vector2d k, BoundaryType bt,
                                const std::vector<Eigen::Vector3d>& p, double prob,
                                const char* needle) {
    try {
      FitBoundary(st, k, X, bt, p, prob);
      ADD_FAILURE() << "expected std::invalid_argument containing '" << needle << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expect_throw(SurfaceType::kPlane, k0, BoundaryType::kCircle, {good.begin(), good.begin() + 2}, kP,
               "at least 3");
  expect_throw(SurfaceType::kPlane, k0, BoundaryType::kCircle,
               std::vector<Eigen::Vector3d>(500, Eigen::Vector3d(1, 2, 3)), kP, "one location");
  std::vector<Eigen::Vector3d> line;
  for (int i = 0; i < 50; ++i) line.emplace_back(0.01 * i, 0.02 * i, 0.0);
  expect_throw(SurfaceType::kPlane, k0, BoundaryType::kEllipse, line, kP, "one line");
  std::vector<Eigen::Vector3d> nan = good;
  nan[7].y() = std::numeric_limits<double>::quiet_NaN();
  expect_throw(SurfaceType::kPlane, k0, BoundaryType::kCircle, nan, kP, "points_W[7]");
  expect_throw(SurfaceType::kPlane, k0, BoundaryType::kCircle, good, 0.0, "coverage_probability");
  expect_throw(SurfaceType::kPlane, k0, BoundaryType::kCircle, good, 1.5, "coverage_probability");
  expect_throw(SurfaceType::kPlane, k0, BoundaryType::kCircle, good, std::nan(""),
               "coverage_probability");
  expect_throw(SurfaceType::kSphere, Eigen::Vector2d(2, 2), BoundaryType::kEllipse, good, kP,
               "cannot have");
  expect_throw(SurfaceType::kCylinder, Eigen::Vector2d(0, 2), BoundaryType::kCircle, good, kP,
               "cannot have");
  expect_throw(SurfaceType::kEllipticParaboloid, Eigen::Vector2d(1, std::nan("")),
               BoundaryType::kEllipse, good, kP, "k");
  // Three distinct locations: a fine spread for moments, but no quadrilateral.
  std::vector<Eigen::Vector3d> triangle;
  for (int i = 0; i < 30; ++i)
    triangle.push_back(i % 3 == 0   ? Eigen::Vector3d(0, 0, 0)
                       : i % 3 == 1 ? Eigen::Vector3d(0.1, 0, 0)
                                    : Eigen::Vector3d(0, 0.1, 0));
  expect_throw(SurfaceType::kPlane, k0, BoundaryType::kQuad, triangle, kP, "4 vertices");
  EXPECT_NO_THROW(FitBoundary(SurfaceType::kPlane, k0, X, BoundaryType::kCircle, triangle, kP));
}

TEST(AlignedRadiiInsideMomentEllipse, IsTheLargestAlignedEllipseInside) {
  std::mt19937_64 rng(12);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 40; ++trial) {
    Eigen::Matrix2d L;
    L << u(rng), 0.0, u(rng), u(rng);
    const Eigen::Matrix2d M = L * L.transpose() + 0.01 * Eigen::Matrix2d::Identity();
    const double c = 2.0;
    const Eigen::Vector2d d = AlignedRadiiInsideMomentEllipse(M, c);
    const Eigen::Matrix2d Q = (c * c * M).inverse();
    // Inside: every point of the aligned ellipse's rim satisfies u^T Q u <= 1.
    double worst = 0.0;
    for (int i = 0; i < 720; ++i) {
      const double t = M_PI * i / 360.0;
      const Eigen::Vector2d v(d.x() * std::cos(t), d.y() * std::sin(t));
      worst = std::max(worst, v.dot(Q * v));
    }
    EXPECT_LE(worst, 1.0 + 1e-9);
    EXPECT_GT(worst, 1.0 - 1e-4);  // and touching
    // Largest: no aligned ellipse of larger area (a brute-force scan of aspect ratios) fits.
    const double area = d.x() * d.y();
    for (int j = 1; j < 100; ++j) {
      const double aspect = std::exp(-3.0 + 6.0 * j / 100.0);
      // The largest ellipse of this aspect inside: scale s with s^2 max_t (v^T Q v) = 1.
      double m = 0.0;
      for (int i = 0; i < 360; ++i) {
        const double t = M_PI * i / 180.0;
        const Eigen::Vector2d v(aspect * std::cos(t), std::sin(t));
        m = std::max(m, v.dot(Q * v));
      }
      EXPECT_LE(aspect / m, area * (1 + 1e-3));
    }
  }
}

}  // namespace
}  // namespace foothold
