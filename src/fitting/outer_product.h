// H += w j j^T on the lower triangle of a small fixed-size symmetric matrix. Eigen's
// selfadjointView().rankUpdate() goes through a generic, non-inlined kernel that costs several
// times more than these unrolled loops at these sizes (measured: 38% of a fit's time).
#pragma once

#include <Eigen/Core>

namespace foothold::internal {

template <int N>
inline void AddOuterLower(Eigen::Matrix<double, N, N>* H, const Eigen::Matrix<double, N, 1>& j,
                          double w) {
  for (int c = 0; c < N; ++c) {
    const double wj = w * j(c);
    for (int r = c; r < N; ++r) (*H)(r, c) += wj * j(r);
  }
}

/// Copies the lower triangle onto the upper one.
template <int N>
inline void SymmetrizeFromLower(Eigen::Matrix<double, N, N>* H) {
  for (int c = 1; c < N; ++c) {
    for (int r = 0; r < c; ++r) (*H)(r, c) = (*H)(c, r);
  }
}

}  // namespace foothold::internal
