#include "foothold/patch/distance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <string_view>

#include "foothold/common/error.h"
#include "patch/curvature_rule.h"
#include "patch/paraboloid_solver.h"

namespace foothold {
namespace {

using internal::Curved;
using internal::kCurvedBlock;
using internal::ParaboloidHeight;
using internal::Poles;
using internal::SolveBlock;
using internal::SolveCurved;
using internal::SquaredDistanceBlock;

struct Local {
  Eigen::Vector3d p;
  double distance;
  double signed_distance;
};

// Written with scalars (the same arithmetic as (q - p).norm()): vector code here reloads values
// just stored one by one, which stalls on store forwarding.
inline Local Finish(const Eigen::Vector3d& q, const Eigen::Vector3d& p, double side) {
  const double dx = q.x() - p.x();
  const double dy = q.y() - p.y();
  const double dz = q.z() - p.z();
  const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
  return {p, d, side >= 0.0 ? d : -d};
}

Local ClosestPlane(const Eigen::Vector3d& q) {
  return {Eigen::Vector3d(q.x(), q.y(), 0.0), std::abs(q.z()), q.z()};
}

// ---------------------------------------------------------------------------------------------
// Paraboloids (Eq. 1): the query in each type's curved coordinates, folded to a_i >= 0 by the
// surface's symmetry, for SolveCurved (patch/paraboloid_solver.h), and the closest point
// unfolded.

// Elliptic and hyperbolic paraboloids: both curvatures nonzero and distinct; pole = Poles(k).
Local ClosestTwoCurvatures(const std::array<double, 2>& k, const std::array<double, 2>& pole,
                           const Eigen::Vector3d& q) {
  Curved<2> c(k, pole, q.z());
  c.a[0] = std::abs(q.x());
  c.a[1] = std::abs(q.y());
  const std::array<double, 2> x = SolveCurved<2>(c);
  const Eigen::Vector3d p(std::copysign(x[0], q.x()), std::copysign(x[1], q.y()),
                          ParaboloidHeight<2>(c.k, x));
  return Finish(q, p, q.z() - ParaboloidHeight<2>(c.k, c.a));
}

// Cylindric paraboloid: one curvature zero, the other coordinate is a straight line.
Local ClosestCylindricParaboloid(const Eigen::Vector2d& k, const Eigen::Vector3d& q) {
  const int i = k.x() != 0.0 ? 0 : 1;
  Curved<1> c({k[i]}, Poles<1>({k[i]}), q.z());
  c.a[0] = std::abs(q[i]);
  const std::array<double, 1> x = SolveCurved<1>(c);
  Eigen::Vector3d p(q.x(), q.y(), ParaboloidHeight<1>(c.k, x));
  p[i] = std::copysign(x[0], q[i]);
  return Finish(q, p, q.z() - ParaboloidHeight<1>(c.k, c.a));
}

// Circular paraboloid: by rotational symmetry the closest point lies in the half-plane through
// the axis and the query (the radial coordinate is a 2D parabola problem). On the axis beyond
// the centre of curvature every direction is a minimiser; we take +x.
Local ClosestCircularParaboloid(double k, const Eigen::Vector3d& q) {
  const double r = std::sqrt(q.x() * q.x() + q.y() * q.y());
  Curved<1> c({k}, Poles<1>({k}), q.z());
  c.a[0] = r;
  const std::array<double, 1> rho = SolveCurved<1>(c);
  const Eigen::Vector2d dir =
      r > 0.0 ? Eigen::Vector2d(q.x() / r, q.y() / r) : Eigen::Vector2d(1.0, 0.0);
  const Eigen::Vector3d p(rho[0] * dir.x(), rho[0] * dir.y(), ParaboloidHeight<1>(c.k, rho));
  return Finish(q, p, q.z() - ParaboloidHeight<1>(c.k, c.a));
}

// ---------------------------------------------------------------------------------------------
// Sphere (Eq. 5) and cylinder (Eq. 6): circles of centre c = (0, 0, 1/k) and radius R = 1/|k|
// (in the yz plane for the cylinder, x free), restricted to the apex side of the rim plane
// z = 1/k. If the query is on the apex side (k qz <= 1) its radial projection onto the circle
// lies on the cap and is the closest point. Written without the large centre (stable as k -> 0):
//   |q - c|^2 - R^2 = |q|^2 - 2 qz / k, so the signed distance, positive on the normal's side
//   (towards c for k > 0), is
//   s = sign(k) (R - |q - c|) = (2 qz - k |q|^2) / (1 + |k q - zhat|),
// the unit normal there is n = (zhat - k q) / |zhat - k q| (= zhat when q = c: take the apex),
// and p = q - s n. Otherwise (k qz > 1) the radial projection is on the far half, and since
// |q - c - R m|^2 = |q - c|^2 + R^2 - 2 R (q - c).m decreases as (q - c).m grows, the minimiser
// over the cap's unit directions m (m_z sign(k) <= 0) is on its rim m_z = 0, in the direction of
// the query's horizontal offset (+x, resp. +y, when that is zero). The rim normal is -sign(k)
// times that direction, so (q - p).n = sign(k) (R - |q_u|) gives the sign there.

// The 2D circle problem in the plane (w, z): w is |u| (sphere) or y (cylinder). Returns the
// closest w and z and the signed distance.
struct CircleResult {
  double w;
  double z;
  double distance;
  double signed_distance;
};

CircleResult ClosestOnCircleCap(double k, double w, double z) {
  if (k * z <= 1.0) {
    const double mw = -k * w;
    const double mz = 1.0 - k * z;
    const double mn = std::sqrt(mw * mw + mz * mz);
    const double s = (2.0 * z - k * (w * w + z * z)) / (1.0 + mn);
    const double nw = mn > 0.0 ? mw / mn : 0.0;
    const double nz = mn > 0.0 ? mz / mn : 1.0;
    return {w - s * nw, z - s * nz, std::abs(s), s};
  }
  const double radius = 1.0 / std::abs(k);
  const double rim_w = w >= 0.0 ? radius : -radius;
  const double d = std::sqrt((w - rim_w) * (w - rim_w) + (z - 1.0 / k) * (z - 1.0 / k));
  const double side = k > 0.0 ? radius - std::abs(w) : std::abs(w) - radius;
  return {rim_w, 1.0 / k, d, side >= 0.0 ? d : -d};
}

Local ClosestSphere(double k, const Eigen::Vector3d& q) {
  const double r = std::sqrt(q.x() * q.x() + q.y() * q.y());
  const CircleResult c = ClosestOnCircleCap(k, r, q.z());
  // The radial projection keeps the direction of q_u; at the centre's axis (r = 0) the apex or
  // (beyond the rim plane) the +x rim point.
  const Eigen::Vector2d dir =
      r > 0.0 ? Eigen::Vector2d(q.x() / r, q.y() / r) : Eigen::Vector2d(1.0, 0.0);
  return {Eigen::Vector3d(c.w * dir.x(), c.w * dir.y(), c.z), c.distance, c.signed_distance};
}

Local ClosestCylinder(double k, const Eigen::Vector3d& q) {
  const CircleResult c = ClosestOnCircleCap(k, q.y(), q.z());
  return {Eigen::Vector3d(q.x(), c.w, c.z), c.distance, c.signed_distance};
}

// ---------------------------------------------------------------------------------------------

// Calls f(kernel) with the closest-point kernel (k, q_L) -> Local of the surface type, so that
// a loop inside f is compiled once per type with the kernel inlined. `k` must be the k that
// the kernel is called with (what depends on it alone is computed here, once).
template <typename F>
decltype(auto) WithKernel(SurfaceType surface, const Eigen::Vector2d& k, F&& f) {
  switch (surface) {
    case SurfaceType::kPlane:
      return f([](const Eigen::Vector2d&, const Eigen::Vector3d& q) { return ClosestPlane(q); });
    case SurfaceType::kEllipticParaboloid:
    case SurfaceType::kHyperbolicParaboloid: {
      const std::array<double, 2> k2 = {k.x(), k.y()};
      const std::array<double, 2> pole = Poles<2>(k2);
      return f([k2, pole](const Eigen::Vector2d&, const Eigen::Vector3d& q) {
        return ClosestTwoCurvatures(k2, pole, q);
      });
    }
    case SurfaceType::kCylindricParaboloid:
      return f([](const Eigen::Vector2d& k, const Eigen::Vector3d& q) {
        return ClosestCylindricParaboloid(k, q);
      });
    case SurfaceType::kCircularParaboloid:
      return f([](const Eigen::Vector2d& k, const Eigen::Vector3d& q) {
        return ClosestCircularParaboloid(k.x(), q);
      });
    case SurfaceType::kSphere:
      return f([](const Eigen::Vector2d& k, const Eigen::Vector3d& q) {
        return ClosestSphere(k.x(), q);
      });
    case SurfaceType::kCylinder:
      break;
  }
  return f(
      [](const Eigen::Vector2d& k, const Eigen::Vector3d& q) { return ClosestCylinder(k.y(), q); });
}

Local Closest(SurfaceType surface, const Eigen::Vector2d& k, const Eigen::Vector3d& q_L) {
  return WithKernel(surface, k, [&](auto kernel) { return kernel(k, q_L); });
}

std::string VectorText(const Eigen::Vector3d& v) {
  return "[" + internal::ToText(v.x()) + ", " + internal::ToText(v.y()) + ", " +
         internal::ToText(v.z()) + "]";
}

inline void RequireFinitePoint(const Eigen::Vector3d& q, std::string_view field) {
  if (!q.allFinite()) ThrowInvalid(field, VectorText(q), "must be finite (m)");
}

ClosestPoint ToPublic(const Local& l) { return {l.p, l.distance, l.signed_distance}; }

// q_W[i] in the patch frame L; throws on a non-finite point.
struct ToLocalFrame {
  explicit ToLocalFrame(const Patch& patch)
      : R_LW(patch.pose().R().transpose()), t_WL(patch.pose().t()) {}
  template <typename Point>
  Eigen::Vector3d operator()(std::span<const Point> q_W, std::size_t i) const {
    const Eigen::Vector3d p_W = q_W[i].template cast<double>();
    if (!p_W.allFinite()) {
      ThrowInvalid("q_W[" + std::to_string(i) + "]", VectorText(p_W),
                   "must be finite (m); remove invalid returns first");
    }
    return R_LW * (p_W - t_WL);
  }
  Eigen::Matrix3d R_LW;
  Eigen::Vector3d t_WL;
};

// The sum of the squared distances of q_W to a paraboloid of N curved coordinates, by blocks of
// SquaredDistanceBlock: `coordinates(q_L, a)` writes a query's curved coordinates (>= 0), and
// `exact(q_L)` is the distance (SolveCurved) where the block does not certify its result.
template <int N, typename Point, typename Coordinates, typename Exact>
double SumSquaredCurved(const Patch& patch, std::span<const Point> q_W,
                        const std::array<double, N>& k, Coordinates coordinates, Exact exact) {
  const ToLocalFrame to_local(patch);
  SquaredDistanceBlock<N> block;
  block.k = k;
  std::array<Eigen::Vector3d, kCurvedBlock> q_L;
  double sum = 0.0;
  for (std::size_t start = 0; start < q_W.size(); start += kCurvedBlock) {
    const std::size_t m = std::min<std::size_t>(kCurvedBlock, q_W.size() - start);
    for (std::size_t j = 0; j < kCurvedBlock; ++j) {
      // Padding is the origin: g(0) = 0, never certified, never read.
      q_L[j] = j < m ? to_local(q_W, start + j) : Eigen::Vector3d::Zero();
      double a[N];
      coordinates(q_L[j], a);
      for (int i = 0; i < N; ++i) block.a[i][j] = a[i];
      block.qz[j] = q_L[j].z();
    }
    SolveBlock<N>(&block);
    for (std::size_t j = 0; j < m; ++j) {
      if (block.ok[j] != 0) {
        sum += block.squared[j];
      } else {
        const double d = exact(q_L[j]);
        sum += d * d;
      }
    }
  }
  return sum;
}

template <typename Point>
double SumSquared(const Patch& patch, std::span<const Point> q_W) {
  const Eigen::Vector2d k = patch.k();
  switch (patch.surface()) {
    case SurfaceType::kEllipticParaboloid:
    case SurfaceType::kHyperbolicParaboloid: {
      const std::array<double, 2> k2 = {k.x(), k.y()};
      const std::array<double, 2> pole = Poles<2>(k2);
      return SumSquaredCurved<2>(
          patch, q_W, k2,
          [](const Eigen::Vector3d& q, double(&a)[2]) {
            a[0] = std::abs(q.x());
            a[1] = std::abs(q.y());
          },
          [&](const Eigen::Vector3d& q) { return ClosestTwoCurvatures(k2, pole, q).distance; });
    }
    case SurfaceType::kCylindricParaboloid: {
      const int i = k.x() != 0.0 ? 0 : 1;
      return SumSquaredCurved<1>(
          patch, q_W, {k[i]},
          [i](const Eigen::Vector3d& q, double(&a)[1]) { a[0] = std::abs(q[i]); },
          [&](const Eigen::Vector3d& q) { return ClosestCylindricParaboloid(k, q).distance; });
    }
    case SurfaceType::kCircularParaboloid:
      return SumSquaredCurved<1>(
          patch, q_W, {k.x()},
          [](const Eigen::Vector3d& q, double(&a)[1]) {
            a[0] = std::sqrt(q.x() * q.x() + q.y() * q.y());
          },
          [&](const Eigen::Vector3d& q) { return ClosestCircularParaboloid(k.x(), q).distance; });
    case SurfaceType::kPlane:
    case SurfaceType::kSphere:
    case SurfaceType::kCylinder:
      break;
  }
  const ToLocalFrame to_local(patch);
  double sum = 0.0;
  WithKernel(patch.surface(), k, [&](auto kernel) {
    for (std::size_t i = 0; i < q_W.size(); ++i) {
      const double d = kernel(k, to_local(q_W, i)).distance;
      sum += d * d;
    }
  });
  return sum;
}

template <typename Point>
double Rms(const Patch& patch, std::span<const Point> q_W) {
  RequireValue(!q_W.empty(), "q_W.size", 0, "the RMS distance needs at least one point");
  return std::sqrt(SumSquared(patch, q_W) / static_cast<double>(q_W.size()));
}

template <typename Point>
void Signed(const Patch& patch, std::span<const Point> q_W, std::span<double> out) {
  RequireValue(out.size() == q_W.size(), "signed_distance_m.size", out.size(),
               "must equal q_W.size() = " + std::to_string(q_W.size()));
  const ToLocalFrame to_local(patch);
  const Eigen::Vector2d k = patch.k();
  WithKernel(patch.surface(), k, [&](auto kernel) {
    for (std::size_t i = 0; i < q_W.size(); ++i)
      out[i] = kernel(k, to_local(q_W, i)).signed_distance;
  });
}

}  // namespace

ClosestPoint ClosestPointOnSurface(SurfaceType surface, const Eigen::Vector2d& k,
                                   const Eigen::Vector3d& q_L) {
  internal::RequireCurvatures(surface, k);
  RequireFinitePoint(q_L, "q_L");
  return ToPublic(Closest(surface, k, q_L));
}

ClosestPoint ClosestPointOnSurface(const Patch& patch, const Eigen::Vector3d& q_W) {
  RequireFinitePoint(q_W, "q_W");
  return ToPublic(Closest(patch.surface(), patch.k(), patch.pose().ToLocal(q_W)));
}

double DistanceToSurface(SurfaceType surface, const Eigen::Vector2d& k,
                         const Eigen::Vector3d& q_L) {
  return ClosestPointOnSurface(surface, k, q_L).distance_m;
}

double DistanceToSurface(const Patch& patch, const Eigen::Vector3d& q_W) {
  return ClosestPointOnSurface(patch, q_W).distance_m;
}

double SignedDistanceToSurface(const Patch& patch, const Eigen::Vector3d& q_W) {
  return ClosestPointOnSurface(patch, q_W).signed_distance_m;
}

double RmsDistance(const Patch& patch, std::span<const Eigen::Vector3d> q_W) {
  return Rms(patch, q_W);
}

double RmsDistance(const Patch& patch, std::span<const Eigen::Vector3f> q_W) {
  return Rms(patch, q_W);
}

void SignedDistances(const Patch& patch, std::span<const Eigen::Vector3d> q_W,
                     std::span<double> signed_distance_m) {
  Signed(patch, q_W, signed_distance_m);
}

void SignedDistances(const Patch& patch, std::span<const Eigen::Vector3f> q_W,
                     std::span<double> signed_distance_m) {
  Signed(patch, q_W, signed_distance_m);
}

}  // namespace foothold
