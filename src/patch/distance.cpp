#include "foothold/patch/distance.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

#include "common/lanes.h"
#include "foothold/common/error.h"
#include "patch/curvature_rule.h"

namespace foothold {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

struct Local {
  Eigen::Vector3d p;
  double distance;
  double signed_distance;
};

// ---------------------------------------------------------------------------------------------
// Paraboloids (Eq. 1).
//
// Write the surface as z = (1/2) sum_i k_i x_i^2 over N <= 2 curved coordinates x_i (a
// straight coordinate of u, as in a cylindric paraboloid, keeps the query's value). A stationary
// point p of |p - q|^2 on F(p) = (1/2) sum_i k_i x_i^2 - z = 0 has p - q = -lambda grad F(p)
// = -lambda (k_1 x_1, .., k_N x_N, -1), i.e. p = (I + lambda K)^-1 (q + lambda zhat):
//   x_i = a_i / (1 + lambda k_i),   z = qz + lambda,                                       (A)
// with a_i the query's coordinates, and F(p) = 0 becomes
//   g(lambda) = qz + lambda - (1/2) sum_i k_i a_i^2 / (1 + lambda k_i)^2 = 0.              (B)
// Clearing the denominators of (B) gives a quintic for N = 2 (a cubic for N = 1): -2 (1 +
// lambda kx)^2 (1 + lambda ky)^2 g(lambda) is the quintic of the original implementation's notes
// (its coefficients check out symbolically). It is not formed. Instead: this is a quadratic
// objective under one quadratic equality constraint that takes both signs, so by Moré's
// characterisation (J. J. Moré, "Generalizations of the trust region problem", Optimization
// Methods and Software 2, 1993) p is a GLOBAL minimiser iff (A) and (B)
// hold with I + lambda K positive semidefinite: 1 + lambda k_i >= 0 for all i. Where all
// 1 + lambda k_i > 0,
//   g'(lambda) = 1 + sum_i k_i^2 a_i^2 / (1 + lambda k_i)^3 > 0,                           (C)
// so g has at most one root there, and g -> -inf at a lower pole -1/k_i (k_i > 0, a_i != 0),
// +inf at an upper pole (k_i < 0, a_i != 0), and +-inf as lambda -> +-inf. The minimiser is
// that root, unless the bounding pole has a_i = 0 (the query is on a symmetry plane) and g does
// not change sign before it: then lambda = -1/k_i, x_i is free in (A) and follows from F = 0.
// That is the query beyond the osculating centre, whose closest point leaves the symmetry plane
// (two mirror minimisers; we return x_i > 0).
// Bracket: lambda = z - qz and |p - q| = |lambda| sqrt(1 + sum k_i^2 x_i^2) >= |lambda|, and
// the minimum is at most the vertical distance |q - (a, zl(a))| = |g(0)|. So the root lies in
// [-|g(0)|, 0) when g(0) > 0 (query above the surface) and in (0, |g(0)|] otherwise.
// We solve (B) on that bracket (cut at the poles) by Halley's method (Newton's where Halley's
// correction is large) safeguarded by bisection, which converges from any start because g is
// monotone on the bracket.

template <int N>
struct Curved {
  // `pole_in` = Poles(k_in), computed once per surface; the caller sets `a`.
  Curved(const std::array<double, N>& k_in, const std::array<double, N>& pole_in, double qz_in)
      : k(k_in), qz(qz_in), pole(pole_in) {}
  std::array<double, N> k;     // curvatures (1/m), nonzero
  std::array<double, N> a;     // the query's coordinates, >= 0 (m)
  double qz;                   // the query's height (m)
  std::array<double, N> pole;  // -1/k_i, where 1 + lambda k_i = 0
};

template <int N>
inline std::array<double, N> Poles(const std::array<double, N>& k) {
  std::array<double, N> pole;
  for (int i = 0; i < N; ++i) pole[i] = -1.0 / k[i];
  return pole;
}

// g and its first three derivatives at lambda, from (B) and (C) with s_i = 1 + lambda k_i:
//   g'' = -3 sum_i k_i^3 a_i^2 / s_i^4,   g''' = 12 sum_i k_i^4 a_i^2 / s_i^5,
// skipping term `skip` (-1: none), and the distance in lambda to the nearest pole.
struct GValues {
  double g;
  double dg;
  double d2g;
  double d3g;
  double pole_distance;
};

// `inv_s[i]` = 1 / s_i.
template <int N>
inline GValues EvaluateGFrom(const Curved<N>& c, double lambda, int skip,
                             const std::array<double, N>& inv_s) {
  double sum = 0.0;
  double dsum = 0.0;
  double d2sum = 0.0;
  double d3sum = 0.0;
  double pole_distance = std::numeric_limits<double>::infinity();
  for (int i = 0; i < N; ++i) {
    if (i == skip) continue;
    const double inv = inv_s[i];
    const double x = c.a[i] * inv;
    const double kx = c.k[i] * x;
    const double t = kx * kx * inv;      // k^2 a^2 / s^3
    const double t2 = t * c.k[i] * inv;  // k^3 a^2 / s^4
    sum += kx * x;                       // k a^2 / s^2
    dsum += t;
    d2sum += t2;
    d3sum += t2 * c.k[i] * inv;  // k^4 a^2 / s^5
    pole_distance = std::min(pole_distance, std::abs(lambda - c.pole[i]));
  }
  return {c.qz + lambda - 0.5 * sum, 1.0 + dsum, -3.0 * d2sum, 12.0 * d3sum, pole_distance};
}

template <int N>
inline GValues EvaluateG(const Curved<N>& c, double lambda, int skip) {
  std::array<double, N> inv_s;
  for (int i = 0; i < N; ++i) inv_s[i] = i == skip ? 0.0 : 1.0 / (1.0 + lambda * c.k[i]);
  return EvaluateGFrom<N>(c, lambda, skip, inv_s);
}

// At lambda = 0 every s_i is exactly 1: the same values as EvaluateG, without the divisions.
template <int N>
inline GValues EvaluateGAtZero(const Curved<N>& c) {
  std::array<double, N> ones;
  ones.fill(1.0);
  return EvaluateGFrom<N>(c, 0.0, -1, ones);
}

// One root-finding step from the values v at lambda: lambda - delta is the next iterate. With
// r = g g'' / (2 g'^2), Halley's step is the Newton step g / g' divided by 1 - r; it is taken
// while |r| <= 1/2 (then it is 2/3 to 2 Newton steps), else the Newton step.
// Written once for a double (M = bool) and for internal::Lanes (M = internal::Mask, per lane,
// without a branch: SolveBlock).
template <typename T, typename M>
inline T HalleyOrNewton(T g, T dg, T d2g, M* halley) {
  // |r| <= 1/2 and the step 2 g g' / (2 g'^2 - g g''), written without dividing by g'.
  const T dg2 = dg * dg;
  const auto finite = dg2 <= std::numeric_limits<double>::max();
  const auto small = internal::Abs(g * d2g) <= dg2;
  *halley = finite & small;
  return (*halley ? 2.0 * g * dg : g) / (*halley ? 2.0 * dg2 - g * d2g : dg);
}

struct RootStep {
  double delta;
  bool halley;
};

inline RootStep StepFrom(const GValues& v) {
  RootStep step;
  step.delta = HalleyOrNewton(v.g, v.dg, v.d2g, &step.halley);
  return step;
}

// The leading error term of a step of length d (StepConverged below), times g'^2.
template <typename T, typename M>
inline T StepError(T dg, T d2g, T d3g, T d, M halley) {
  using internal::Abs;
  return halley ? (Abs(d3g) * dg / 6.0 + 0.25 * d2g * d2g) * d * d * d
                : 0.5 * Abs(d2g) * dg * d * d;
}

// Whether `next` = lambda - step.delta is the root to rounding. While the step is small against
// the distance to the nearest pole (where the derivatives change fast), the error after a Newton
// step is about |c2| step^2 and after a Halley step |c3 - c2^2| |step|^3 <= (|c3| + c2^2)
// |step|^3, with c_j = g^(j) / (j! g'): true when that is at most eps |next|, without another
// evaluation. (Both sides are multiplied by g'^2 > 0.)
inline bool StepConverged(const GValues& v, const RootStep& step, double next) {
  const double d = std::abs(step.delta);
  if (!(d <= 1e-3 * v.pole_distance)) return false;
  return StepError(v.dg, v.d2g, v.d3g, d, step.halley) <= kEps * std::abs(next) * (v.dg * v.dg);
}

template <int N>
inline double Height(const std::array<double, N>& k, const std::array<double, N>& x) {
  double z = 0.0;
  for (int i = 0; i < N; ++i) z += 0.5 * k[i] * x[i] * x[i];
  return z;
}

template <int N>
inline double SquaredDistance(const Curved<N>& c, const std::array<double, N>& x) {
  double d2 = 0.0;
  for (int i = 0; i < N; ++i) d2 += (x[i] - c.a[i]) * (x[i] - c.a[i]);
  const double dz = Height<N>(c.k, x) - c.qz;
  return d2 + dz * dz;
}

// x_i from F = 0 at multiplier lambda, the other coordinates fixed: k_i x_i^2 / 2 = qz + lambda
// - (other terms). Well conditioned exactly where (A) is not (1 + lambda k_i near 0).
template <int N>
inline double FromConstraint(const Curved<N>& c, const std::array<double, N>& x, double lambda,
                             int i) {
  double rest = c.qz + lambda;
  for (int j = 0; j < N; ++j) {
    if (j != i) rest -= 0.5 * c.k[j] * x[j] * x[j];
  }
  return std::sqrt(std::max(0.0, 2.0 * rest / c.k[i]));
}

// Half the gradient of D(x) = |x - a|^2 + (zl(x) - qz)^2 in the curved coordinates: zero at a
// stationary point (q - p along the normal). Its Hessian (halved) is
//   H = I + (K x)(K x)^T + (zl - qz) K.
template <int N>
inline std::array<double, N> HalfGradient(const Curved<N>& c, const std::array<double, N>& x) {
  const double e = Height<N>(c.k, x) - c.qz;
  std::array<double, N> g;
  for (int i = 0; i < N; ++i) g[i] = (x[i] - c.a[i]) + e * c.k[i] * x[i];
  return g;
}

template <int N>
inline double Norm(const std::array<double, N>& v) {
  double s = 0.0;
  for (int i = 0; i < N; ++i) s += v[i] * v[i];
  return std::sqrt(s);
}

// Near a pole of (A), 1 + lambda k_i is small and x_i = a_i / (1 + lambda k_i) loses digits to
// the rounding of lambda. F = 0 gives x_i well conditioned there; of the two candidates keep the
// closer to the query (both are surface points: the closer is the better minimiser; the farther
// may be a saddle, such as the in-plane point for a query just off a symmetry plane beyond its
// osculating centre), or the more stationary when their distances tie to rounding. Then Newton
// steps on the stationarity condition in x fix what rounding is left in the well-conditioned
// directions (kx ~ ky puts both poles together and makes only the in-between direction flat);
// a step is kept only if it makes the gradient smaller without moving away from q.
template <int N>
void Refine(const Curved<N>& c, double lambda, int worst, std::array<double, N>* x) {
  std::array<double, N> alt = *x;
  alt[worst] = FromConstraint<N>(c, *x, lambda, worst);
  double d2 = SquaredDistance<N>(c, *x);
  const double d2_alt = SquaredDistance<N>(c, alt);
  double residual = Norm<N>(HalfGradient<N>(c, *x));
  const double residual_alt = Norm<N>(HalfGradient<N>(c, alt));
  const double tie = 4.0 * kEps * std::max(d2, d2_alt);
  if (d2_alt < d2 - tie || (d2_alt <= d2 + tie && residual_alt < residual)) {
    *x = alt;
    d2 = d2_alt;
    residual = residual_alt;
  }
  for (int step = 0; step < 2 && residual > 0.0; ++step) {
    const std::array<double, N> g = HalfGradient<N>(c, *x);
    const double e = Height<N>(c.k, *x) - c.qz;
    std::array<double, N> next = *x;
    if constexpr (N == 1) {
      const double kx = c.k[0] * (*x)[0];
      const double h = 1.0 + kx * kx + e * c.k[0];
      if (!(h > 0.0)) return;
      next[0] -= g[0] / h;
    } else {
      const double kx0 = c.k[0] * (*x)[0];
      const double kx1 = c.k[1] * (*x)[1];
      const double h00 = 1.0 + kx0 * kx0 + e * c.k[0];
      const double h11 = 1.0 + kx1 * kx1 + e * c.k[1];
      const double h01 = kx0 * kx1;
      const double det = h00 * h11 - h01 * h01;
      if (!(det > 0.0 && h00 > 0.0)) return;  // not at a minimum's convex basin
      next[0] -= (h11 * g[0] - h01 * g[1]) / det;
      next[1] -= (h00 * g[1] - h01 * g[0]) / det;
    }
    for (int i = 0; i < N; ++i) next[i] = std::max(0.0, next[i]);
    const double next_residual = Norm<N>(HalfGradient<N>(c, next));
    const double next_d2 = SquaredDistance<N>(c, next);
    if (!(next_residual < residual && next_d2 <= d2 * (1.0 + 4.0 * kEps))) return;
    *x = next;
    residual = next_residual;
    d2 = next_d2;
  }
}

// The curved coordinates x_i >= 0 of the closest point to (a, qz) (a_i >= 0).
template <int N>
std::array<double, N> SolveCurved(const Curved<N>& c) {
  // (x is a fresh array on each path: copying c.a wholesale stalls on store forwarding, as its
  // entries were just stored one by one.)
  const double g0 = c.qz - Height<N>(c.k, c.a);
  if (g0 == 0.0) return c.a;  // the query is on the surface

  // The bracket [lo, hi] of the root; an endpoint at a pole is open (never evaluated).
  const double h = std::abs(g0);
  double lo = 0.0;
  double hi = 0.0;
  int pole = -1;
  if (g0 > 0.0) {
    lo = -h;
    for (int i = 0; i < N; ++i) {
      if (c.k[i] > 0.0 && c.pole[i] >= lo) {  // a pole wins a tie (never evaluated)
        lo = c.pole[i];
        pole = i;
      }
    }
  } else {
    hi = h;
    for (int i = 0; i < N; ++i) {
      if (c.k[i] < 0.0 && c.pole[i] <= hi) {
        hi = c.pole[i];
        pole = i;
      }
    }
  }
  bool lo_open = g0 > 0.0 && pole >= 0;
  bool hi_open = g0 < 0.0 && pole >= 0;

  // Degenerate case: the bounding pole's term vanishes (a_i = 0), so g is finite there.
  if (pole >= 0 && c.a[pole] == 0.0) {
    const double lp = g0 > 0.0 ? lo : hi;
    const double gp = EvaluateG<N>(c, lp, pole).g;
    if ((g0 > 0.0 && gp >= 0.0) || (g0 < 0.0 && gp <= 0.0)) {
      std::array<double, N> x = c.a;
      for (int j = 0; j < N; ++j) {
        if (j != pole) x[j] = c.a[j] / (1.0 + lp * c.k[j]);
      }
      x[pole] = FromConstraint<N>(c, x, lp, pole);
      return x;
    }
    // Otherwise g changes sign strictly inside; the pole stays open (its term is 0/0 there).
  }

  // Safeguarded Halley (or Newton) iteration from lambda = 0 (whose first Newton step is the
  // first-order projection of q onto the surface), bisecting whenever a step leaves the bracket
  // or does not halve the last one (StepFrom, StepConverged).
  double lambda = 0.0;
  GValues v = EvaluateGAtZero<N>(c);
  double step_old = std::numeric_limits<double>::infinity();  // accept the first step
  double step = step_old;
  for (int iteration = 0; iteration < 200; ++iteration) {
    const RootStep root_step = StepFrom(v);
    const double delta = root_step.delta;
    double next = lambda - delta;
    const bool inside =
        (next > lo || (next == lo && !lo_open)) && (next < hi || (next == hi && !hi_open));
    const bool local = inside && std::abs(2.0 * delta) <= std::abs(step_old);
    step_old = step;
    if (local) {
      step = delta;
    } else {
      step = 0.5 * (hi - lo);
      next = lo + step;
    }
    if (next == lambda) break;
    if (local && StepConverged(v, root_step, next)) {
      lambda = next;
      break;
    }
    lambda = next;
    v = EvaluateG<N>(c, lambda, -1);
    if (v.g == 0.0) break;
    if (v.g > 0.0) {
      hi = lambda;
      hi_open = false;
    } else {
      lo = lambda;
      lo_open = false;
    }
    if (std::abs(step) <= 2.0 * kEps * std::abs(lambda) ||
        hi - lo <= 2.0 * kEps * std::abs(lambda)) {
      break;
    }
  }

  std::array<double, N> x;
  for (int i = 0; i < N; ++i) x[i] = c.a[i] / (1.0 + lambda * c.k[i]);
  int worst = -1;
  double worst_s = 1e-3;
  for (int i = 0; i < N; ++i) {
    const double s = std::abs(1.0 + lambda * c.k[i]);
    if (s < worst_s) {
      worst_s = s;
      worst = i;
    }
  }
  if (worst < 0) return x;
  std::array<double, N> refined = x;
  Refine<N>(c, lambda, worst, &refined);
  return refined;
}

// ---------------------------------------------------------------------------------------------
// Squared distances for the RMS residual: a fast path for the paraboloids.
//
// The RMS needs the squared distance D = |q - p*|^2, not lambda to rounding. With p(x) the
// surface point over curved coordinates x, D(x) = |x - a|^2 + (zl(x) - qz)^2 is stationary at
// the closest point x*, so D(x) - D(x*) = (x - x*)^T H (x - x*) + O(|x - x*|^3) with H the
// halved Hessian of HalfGradient, ||H|| <= 1 + |K x|^2 + |zl - qz| max |k_i|: an error in x
// enters D squared. SolveBlock takes two Halley steps of SolveCurved from lambda = 0 (StepFrom)
// for kBlock queries at once, without branches, so that the queries' division chains overlap,
// and certifies (`ok`) a query whose x(lambda_2) = a / (1 + lambda_2 K) makes that error at most
// eps D: with the second step's leading error term |lambda_2 - lambda*| <= E (as in
// StepConverged, while the step is small against the poles) and |x - x*| <= max_i a_i |k_i| /
// s_i^2 E. Near the surface (fitting residuals: millimetres, against curvature radii of
// decimetres) nearly every query is certified (measured on distance_benchmark's 500 points with
// 5 mm of noise: 92% for k = (4, 9) 1/m, 99.4% for k = (-5, -5)), where SolveCurved takes two
// or three steps and ends with divisions and a square root. Both iterates must lie inside the
// bracket (the side of 0 opposite to g(0), within |g(0)|, and 1/100 <= 1 + lambda k_i <= 100: no
// pole between, away from the poles where SolveCurved refines, no overflow); the caller runs
// SolveCurved for a query that is not certified. x(lambda_2) reuses 1 / s_i at lambda_1:
//   with e_i = delta_2 k_i / s_i(lambda_1),
//   1 / s_i(lambda_2) = (1 / s_i(lambda_1)) / (1 - e_i)
//                     = (1 / s_i(lambda_1)) (1 + e_i + e_i^2 + e_i^3)
// up to e_i^4 <= 6.25e-18 (|e_i| <= 5e-5 is part of `ok`). patch/distance_test.cpp checks that
// RmsDistance agrees with the per-point distances to rounding.
constexpr int kBlock = 8;

// SolveBlock is written with internal::Lanes (common/lanes.h): GCC 12 does not vectorise its
// scalar form itself (its selects and its two-dimensional block). Measured with
// benchmarks/distance_benchmark.cpp (elliptic paraboloid, 500 points with 5 mm of noise): 34 ns
// per point, against 49 for the scalar form and 55 for SolveCurved alone.
using internal::Abs;
using internal::Lanes;
using internal::Mask;
using internal::Max;

template <int N>
struct SquaredDistanceBlock {
  std::array<double, N> k;  // curvatures (1/m), nonzero
  double a[N][kBlock];      // the queries' curved coordinates, >= 0 (m)
  double qz[kBlock];        // the queries' heights (m)
  double squared[kBlock];   // the squared distances (m^2) where `ok`
  std::int64_t ok[kBlock];  // nonzero where `squared` is certified
};

// g and its first three derivatives at lambda, with inv_s[i] = 1 / (1 + lambda k_i).
struct LaneValues {
  Lanes g;
  Lanes dg;
  Lanes d2g;
  Lanes d3g;
};

template <int N>
inline LaneValues BlockValues(const std::array<double, N>& k, const Lanes (&a)[N], Lanes qz,
                              Lanes lambda, const Lanes (&inv_s)[N]) {
  Lanes sum = {};
  Lanes dsum = {};
  Lanes d2sum = {};
  Lanes d3sum = {};
  for (int i = 0; i < N; ++i) {
    const Lanes x = a[i] * inv_s[i];
    const Lanes kx = k[i] * x;
    const Lanes t = kx * kx * inv_s[i];
    const Lanes t2 = t * k[i] * inv_s[i];
    sum += kx * x;
    dsum += t;
    d2sum += t2;
    d3sum += t2 * k[i] * inv_s[i];
  }
  return {qz + lambda - 0.5 * sum, 1.0 + dsum, -3.0 * d2sum, 12.0 * d3sum};
}

template <int N>
inline void SolveBlock(SquaredDistanceBlock<N>* block) {
  const std::array<double, N> k = block->k;
  double k_max = 0.0;
  for (int i = 0; i < N; ++i) k_max = std::max(k_max, std::abs(k[i]));
  for (int j = 0; j < kBlock; j += internal::kLanes) {
    Lanes a[N];
    Lanes height = {};
    for (int i = 0; i < N; ++i) {
      a[i] = internal::LoadLanes(&block->a[i][j]);
      height += 0.5 * k[i] * a[i] * a[i];
    }
    const Lanes qz = internal::LoadLanes(&block->qz[j]);
    const Lanes g0 = qz - height;
    const Lanes h = Abs(g0);
    Lanes inv_s[N];
    for (int i = 0; i < N; ++i) inv_s[i] = Lanes{} + 1.0;
    // First step, from 0.
    Mask halley;
    const LaneValues v0 = BlockValues<N>(k, a, qz, Lanes{}, inv_s);
    const Lanes lambda1 = -HalleyOrNewton(v0.g, v0.dg, v0.d2g, &halley);
    Mask ok = (lambda1 * g0 < 0.0) & (Abs(lambda1) <= h);
    for (int i = 0; i < N; ++i) {
      const Lanes s = 1.0 + lambda1 * k[i];
      ok &= (s >= 1e-2) & (s <= 1e2);
      inv_s[i] = 1.0 / s;
    }
    // Second step, from lambda_1, and its error in D.
    const LaneValues v = BlockValues<N>(k, a, qz, lambda1, inv_s);
    const Lanes delta = HalleyOrNewton(v.g, v.dg, v.d2g, &halley);
    const Lanes lambda2 = lambda1 - delta;
    ok &= (lambda2 * g0 < 0.0) & (Abs(lambda2) <= h);
    const Lanes d = Abs(delta);
    const Lanes error = StepError(v.dg, v.d2g, v.d3g, d, halley);
    Lanes slope = {};
    Lanes kx2 = {};
    Lanes squared = {};
    Lanes z = {};
    for (int i = 0; i < N; ++i) {
      const Lanes kx = k[i] * a[i] * inv_s[i];
      slope = Max(slope, Abs(kx) * inv_s[i]);
      kx2 += kx * kx;
      ok &= d * std::abs(k[i]) * inv_s[i] <= 1e-3;
      const Lanes e = delta * k[i] * inv_s[i];
      ok &= Abs(e) <= 5e-5;
      const Lanes x = a[i] * inv_s[i] * (1.0 + e * (1.0 + e * (1.0 + e)));
      squared += (x - a[i]) * (x - a[i]);
      z += 0.5 * k[i] * x * x;
    }
    const Lanes dz = z - qz;
    // ||H|| (slope E / g'^2)^2 <= eps D, with D ~ lambda_2^2 (1 + |K x|^2), times g'^4.
    const Lanes dg4 = (v.dg * v.dg) * (v.dg * v.dg);
    const Lanes x_error = slope * error;
    ok &=
        (1.0 + kx2 + h * k_max) * x_error * x_error <= kEps * lambda2 * lambda2 * (1.0 + kx2) * dg4;
    squared += dz * dz;
    internal::StoreLanes(squared, &block->squared[j]);
    std::memcpy(&block->ok[j], &ok, sizeof(Mask));
  }
}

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

// Elliptic and hyperbolic paraboloids: both curvatures nonzero and distinct; pole = Poles(k).
Local ClosestTwoCurvatures(const std::array<double, 2>& k, const std::array<double, 2>& pole,
                           const Eigen::Vector3d& q) {
  Curved<2> c(k, pole, q.z());
  c.a[0] = std::abs(q.x());
  c.a[1] = std::abs(q.y());
  const std::array<double, 2> x = SolveCurved<2>(c);
  const Eigen::Vector3d p(std::copysign(x[0], q.x()), std::copysign(x[1], q.y()),
                          Height<2>(c.k, x));
  return Finish(q, p, q.z() - Height<2>(c.k, c.a));
}

// Cylindric paraboloid: one curvature zero, the other coordinate is a straight line.
Local ClosestCylindricParaboloid(const Eigen::Vector2d& k, const Eigen::Vector3d& q) {
  const int i = k.x() != 0.0 ? 0 : 1;
  Curved<1> c({k[i]}, Poles<1>({k[i]}), q.z());
  c.a[0] = std::abs(q[i]);
  const std::array<double, 1> x = SolveCurved<1>(c);
  Eigen::Vector3d p(q.x(), q.y(), Height<1>(c.k, x));
  p[i] = std::copysign(x[0], q[i]);
  return Finish(q, p, q.z() - Height<1>(c.k, c.a));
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
  const Eigen::Vector3d p(rho[0] * dir.x(), rho[0] * dir.y(), Height<1>(c.k, rho));
  return Finish(q, p, q.z() - Height<1>(c.k, c.a));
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
  std::array<Eigen::Vector3d, kBlock> q_L;
  double sum = 0.0;
  for (std::size_t start = 0; start < q_W.size(); start += kBlock) {
    const std::size_t m = std::min<std::size_t>(kBlock, q_W.size() - start);
    for (std::size_t j = 0; j < kBlock; ++j) {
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
