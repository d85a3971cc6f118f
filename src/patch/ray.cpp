#include "foothold/patch/ray.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "foothold/common/error.h"

namespace foothold {
namespace {

std::string VectorText(const Eigen::Vector3d& v) {
  return "[" + internal::ToText(v.x()) + ", " + internal::ToText(v.y()) + ", " +
         internal::ToText(v.z()) + "]";
}

// a t^2 + b t + c = 0: the surface's implicit form G(o + t d) = 0 (see ray.h), with the local
// origin o and unit direction d.
struct Quadratic {
  double a;
  double b;
  double c;
};

Quadratic Coefficients(const Patch& patch, const Eigen::Vector3d& o, const Eigen::Vector3d& d) {
  const Eigen::Vector2d& k = patch.k();
  switch (patch.surface()) {
    case SurfaceType::kSphere: {
      // G = k |p|^2 - 2 z  (Eq. 5 squared out: (1 - k z)^2 = 1 - k^2 |u|^2).
      const double kk = k.x();
      return {kk * d.squaredNorm(), 2.0 * (kk * o.dot(d) - d.z()),
              kk * o.squaredNorm() - 2.0 * o.z()};
    }
    case SurfaceType::kCylinder: {
      // G = k (y^2 + z^2) - 2 z  (Eq. 6 squared out).
      const double kk = k.y();
      return {kk * (d.y() * d.y() + d.z() * d.z()),
              2.0 * (kk * (o.y() * d.y() + o.z() * d.z()) - d.z()),
              kk * (o.y() * o.y() + o.z() * o.z()) - 2.0 * o.z()};
    }
    default:
      // G = kx x^2 + ky y^2 - 2 z  (Eq. 1 times 2).
      return {k.x() * d.x() * d.x() + k.y() * d.y() * d.y(),
              2.0 * (k.x() * o.x() * d.x() + k.y() * o.y() * d.y() - d.z()),
              k.x() * o.x() * o.x() + k.y() * o.y() * o.y() - 2.0 * o.z()};
  }
}

// The real roots of a t^2 + b t + c = 0 in increasing order. Returns their count, or -1 when
// the polynomial is identically zero. Uses q = -(b + sign(b) sqrt(b^2 - 4ac)) / 2, roots q/a
// and c/q, which does not cancel (and keeps the finite root accurate as a -> 0).
int SolveQuadratic(const Quadratic& p, double t[2]) {
  if (p.a == 0.0) {
    if (p.b == 0.0) return p.c == 0.0 ? -1 : 0;
    t[0] = -p.c / p.b;
    return 1;
  }
  const double disc = std::fma(p.b, p.b, -4.0 * p.a * p.c);
  if (disc < 0.0) return 0;
  const double q = -0.5 * (p.b + std::copysign(std::sqrt(disc), p.b));
  if (q == 0.0) {  // b = 0 and a c = 0 with a != 0: a double root at 0
    t[0] = t[1] = 0.0;
    return 2;
  }
  t[0] = q / p.a;
  t[1] = p.c / q;
  if (t[0] > t[1]) std::swap(t[0], t[1]);
  return 2;
}

// The smallest t >= 0 at which the line u = o + t d (d != 0) is inside the convex boundary.
std::optional<double> FirstEntry(const Boundary& boundary, const Eigen::Vector2d& o,
                                 const Eigen::Vector2d& d) {
  if (boundary.Contains(o)) return 0.0;
  const std::span<const double> par = boundary.parameters();
  if (!boundary.IsPolygon()) {
    // (x/rx)^2 + (y/ry)^2 - 1 along the line: A t^2 + B t + C, C > 0 here.
    const double rx = par[0];
    const double ry = boundary.type() == BoundaryType::kCircle ? par[0] : par[1];
    const Eigen::Vector2d os(o.x() / rx, o.y() / ry);
    const Eigen::Vector2d ds(d.x() / rx, d.y() / ry);
    double t[2];
    const int n = SolveQuadratic({ds.squaredNorm(), 2.0 * os.dot(ds), os.squaredNorm() - 1.0}, t);
    if (n < 2 || t[1] < 0.0) return std::nullopt;  // with C > 0 both roots share a sign
    return std::max(0.0, t[0]);
  }
  // Cyrus-Beck clipping against the counter-clockwise edges: inside is to the left of each.
  const std::vector<Eigen::Vector2d> v = boundary.Vertices();
  double enter = 0.0;
  double leave = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Eigen::Vector2d e = v[(i + 1) % v.size()] - v[i];
    const Eigen::Vector2d w = o - v[i];
    const double f0 = e.x() * w.y() - e.y() * w.x();  // >= 0 inside
    const double fd = e.x() * d.y() - e.y() * d.x();
    if (fd == 0.0) {
      if (f0 < 0.0) return std::nullopt;
    } else if (fd > 0.0) {
      enter = std::max(enter, -f0 / fd);
    } else {
      leave = std::min(leave, -f0 / fd);
    }
  }
  if (enter > leave) return std::nullopt;
  return enter;
}

bool OnCap(const Patch& patch, const Eigen::Vector3d& p) {
  switch (patch.surface()) {
    case SurfaceType::kSphere:
      return patch.k().x() * p.z() <= 1.0;
    case SurfaceType::kCylinder:
      return patch.k().y() * p.z() <= 1.0;
    default:
      return true;
  }
}

RayHit MakeHit(const Patch& patch, const Eigen::Vector3d& p_L, double t) {
  const Eigen::Vector2d u = p_L.head<2>();
  return {patch.pose().ToWorld(p_L), t, patch.NormalWorld(u), u};
}

}  // namespace

std::optional<RayHit> IntersectRay(const Patch& patch, const Eigen::Vector3d& origin_W,
                                   const Eigen::Vector3d& direction_W) {
  if (!origin_W.allFinite()) ThrowInvalid("origin_W", VectorText(origin_W), "must be finite (m)");
  if (!direction_W.allFinite()) {
    ThrowInvalid("direction_W", VectorText(direction_W), "must be finite");
  }
  const double length = direction_W.norm();
  RequireValue(length > 0.0, "direction_W", VectorText(direction_W), "must be nonzero");

  const Eigen::Vector3d o = patch.pose().ToLocal(origin_W);
  const Eigen::Vector3d d = patch.pose().DirectionToLocal(direction_W / length);
  double t[2];
  const int n = SolveQuadratic(Coefficients(patch, o, d), t);
  if (n < 0) {
    // The whole line lies in the surface (then d has a horizontal part: no height field
    // contains a vertical line). It hits where it enters the boundary; the cap test of a
    // cylinder ruling is the same along it.
    if (!OnCap(patch, o)) return std::nullopt;
    const std::optional<double> entry = FirstEntry(patch.boundary(), o.head<2>(), d.head<2>());
    if (!entry) return std::nullopt;
    return MakeHit(patch, o + *entry * d, *entry);
  }
  for (int i = 0; i < n; ++i) {
    if (t[i] < 0.0) continue;
    const Eigen::Vector3d p = o + t[i] * d;
    if (patch.boundary().Contains(p.head<2>()) && OnCap(patch, p)) return MakeHit(patch, p, t[i]);
  }
  return std::nullopt;
}

}  // namespace foothold
