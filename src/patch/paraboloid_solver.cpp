#include "patch/paraboloid_solver.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "common/lanes.h"

namespace foothold::internal {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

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
inline double SquaredDistance(const Curved<N>& c, const std::array<double, N>& x) {
  double d2 = 0.0;
  for (int i = 0; i < N; ++i) d2 += (x[i] - c.a[i]) * (x[i] - c.a[i]);
  const double dz = ParaboloidHeight<N>(c.k, x) - c.qz;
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
  const double e = ParaboloidHeight<N>(c.k, x) - c.qz;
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
    const double e = ParaboloidHeight<N>(c.k, *x) - c.qz;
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

// ---------------------------------------------------------------------------------------------
// Squared distances for the RMS residual: a fast path for the paraboloids.
//
// The RMS needs the squared distance D = |q - p*|^2, not lambda to rounding. With p(x) the
// surface point over curved coordinates x, D(x) = |x - a|^2 + (zl(x) - qz)^2 is stationary at
// the closest point x*, so D(x) - D(x*) = (x - x*)^T H (x - x*) + O(|x - x*|^3) with H the
// halved Hessian of HalfGradient, ||H|| <= 1 + |K x|^2 + |zl - qz| max |k_i|: an error in x
// enters D squared. SolveBlock takes two Halley steps of SolveCurved from lambda = 0 (StepFrom)
// for kCurvedBlock queries at once, without branches, so that the queries' division chains overlap,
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

// SolveBlock is written with internal::Lanes (common/lanes.h): GCC 12 does not vectorise its
// scalar form itself (its selects and its two-dimensional block). Measured with
// benchmarks/distance_benchmark.cpp (elliptic paraboloid, 500 points with 5 mm of noise): 34 ns
// per point, against 49 for the scalar form and 55 for SolveCurved alone.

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

}  // namespace

template <int N>
std::array<double, N> SolveCurved(const Curved<N>& c) {
  // (x is a fresh array on each path: copying c.a wholesale stalls on store forwarding, as its
  // entries were just stored one by one.)
  const double g0 = c.qz - ParaboloidHeight<N>(c.k, c.a);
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

template <int N>
void SolveBlock(SquaredDistanceBlock<N>* block) {
  const std::array<double, N> k = block->k;
  double k_max = 0.0;
  for (int i = 0; i < N; ++i) k_max = std::max(k_max, std::abs(k[i]));
  for (int j = 0; j < kCurvedBlock; j += internal::kLanes) {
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

template std::array<double, 1> SolveCurved<1>(const Curved<1>& c);
template std::array<double, 2> SolveCurved<2>(const Curved<2>& c);
template void SolveBlock<1>(SquaredDistanceBlock<1>* block);
template void SolveBlock<2>(SquaredDistanceBlock<2>* block);

}  // namespace foothold::internal
