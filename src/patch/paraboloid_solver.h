// The closest point on a paraboloid (patch.h, Eq. 1) over N = 1 or 2 curved coordinates:
// the safeguarded Halley solver of the Lagrange multiplier (SolveCurved), exact to rounding, and
// its branch-free two-step form for blocks of queries whose squared distance it certifies
// (SolveBlock, the fast path of RmsDistance). The method, its global-minimum condition and its
// certificate are derived in paraboloid_solver.cpp. distance.cpp maps each paraboloid type onto
// these coordinates.
#pragma once

#include <array>
#include <cstdint>

namespace foothold::internal {

/// One query against z = (1/2) sum_i k_i x_i^2 (the query's coordinates folded to a_i >= 0 by
/// symmetry).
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

/// -1/k_i (m): where 1 + lambda k_i = 0, the multiplier's poles.
template <int N>
inline std::array<double, N> Poles(const std::array<double, N>& k) {
  std::array<double, N> pole;
  for (int i = 0; i < N; ++i) pole[i] = -1.0 / k[i];
  return pole;
}

/// z = (1/2) sum_i k_i x_i^2 (m) at the curved coordinates x.
template <int N>
inline double ParaboloidHeight(const std::array<double, N>& k, const std::array<double, N>& x) {
  double z = 0.0;
  for (int i = 0; i < N; ++i) z += 0.5 * k[i] * x[i] * x[i];
  return z;
}

/// The curved coordinates x_i >= 0 of the closest point to (a, qz) (a_i >= 0): the global
/// minimiser of the distance (paraboloid_solver.cpp says why).
template <int N>
std::array<double, N> SolveCurved(const Curved<N>& c);

/// Queries per SolveBlock.
constexpr int kCurvedBlock = 8;

/// kCurvedBlock queries on one surface for SolveBlock: the caller sets k, a and qz.
template <int N>
struct SquaredDistanceBlock {
  std::array<double, N> k;        // curvatures (1/m), nonzero
  double a[N][kCurvedBlock];      // the queries' curved coordinates, >= 0 (m)
  double qz[kCurvedBlock];        // the queries' heights (m)
  double squared[kCurvedBlock];   // the squared distances (m^2) where `ok`
  std::int64_t ok[kCurvedBlock];  // nonzero where `squared` is certified
};

/// The squared distances of a block of queries by two Halley steps of SolveCurved from lambda =
/// 0, without branches; `ok` marks each one whose error is certified to be at most eps times
/// itself. The caller runs SolveCurved for the others.
template <int N>
void SolveBlock(SquaredDistanceBlock<N>* block);

}  // namespace foothold::internal
