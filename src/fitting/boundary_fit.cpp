#include "foothold/fitting/boundary_fit.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "fitting/convex_hull.h"
#include "fitting/inscribed_quad.h"
#include "foothold/common/error.h"

namespace foothold {
namespace {

using internal::ConvexHull;
using internal::MaxAreaInscribedQuad;

// Mahalanobis bound of an even spread over a convex planar region: sqrt(n (n + 2)), n = 2, with
// 10% slack for the sample covariance.
constexpr double kOutlierMahalanobis = 1.1 * 2.8284271247461903;
// A spread is degenerate when its smaller variance is below this fraction of the larger.
constexpr double kDegenerateRatio = 1e-12;

struct Moments {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  Eigen::Matrix2d central = Eigen::Matrix2d::Zero();  // E[(u - mean)(u - mean)^T]
  Eigen::Matrix2d raw = Eigen::Matrix2d::Zero();      // E[u u^T]
};

Moments ComputeMoments(const std::vector<Eigen::Vector2d>& u) {
  Moments m;
  for (const Eigen::Vector2d& v : u) m.mean += v;
  m.mean /= static_cast<double>(u.size());
  for (const Eigen::Vector2d& v : u) {
    const Eigen::Vector2d c = v - m.mean;
    m.central += c * c.transpose();
  }
  m.central /= static_cast<double>(u.size());
  m.raw = m.central + m.mean * m.mean.transpose();
  return m;
}

// Eigenvalues ascending.
Eigen::Vector2d Eigenvalues(const Eigen::Matrix2d& S) {
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(S, Eigen::EigenvaluesOnly).eigenvalues();
}

void RequireSpread(const Eigen::Matrix2d& S, std::size_t count) {
  const Eigen::Vector2d lambda = Eigenvalues(S);
  if (!(lambda(1) > 0.0)) {
    ThrowInvalid("points_W", std::to_string(count) + " points",
                 "all points lie at one location in the local xy plane: no boundary fits them");
  }
  if (!(lambda(0) > kDegenerateRatio * lambda(1))) {
    ThrowInvalid("points_W", std::to_string(count) + " points",
                 "the points lie on one line in the local xy plane: no boundary fits them");
  }
}

// Drops points beyond the Kannan-Lovasz-Simonovits bound (see the header), twice, in place
// (keeping the order); `m` holds the moments of `u` and is kept up to date.
void DropOutliers(std::vector<Eigen::Vector2d>* u, Moments* m) {
  const double limit = kOutlierMahalanobis * kOutlierMahalanobis;
  for (int pass = 0; pass < 2; ++pass) {
    const Eigen::Vector2d lambda = Eigenvalues(m->central);
    if (!(lambda(0) > kDegenerateRatio * lambda(1))) return;  // reported by RequireSpread
    const Eigen::Matrix2d inverse = m->central.inverse();
    const auto inside = [&](const Eigen::Vector2d& v) {
      const Eigen::Vector2d c = v - m->mean;
      return c.dot(inverse * c) <= limit;
    };
    const std::size_t kept = static_cast<std::size_t>(std::count_if(u->begin(), u->end(), inside));
    if (kept == u->size() || kept < 3) return;
    u->erase(
        std::remove_if(u->begin(), u->end(), [&](const Eigen::Vector2d& v) { return !inside(v); }),
        u->end());
    *m = ComputeMoments(*u);
  }
}

// X_WL moved by `offset` in its xy plane and spun by `spin` (rad) about its z axis.
Pose MoveInPlane(const Pose& X_WL, const Eigen::Vector2d& offset, double spin) {
  const double c = std::cos(spin);
  const double s = std::sin(spin);
  Eigen::Matrix3d Rz;
  Rz << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return Pose::FromRotation(X_WL.R() * Rz,
                            X_WL.ToWorld(Eigen::Vector3d(offset.x(), offset.y(), 0.0)));
}

// The angle of a line direction folded into (-pi/2, pi/2].
double FoldLineAngle(double a) {
  while (a > M_PI / 2.0) a -= M_PI;
  while (a <= -M_PI / 2.0) a += M_PI;
  return a;
}

// The direction angle of the sides of the minimum-area rectangle enclosing the convex polygon
// (one side is collinear with a hull edge; O(h^2) over the edges).
double MinAreaRectangleAngle(const std::vector<Eigen::Vector2d>& hull) {
  double best_area = std::numeric_limits<double>::infinity();
  double best_angle = 0.0;
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d e = (hull[(i + 1) % hull.size()] - hull[i]).normalized();
    const Eigen::Vector2d n(-e.y(), e.x());
    double a0 = std::numeric_limits<double>::infinity();
    double a1 = -a0;
    double b0 = a0;
    double b1 = -a0;
    for (const Eigen::Vector2d& v : hull) {
      a0 = std::min(a0, e.dot(v));
      a1 = std::max(a1, e.dot(v));
      b0 = std::min(b0, n.dot(v));
      b1 = std::max(b1, n.dot(v));
    }
    const double area = (a1 - a0) * (b1 - b0);
    if (area < best_area) {
      best_area = area;
      best_angle = std::atan2(e.y(), e.x());
    }
  }
  return best_angle;
}

double ClampToRim(double d, double k_abs) {
  if (!(k_abs * d > 1.0)) return d;
  d = 1.0 / k_abs;
  while (k_abs * d > 1.0) d = std::nextafter(d, 0.0);
  return d;
}

// `m`: the moments of `u`.
BoundaryFit FitPlane(const Pose& X_WL, BoundaryType type, const std::vector<Eigen::Vector2d>& u,
                     const Moments& m, double scale) {
  switch (type) {
    case BoundaryType::kCircle: {
      const double radius = 2.0 * std::sqrt(Eigenvalues(m.central)(0)) * scale;
      return {Boundary::Circle(radius), MoveInPlane(X_WL, m.mean, 0.0)};
    }
    case BoundaryType::kEllipse: {
      Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(m.central);
      const Eigen::Vector2d major = eig.eigenvectors().col(1);
      const double spin = FoldLineAngle(std::atan2(major.y(), major.x()));
      const Eigen::Vector2d lambda = eig.eigenvalues().cwiseMax(0.0);
      return {
          Boundary::Ellipse(2.0 * std::sqrt(lambda(1)) * scale, 2.0 * std::sqrt(lambda(0)) * scale),
          MoveInPlane(X_WL, m.mean, spin)};
    }
    case BoundaryType::kRectangle: {
      const double side = MinAreaRectangleAngle(ConvexHull(u));
      const Eigen::Vector2d e(std::cos(side), std::sin(side));
      const Eigen::Vector2d n(-e.y(), e.x());
      double var_e = e.dot(m.central * e);
      double var_n = n.dot(m.central * n);
      double spin = side;
      if (var_n > var_e) {
        std::swap(var_e, var_n);
        spin += M_PI / 2.0;
      }
      spin = FoldLineAngle(spin);
      const double s3 = std::sqrt(3.0) * scale;
      return {Boundary::Rectangle(s3 * std::sqrt(var_e), s3 * std::sqrt(var_n)),
              MoveInPlane(X_WL, m.mean, spin)};
    }
    case BoundaryType::kQuad: {
      const std::vector<Eigen::Vector2d> hull = ConvexHull(u);
      RequireValue(hull.size() >= 4, "points_W", std::to_string(hull.size()) + " hull vertices",
                   "a quad boundary needs points whose convex hull has at least 4 vertices");
      const std::array<Eigen::Vector2d, 4> P = MaxAreaInscribedQuad(hull);
      // O = P0 + s (P2 - P0) = P1 + t (P3 - P1).
      Eigen::Matrix2d D;
      D.col(0) = P[2] - P[0];
      D.col(1) = P[1] - P[3];
      const Eigen::Vector2d st = D.colPivHouseholderQr().solve(P[1] - P[0]);
      const Eigen::Vector2d O = P[0] + st(0) * (P[2] - P[0]);
      double best_spin = std::numeric_limits<double>::infinity();
      double gamma = 0.0;
      std::array<double, 4> d{};
      for (int shift = 0; shift < 4; ++shift) {
        std::array<Eigen::Vector2d, 4> v;
        for (int i = 0; i < 4; ++i) v[i] = P[(i + shift) % 4];
        const Eigen::Vector2d u1 = (v[0] - O).normalized();
        const Eigen::Vector2d u4 = (v[3] - O).normalized();
        const Eigen::Vector2d x = (u1 + u4).normalized();
        const double spin = std::atan2(x.y(), x.x());
        if (std::abs(spin) < std::abs(best_spin)) {
          best_spin = spin;
          gamma = 0.5 * std::atan2(u4.x() * u1.y() - u4.y() * u1.x(), u4.dot(u1));
          for (int i = 0; i < 4; ++i) d[i] = (v[i] - O).norm() * scale;
        }
      }
      return {Boundary::Quad(d[0], d[1], d[2], d[3], gamma), MoveInPlane(X_WL, O, best_spin)};
    }
  }
  ThrowInvalid("boundary", static_cast<int>(type), "unknown boundary type");
}

}  // namespace

Eigen::Vector2d AlignedRadiiInsideMomentEllipse(const Eigen::Matrix2d& M, double c) {
  const Eigen::Matrix2d Q = (c * c * M).inverse();
  const double q11 = Q(0, 0);
  const double q22 = Q(1, 1);
  const double q12 = std::abs(Q(0, 1));
  const double e1 = q11 + q12 * std::sqrt(q11 / q22);
  const double e2 = q22 + q12 * std::sqrt(q22 / q11);
  return Eigen::Vector2d(1.0 / std::sqrt(e1), 1.0 / std::sqrt(e2));
}

BoundaryFit FitBoundary(SurfaceType surface, const Eigen::Vector2d& k, const Pose& X_WL,
                        BoundaryType boundary, std::span<const Eigen::Vector3d> points_W,
                        double coverage_probability) {
  if (!IsAllowedBoundary(surface, boundary)) {
    ThrowInvalid("boundary", std::string(ToString(boundary)),
                 "a " + std::string(ToString(surface)) + " patch cannot have this boundary");
  }
  RequireValue(k.allFinite(), "k",
               "[" + internal::ToText(k.x()) + ", " + internal::ToText(k.y()) + "]",
               "must be finite (1/m)");
  RequireValue(coverage_probability > 0.0 && coverage_probability <= 1.0, "coverage_probability",
               coverage_probability, "must satisfy 0 < p <= 1");
  RequireValue(points_W.size() >= 3, "points_W.size", points_W.size(),
               "a boundary fit needs at least 3 points");
  std::vector<Eigen::Vector2d> u;
  u.reserve(points_W.size());
  for (std::size_t i = 0; i < points_W.size(); ++i) {
    if (!points_W[i].allFinite()) {
      ThrowInvalid("points_W[" + std::to_string(i) + "]", "non-finite", "must be finite (m)");
    }
    u.push_back(X_WL.ToLocal(points_W[i]).head<2>());
  }
  // The moments are computed once and again only when outliers were dropped.
  Moments moments = ComputeMoments(u);
  RequireSpread(moments.central, u.size());
  const std::size_t before = u.size();
  DropOutliers(&u, &moments);
  if (u.size() != before) RequireSpread(moments.central, u.size());
  const double scale = std::sqrt(coverage_probability);

  switch (surface) {
    case SurfaceType::kPlane:
      return FitPlane(X_WL, boundary, u, moments, scale);
    case SurfaceType::kCircularParaboloid:
    case SurfaceType::kSphere: {
      double radius = 2.0 * std::sqrt(Eigenvalues(moments.raw)(0)) * scale;
      if (surface == SurfaceType::kSphere) radius = ClampToRim(radius, std::abs(k.x()));
      return {Boundary::Circle(radius), X_WL};
    }
    case SurfaceType::kEllipticParaboloid:
    case SurfaceType::kHyperbolicParaboloid: {
      const Eigen::Vector2d d = AlignedRadiiInsideMomentEllipse(moments.raw, 2.0) * scale;
      return {Boundary::Ellipse(d.x(), d.y()), X_WL};
    }
    case SurfaceType::kCylindricParaboloid:
    case SurfaceType::kCylinder: {
      const int axis = (surface == SurfaceType::kCylinder || k.x() == 0.0) ? 0 : 1;
      const double slide = moments.mean(axis);
      for (Eigen::Vector2d& v : u) v(axis) -= slide;
      Eigen::Vector2d d =
          AlignedRadiiInsideMomentEllipse(ComputeMoments(u).raw, std::sqrt(3.0)) * scale;
      if (surface == SurfaceType::kCylinder) d.y() = ClampToRim(d.y(), std::abs(k.y()));
      Eigen::Vector2d offset = Eigen::Vector2d::Zero();
      offset(axis) = slide;
      return {Boundary::Rectangle(d.x(), d.y()), MoveInPlane(X_WL, offset, 0.0)};
    }
  }
  ThrowInvalid("surface", static_cast<int>(surface), "unknown surface type");
}

}  // namespace foothold
