// Exact enumeration of the highest surface points under a flat sole.
//
// Every surface is zl(u) = g(Q(u)) with the quadratic form Q(u) = kx x^2 + ky y^2 of its apex
// curvatures k = (kx, ky) and a strictly increasing g:
//   paraboloids and plane (Eq. 1):  g(q) = q / 2;
//   sphere (Eq. 5), k = (k, k):     g(q) = (1 - sqrt(1 - k q)) / k, since k q = k^2 |u|^2;
//   cylinder (Eq. 6), k = (0, k):   the same g, since k q = k^2 y^2;
// and g'(q) = 1 / (2 sqrt(1 - k q)) > 0 on the domain. So zl and Q have the same maximisers.
//
// Claim: over a convex polygon P the maximum of f = s Q (s = +1 for the max, -1 for the min)
// is attained at one of these candidates: the vertices; on each edge V + t e (0 < t < 1) with
// s Q(e) < 0 the stationary point t* = -B(V, e) / Q(e), B the bilinear form of Q; if s k has
// both entries < 0, the origin when it lies in P; if exactly one entry of s k is 0 and the
// other < 0, the two ends of the ridge (the zero-curvature axis through the origin) clipped to
// P. Proof: let u* maximise f on P. At a vertex it is listed. In an edge's relative interior,
// f restricted to the edge is a quadratic in t with an interior maximum: if s Q(e) < 0 that is
// the unique stationary point t*; if s Q(e) = 0, f is affine along the edge and so constant
// (an interior maximum of an affine function), equal to its value at the vertices; if
// s Q(e) > 0, f is convex along the edge and an end is at least as high. In P's interior,
// grad f(u*) = 2 s (kx x, ky y) = 0 and the Hessian 2 s diag(kx, ky) must be negative
// semidefinite: with both s k < 0, u* is the origin; with one zero, u* is on the ridge, where
// f = 0 = sup f, as at the ridge's clipped ends; with s k = 0, f = 0 everywhere, as at the
// vertices. So the candidates' best value is the maximum.
//
// Contact set (tolerance tol): let M = max zl over P. The whole sole is in contact when the
// minimum of zl over P (the same enumeration with s = -1) is >= M - tol. Otherwise an edge is a
// line contact when its minimum (ends, and t* when Q(e) > 0) is >= M - tol; the ridge clipped
// to P is a line contact (on it zl = 0 = M); any other candidate with zl >= M - tol is an
// isolated contact point, unless the straight path from it to a reported point or line stays
// within the tolerance (then it belongs to that contact: near a ridge, the set of points within
// tol is a thin strip about it, and a corner in the strip is not a separate contact). No local
// maximum of zl on P is missed: each is a candidate by the same argument as above.
//
// The paper's cases (Sec. IV-C, offset o = 0) fall out of this: a plane is a whole-sole contact;
// a convex elliptic or circular paraboloid or sphere touches at the apex (the origin candidate);
// a concave one at its highest corners (2, or 4 when aligned; an aligned concave cylindric
// surface touches along two opposite edges, which the paper counts as 4 corners); a convex
// cylindric paraboloid or cylinder along its ridge, the x axis clipped by the rotated sole. For
// that ridge the paper writes the ends as +-[dyf / tan(phi), dyf, 0] or +-[dxf, dxf tan(phi), 0]:
// these are sole-frame coordinates with the sign of y flipped (in the sole frame the ends are
// +-(hy / tan phi, -hy) or +-(hx, -hx tan phi)); in L they are +-(a, 0, 0) with
// a = min(hx / |cos phi|, hy / |sin phi|). With an offset the ridge is clipped in general
// (Cyrus-Beck, below), or misses the sole, whose contact is then on its edge nearest the ridge.
// The hyperbolic paraboloid, which the paper solves by SQP (Eqs. 7-9), needs nothing else: its
// maximum is at a vertex or an edge's stationary point (a line when an edge lies on an
// asymptote through the apex).
#include "contact/internal/polygon_sole_contact.h"
#include "contact/internal/surface_height.h"
#include "foothold/common/error.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace foothold::internal {
namespace {

// Points closer than this are one contact point, and a point this close to a contact line is
// on it (m).
constexpr double kSamePoint_m = 1e-9;

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

struct Form {
  double kx;
  double ky;
  double Q(const Eigen::Vector2d& u) const { return kx * u.x() * u.x() + ky * u.y() * u.y(); }
  double B(const Eigen::Vector2d& a, const Eigen::Vector2d& b) const {
    return kx * a.x() * b.x() + ky * a.y() * b.y();
  }
};

// The stationary parameter t* in (0, 1) of Q along the edge a + t e, or NaN when Q is not
// strictly concave (sign = +1) / convex (sign = -1) along it or t* is not inside.
double EdgeStationary(const Form& q, double sign, const Eigen::Vector2d& a,
                      const Eigen::Vector2d& e) {
  const double qe = q.Q(e);
  if (!(sign * qe < 0.0)) return std::numeric_limits<double>::quiet_NaN();
  const double t = -q.B(a, e) / qe;
  return (t > 0.0 && t < 1.0) ? t : std::numeric_limits<double>::quiet_NaN();
}

bool ContainsOrigin(std::span<const Eigen::Vector2d> p) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d e = p[(i + 1) % n] - p[i];
    if (Cross(e, -p[i]) < -1e-15 * e.norm()) return false;
  }
  return true;
}

// The line {t d} clipped to the convex counter-clockwise polygon p: [t0, t1], or false if it
// misses.
bool ClipLine(std::span<const Eigen::Vector2d> p, const Eigen::Vector2d& d, double* t0,
              double* t1) {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d e = p[(i + 1) % n] - p[i];
    const Eigen::Vector2d normal(e.y(), -e.x());  // outward for counter-clockwise
    const double nd = normal.dot(d);
    const double nv = normal.dot(p[i]);  // inside: t * nd <= nv
    if (nd == 0.0) {
      if (nv < 0.0) return false;
    } else if (nd > 0.0) {
      hi = std::min(hi, nv / nd);
    } else {
      lo = std::max(lo, nv / nd);
    }
  }
  if (lo > hi) return false;
  *t0 = lo;
  *t1 = hi;
  return true;
}

// A fixed-capacity list, so that the enumeration allocates nothing.
template <typename T, std::size_t N>
class SmallList {
 public:
  void push_back(const T& v) { data_[size_++] = v; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  T* begin() { return data_.data(); }
  T* end() { return data_.data() + size_; }
  const T* begin() const { return data_.data(); }
  const T* end() const { return data_.data() + size_; }

 private:
  std::array<T, N> data_{};
  std::size_t size_ = 0;
};

constexpr std::size_t kMaxVertices = 8;

struct Candidates {
  // Vertices, edge stationary points, the origin, and room for a one-point ridge.
  SmallList<Eigen::Vector2d, 2 * kMaxVertices + 2> points;
  bool has_ridge = false;
  Eigen::Vector2d ridge_a = Eigen::Vector2d::Zero();
  Eigen::Vector2d ridge_b = Eigen::Vector2d::Zero();
};

// The candidates for the maximum of sign * Q over p (see the claim above).
Candidates Enumerate(const Form& q, double sign, std::span<const Eigen::Vector2d> p) {
  Candidates c;
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    c.points.push_back(p[i]);
    const Eigen::Vector2d e = p[(i + 1) % n] - p[i];
    const double t = EdgeStationary(q, sign, p[i], e);
    if (!std::isnan(t)) c.points.push_back(p[i] + t * e);
  }
  const double ax = sign * q.kx;
  const double ay = sign * q.ky;
  if (ax < 0.0 && ay < 0.0) {
    if (ContainsOrigin(p)) c.points.push_back(Eigen::Vector2d::Zero());
  } else if ((ax == 0.0 && ay < 0.0) || (ax < 0.0 && ay == 0.0)) {
    const Eigen::Vector2d d = ax == 0.0 ? Eigen::Vector2d::UnitX() : Eigen::Vector2d::UnitY();
    double t0 = 0.0;
    double t1 = 0.0;
    if (ClipLine(p, d, &t0, &t1)) {
      c.has_ridge = true;
      c.ridge_a = t0 * d;
      c.ridge_b = t1 * d;
    }
  }
  return c;
}

Eigen::Vector2d ClosestOnSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                                 const Eigen::Vector2d& b) {
  const Eigen::Vector2d e = b - a;
  const double len2 = e.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(e) / len2, 0.0, 1.0) : 0.0;
  return a + t * e;
}

}  // namespace

ContactSet PolygonSoleContact(const Patch& patch, std::span<const Eigen::Vector2d> footprint_L,
                              double tolerance_m) {
  const std::size_t n = footprint_L.size();
  RequireValue(n >= 3 && n <= kMaxVertices, "footprint vertices", n, "must be 3 to 8");
  const Form q{patch.k().x(), patch.k().y()};
  auto height = [&](const Eigen::Vector2d& u) { return RimSafeHeight(patch, u); };
  auto point = [&](const Eigen::Vector2d& u) { return RimSafePoint(patch, u); };

  const Candidates hi = Enumerate(q, +1.0, footprint_L);
  SmallList<std::pair<double, Eigen::Vector2d>, 2 * kMaxVertices + 2> singles;
  double top = -std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& u : hi.points) {
    singles.push_back({height(u), u});
    top = std::max(top, singles.end()[-1].first);
  }
  if (hi.has_ridge) top = std::max(top, 0.0);  // zl = 0 on the ridge: its maximum

  ContactSet out;
  out.delta_m = top;
  const double floor = top - tolerance_m;

  const Candidates lo = Enumerate(q, -1.0, footprint_L);
  double bottom = lo.has_ridge ? 0.0 : std::numeric_limits<double>::infinity();
  for (const Eigen::Vector2d& u : lo.points) bottom = std::min(bottom, height(u));
  if (bottom >= floor) {
    out.type = ContactType::kSurface;
    out.surface_L.reserve(n);
    for (const Eigen::Vector2d& v : footprint_L) out.surface_L.push_back(point(v));
    return out;
  }

  // The lowest zl on the segment [a, b] (ends, and the interior minimum when convex there).
  auto segment_min = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    double low = std::min(height(a), height(b));
    const double t = EdgeStationary(q, -1.0, a, b - a);
    if (!std::isnan(t)) low = std::min(low, height(a + t * (b - a)));
    return low;
  };
  // Line contacts: whole edges within the tolerance, then the ridge.
  SmallList<std::pair<Eigen::Vector2d, Eigen::Vector2d>, kMaxVertices + 1> lines;
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector2d& a = footprint_L[i];
    const Eigen::Vector2d& b = footprint_L[(i + 1) % n];
    if (segment_min(a, b) >= floor) lines.push_back({a, b});
  }
  // Whether the straight path from a to b stays in the contact set (zl >= floor on it): then b
  // adds nothing to a contact that already holds a.
  auto connected = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a - b).norm() <= kSamePoint_m || segment_min(a, b) >= floor;
  };
  auto on_line = [&](const Eigen::Vector2d& u) {
    for (const auto& [a, b] : lines) {
      if (connected(u, ClosestOnSegment(u, a, b))) return true;
    }
    return false;
  };
  if (hi.has_ridge) {
    if ((hi.ridge_b - hi.ridge_a).norm() <= kSamePoint_m) {
      singles.push_back({0.0, hi.ridge_a});  // the ridge only touches the footprint
    } else {
      const bool covered = std::any_of(lines.begin(), lines.end(), [&](const auto& line) {
        return (hi.ridge_a - ClosestOnSegment(hi.ridge_a, line.first, line.second)).norm() <=
                   kSamePoint_m &&
               (hi.ridge_b - ClosestOnSegment(hi.ridge_b, line.first, line.second)).norm() <=
                   kSamePoint_m;
      });
      if (!covered) lines.push_back({hi.ridge_a, hi.ridge_b});
    }
  }
  // Isolated points, highest first; a candidate joined to a reported point or line within the
  // contact set is part of that contact.
  std::sort(singles.begin(), singles.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  SmallList<Eigen::Vector2d, 2 * kMaxVertices + 2> points;
  // Not a structured binding: clang 14 (the fuzz build) cannot capture one in the lambda below.
  for (const auto& single : singles) {
    const Eigen::Vector2d& u = single.second;
    if (single.first < floor) break;
    if (on_line(u)) continue;
    const bool seen = std::any_of(points.begin(), points.end(),
                                  [&](const Eigen::Vector2d& p) { return connected(p, u); });
    if (!seen) points.push_back(u);
  }
  out.lines_L.reserve(lines.size());
  for (const auto& [a, b] : lines) out.lines_L.push_back({{point(a), point(b)}});
  out.points_L.reserve(points.size());
  for (const Eigen::Vector2d& u : points) out.points_L.push_back(point(u));
  out.type = out.lines_L.empty() ? ContactType::kPoints : ContactType::kLine;
  return out;
}

}  // namespace foothold::internal
