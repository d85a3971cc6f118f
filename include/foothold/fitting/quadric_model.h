// The algebraic model behind every surface fit: one residual for paraboloids (paper Eq. 1),
// upright hemispheres (Eq. 5) and circular half-cylinders (Eq. 6).
//
// Parameters b = (K, r, c) in R^9: curvatures K = (Kx, Ky, Kz) (1/m), the rotation vector r
// (radians) of the local frame L and its origin c (m), both in the frame P the points are given
// in. A point p_P has local coordinates q = (x, y, z) = R(r)^T (p_P - c) and residual
//
//     f(b, p) = Kx x^2 + Ky y^2 + Kz z^2 - 2 z        (m).
//
//  surface      K              zero set f = 0 in L
//  paraboloid   (kx, ky, 0)    z = (kx x^2 + ky y^2) / 2                         (Eq. 1)
//  sphere       (k, k, k)      |q - (0, 0, 1/k)| = 1/|k|, the apex at the origin  (Eq. 5)
//  cylinder     (0, k, k)      y^2 + (z - 1/k)^2 = 1/k^2, axis along local x      (Eq. 6)
//
// For a point at height e above the surface (along local z near the apex): f = -2 e on a
// paraboloid; on a sphere or cylinder, a point at signed distance e from the surface (positive
// on the +z side of the apex) has f = -2 e (1 - k e / 2) exactly. So -f / 2 is a distance to
// first order, and loss scales are given in meters of f / 2.
//
// Jacobian (derived in quadric_model.cpp): with g = df/dq = (2 Kx x, 2 Ky y, 2 Kz z - 2),
//     df/dK = (x^2, y^2, z^2),  df/dr_i = g . (dExp/dr_i)^T (p - c),  df/dc = -(R g)^T.
#pragma once

#include <optional>
#include <span>

#include <Eigen/Core>

#include "foothold/fitting/levenberg_marquardt.h"
#include "foothold/fitting/robust_loss.h"

namespace foothold {

/// b = (Kx, Ky, Kz, rx, ry, rz, cx, cy, cz).
using QuadricVector = Eigen::Matrix<double, 9, 1>;
/// df/db as a row.
using QuadricJacobian = Eigen::Matrix<double, 1, 9>;
/// The matrix G of an affine parametrization b = b0 + G a with a.size() <= kMaxLmParameters.
using QuadricMap = Eigen::Matrix<double, 9, Eigen::Dynamic, Eigen::ColMajor, 9, kMaxLmParameters>;

/// f(b, p) (m) for a point p (m) in the frame of b; with `J`, also df/db (computed with
/// ExpDerivative, the reference form of the Jacobian).
double QuadricResidual(const QuadricVector& b, const Eigen::Vector3d& p,
                       QuadricJacobian* J = nullptr);

/// f / |df/dp|: the first-order (Sampson) distance (m) from p to the zero set of f, signed
/// negative above the surface (on the +z side). Exact for a plane; for a sphere or cylinder at
/// true signed distance e it is -e (1 - k e/2) / (1 - k e).
double QuadricFirstOrderDistance(const QuadricVector& b, const Eigen::Vector3d& p);

/// The sums S = sum_i v(p_i) v(p_i)^T over points p_i, v(p) = (1, x, y, z, x^2, xy, xz, y^2, yz,
/// z^2) the monomials of degree <= 2. For polynomials P, Q of degree <= 2 in the point
/// coordinates with coefficient vectors c_P, c_Q in that basis, sum_i P(p_i) Q(p_i) = c_P^T S c_Q.
/// Every entry of the quadric model's Jacobian row and its residual is such a polynomial (q is
/// affine in p), so with S the plain least-squares cost, gradient and Gauss-Newton matrix cost
/// O(1) per evaluation instead of O(n).
class QuadricMoments {
 public:
  explicit QuadricMoments(std::span<const Eigen::Vector3d> points);
  const Eigen::Matrix<double, 10, 10>& sums() const { return S_; }
  int count() const { return count_; }

 private:
  Eigen::Matrix<double, 10, 10> S_;
  int count_ = 0;
};

/// How QuadricProblem evaluates a plain (kNone) loss.
enum class QuadricEvaluation {
  /// From QuadricMoments (computed once, or shared); per point for robust losses.
  kAuto,
  /// Always per point (the reference; robust losses always are).
  kPerPoint,
};

/// Statistics of a solved problem, for covariances and model comparison.
struct QuadricStatistics {
  /// sum_i J_i^T J_i with J_i = df_i/da, unweighted.
  LmMatrix information;
  /// sum_i f_i^2 (m^2).
  double sum_squared_residuals = 0.0;
  /// sum_i psi(f_i)^2 and sum_i psi'(f_i), psi(f) = rho'(f^2) f the influence of the loss.
  double sum_squared_influence = 0.0;
  double sum_influence_slope = 0.0;
  /// sum_i of the squared first-order distance (m^2).
  double sum_squared_distances = 0.0;
  /// Number of points.
  int count = 0;
};

/// The robust least-squares problem of fitting the quadric model to points, in an affine
/// parametrization b = b0 + G a (which fixes or ties entries of b: a circular paraboloid has
/// Kx = Ky, a plane K = 0, the apex may be bound to a line). Satisfies the Problem interface of
/// SolveLevenbergMarquardt, with cost F(a) = (1/2) sum_i rho(f_i^2).
///
/// Linearize builds the Gauss-Newton system in local tangent coordinates t = (dK, dtheta, dc_L)
/// (the frame R Exp(dtheta), origin c + R dc_L), where a point's row is (x^2, y^2, z^2, g x q,
/// -g), then maps it to a through d(b)/d(t)^-1 = diag(I, Jr(r), R^T) and G once per call
/// (Jr's columns vee(R^T dExp/dr_i)). A plain loss is evaluated from QuadricMoments.
///
/// The problem borrows `points` and `moments`: they must outlive it, and `moments` must be
/// those of `points`.
class QuadricProblem {
 public:
  /// @throws std::invalid_argument unless G has 1 to kMaxLmParameters columns, b0 and G are
  ///     finite, loss_scale > 0 is finite when loss is not kNone, and `moments` (if given)
  ///     counts points.size() points.
  QuadricProblem(std::span<const Eigen::Vector3d> points, const QuadricVector& b0,
                 const QuadricMap& G, RobustLoss loss = RobustLoss::kNone, double loss_scale = 1.0,
                 const QuadricMoments* moments = nullptr,
                 QuadricEvaluation evaluation = QuadricEvaluation::kAuto);

  int NumParameters() const { return static_cast<int>(G_.cols()); }
  /// b = b0 + G a.
  QuadricVector Full(const LmVector& a) const { return b0_ + G_ * a; }

  /// F(a), H = sum_i w_i J_i^T J_i and g = sum_i w_i f_i J_i^T, w_i = rho'(f_i^2).
  double Linearize(const LmVector& a, LmMatrix* H, LmVector* g) const;
  /// The statistics at a; without `with_information`, `information` is left empty (0 x 0) and
  /// the rest is the same (model comparison needs only the sums).
  QuadricStatistics Statistics(const LmVector& a, bool with_information = true) const;

 private:
  // The tangent-coordinate system: returns F, fills H9, g9.
  double Tangent(const QuadricVector& b, Eigen::Matrix<double, 9, 9>* H9,
                 Eigen::Matrix<double, 9, 1>* g9) const;
  template <RobustLoss kLoss>
  double AccumulatePoints(const QuadricVector& b, Eigen::Matrix<double, 9, 9>* H9,
                          Eigen::Matrix<double, 9, 1>* g9) const;
  double AccumulateMoments(const QuadricVector& b, Eigen::Matrix<double, 9, 9>* H9,
                           Eigen::Matrix<double, 9, 1>* g9) const;
  // M = d(t)/d(a) at b.
  QuadricMap TangentMap(const QuadricVector& b) const;

  std::span<const Eigen::Vector3d> points_;
  QuadricVector b0_;
  QuadricMap G_;
  RobustLoss loss_;
  double loss_scale_;
  std::optional<QuadricMoments> own_moments_;
  const QuadricMoments* moments_ = nullptr;  // used for the plain loss when set
};

}  // namespace foothold
