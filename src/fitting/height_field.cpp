#include "height_field.h"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

namespace foothold::internal {

HeightField FitHeightField(const QuadricMoments& moments_P) {
  HeightField out;
  const Eigen::Matrix<double, 10, 10>& S = moments_P.sums();  // basis 1 x y z xx xy xz yy yz zz
  const double n = S(0, 0);
  if (!(n > 0.0)) return out;
  // Scale x, y by the RMS in-plane radius s to O(1) so the normal equations are well conditioned:
  // the basis (x'^2/2, x'y', y'^2/2, x', y', 1) with x' = x / s, as rows of T over the monomials.
  const double s2 = (S(0, 4) + S(0, 7)) / n;
  if (!(s2 > 0.0)) return out;
  const double s = std::sqrt(s2);
  Eigen::Matrix<double, 6, 10> T = Eigen::Matrix<double, 6, 10>::Zero();
  T(0, 4) = 0.5 / s2;
  T(1, 5) = 1.0 / s2;
  T(2, 7) = 0.5 / s2;
  T(3, 1) = 1.0 / s;
  T(4, 2) = 1.0 / s;
  T(5, 0) = 1.0;
  const Eigen::Matrix<double, 6, 6> N = T * S * T.transpose();
  const Eigen::Matrix<double, 6, 1> rhs = T * S.col(3);
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(N);
  // A pivot below 1e-10 of the largest means the design is (nearly) singular.
  const Eigen::Matrix<double, 6, 1> pivots = ldlt.vectorD();
  if (ldlt.info() != Eigen::Success || !(pivots.minCoeff() > 1e-10 * pivots.maxCoeff())) {
    return out;
  }
  const Eigen::Matrix<double, 6, 1> c = ldlt.solve(rhs);
  if (!c.allFinite()) return out;
  // Undo the scaling: z = (A' x'^2 + ...)/2 with x' = x / s, so A = A' / s^2, D = D' / s.
  Eigen::Matrix2d hessian;
  hessian << c(0), c(1), c(1), c(2);
  hessian /= s * s;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eigen(hessian);
  Eigen::Vector2d k = eigen.eigenvalues();
  Eigen::Matrix2d V = eigen.eigenvectors();
  if (std::abs(k(0)) > std::abs(k(1))) {
    std::swap(k(0), k(1));
    V.col(0).swap(V.col(1));
  }
  out.k = k;
  out.spin_rad = std::atan2(V(1, 0), V(0, 0));
  out.height_m = c(5);
  return out;
}

}  // namespace foothold::internal
