#include "foothold/fitting/quadric_model.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Geometry>

#include "foothold/common/error.h"
#include "foothold/geometry/so3.h"
#include "outer_product.h"

namespace foothold {
namespace {

using Matrix9d = Eigen::Matrix<double, 9, 9>;
using Vector9d = Eigen::Matrix<double, 9, 1>;
// A polynomial of degree <= 2 in the point coordinates, in the basis of QuadricMoments:
// (1, x, y, z, x^2, xy, xz, y^2, yz, z^2).
using Poly = Eigen::Matrix<double, 10, 1>;

// vee([w]x) = w.
Eigen::Vector3d Vee(const Eigen::Matrix3d& S) { return Eigen::Vector3d(S(2, 1), S(0, 2), S(1, 0)); }

// The product of two affine polynomials (only entries 0-3 of each are read).
Poly Product(const Poly& P, const Poly& Q) {
  Poly out;
  out << P(0) * Q(0), P(0) * Q(1) + P(1) * Q(0), P(0) * Q(2) + P(2) * Q(0),
      P(0) * Q(3) + P(3) * Q(0), P(1) * Q(1), P(1) * Q(2) + P(2) * Q(1), P(1) * Q(3) + P(3) * Q(1),
      P(2) * Q(2), P(2) * Q(3) + P(3) * Q(2), P(3) * Q(3);
  return out;
}

}  // namespace

// f = q^T diag(K) q - 2 z with q = R^T (p - c). By the chain rule, with g = df/dq:
//   df/dK_j = q_j^2
//   df/dr_i = g . dq/dr_i = g . (dR/dr_i)^T (p - c)
//   df/dc   = g . dq/dc   = -g^T R^T = -(R g)^T
double QuadricResidual(const QuadricVector& b, const Eigen::Vector3d& p, QuadricJacobian* J) {
  const Eigen::Vector3d K = b.head<3>();
  const Eigen::Vector3d r = b.segment<3>(3);
  const Eigen::Vector3d c = b.tail<3>();
  const Eigen::Matrix3d R = Exp(r);
  const Eigen::Vector3d d = p - c;
  const Eigen::Vector3d q = R.transpose() * d;
  const double f = K.dot(q.cwiseProduct(q)) - 2.0 * q.z();
  if (J != nullptr) {
    const Eigen::Vector3d g = 2.0 * K.cwiseProduct(q) - 2.0 * Eigen::Vector3d::UnitZ();
    const std::array<Eigen::Matrix3d, 3> dR = ExpDerivative(r);
    J->head<3>() = q.cwiseProduct(q).transpose();
    for (int i = 0; i < 3; ++i) {
      (*J)(3 + i) = g.dot(dR[static_cast<std::size_t>(i)].transpose() * d);
    }
    J->tail<3>() = -(R * g).transpose();
  }
  return f;
}

double QuadricFirstOrderDistance(const QuadricVector& b, const Eigen::Vector3d& p) {
  const Eigen::Vector3d K = b.head<3>();
  const Eigen::Vector3d q = Exp(b.segment<3>(3)).transpose() * (p - b.tail<3>());
  const double f = K.dot(q.cwiseProduct(q)) - 2.0 * q.z();
  const Eigen::Vector3d g = 2.0 * K.cwiseProduct(q) - 2.0 * Eigen::Vector3d::UnitZ();
  return f / g.norm();
}

// S = sum_i v v^T, v = (1, x, y, z, x^2, xy, xz, y^2, yz, z^2): the 54 sums of the lower
// triangle below (0, 0) (the count), each the sum over the points of v_c v_r, in pairs added as
// one vector built in registers (a vector v stored entry by entry and reloaded stalls on store
// forwarding).

namespace {

constexpr int kLowerSums = 54;
// The (r, c) of each sum, in the order accumulated below.
constexpr int kLowerEntry[kLowerSums][2] = {
    {1, 0}, {1, 1}, {2, 0}, {2, 1}, {2, 2}, {3, 0}, {3, 1}, {3, 2}, {3, 3}, {4, 0}, {4, 1},
    {4, 2}, {4, 3}, {4, 4}, {5, 0}, {5, 1}, {5, 2}, {5, 3}, {5, 4}, {5, 5}, {6, 0}, {6, 1},
    {6, 2}, {6, 3}, {6, 4}, {6, 5}, {6, 6}, {7, 0}, {7, 1}, {7, 2}, {7, 3}, {7, 4}, {7, 5},
    {7, 6}, {7, 7}, {8, 0}, {8, 1}, {8, 2}, {8, 3}, {8, 4}, {8, 5}, {8, 6}, {8, 7}, {8, 8},
    {9, 0}, {9, 1}, {9, 2}, {9, 3}, {9, 4}, {9, 5}, {9, 6}, {9, 7}, {9, 8}, {9, 9}};

}  // namespace

QuadricMoments::QuadricMoments(std::span<const Eigen::Vector3d> points) {
  std::array<Eigen::Vector2d, kLowerSums / 2> pairs;
  for (Eigen::Vector2d& pair : pairs) pair.setZero();
  for (const Eigen::Vector3d& p : points) {
    const double x = p.x();
    const double y = p.y();
    const double z = p.z();
    const double xx = x * x;
    const double xy = x * y;
    const double xz = x * z;
    const double yy = y * y;
    const double yz = y * z;
    const double zz = z * z;
    pairs[0] += Eigen::Vector2d(x, x * x);
    pairs[1] += Eigen::Vector2d(y, x * y);
    pairs[2] += Eigen::Vector2d(y * y, z);
    pairs[3] += Eigen::Vector2d(x * z, y * z);
    pairs[4] += Eigen::Vector2d(z * z, xx);
    pairs[5] += Eigen::Vector2d(x * xx, y * xx);
    pairs[6] += Eigen::Vector2d(z * xx, xx * xx);
    pairs[7] += Eigen::Vector2d(xy, x * xy);
    pairs[8] += Eigen::Vector2d(y * xy, z * xy);
    pairs[9] += Eigen::Vector2d(xx * xy, xy * xy);
    pairs[10] += Eigen::Vector2d(xz, x * xz);
    pairs[11] += Eigen::Vector2d(y * xz, z * xz);
    pairs[12] += Eigen::Vector2d(xx * xz, xy * xz);
    pairs[13] += Eigen::Vector2d(xz * xz, yy);
    pairs[14] += Eigen::Vector2d(x * yy, y * yy);
    pairs[15] += Eigen::Vector2d(z * yy, xx * yy);
    pairs[16] += Eigen::Vector2d(xy * yy, xz * yy);
    pairs[17] += Eigen::Vector2d(yy * yy, yz);
    pairs[18] += Eigen::Vector2d(x * yz, y * yz);
    pairs[19] += Eigen::Vector2d(z * yz, xx * yz);
    pairs[20] += Eigen::Vector2d(xy * yz, xz * yz);
    pairs[21] += Eigen::Vector2d(yy * yz, yz * yz);
    pairs[22] += Eigen::Vector2d(zz, x * zz);
    pairs[23] += Eigen::Vector2d(y * zz, z * zz);
    pairs[24] += Eigen::Vector2d(xx * zz, xy * zz);
    pairs[25] += Eigen::Vector2d(xz * zz, yy * zz);
    pairs[26] += Eigen::Vector2d(yz * zz, zz * zz);
  }
  S_(0, 0) = static_cast<double>(points.size());
  for (int n = 0; n < kLowerSums; ++n) {
    const int r = kLowerEntry[n][0];
    const int c = kLowerEntry[n][1];
    S_(r, c) = S_(c, r) = pairs[static_cast<std::size_t>(n / 2)](n % 2);
  }
  count_ = static_cast<int>(points.size());
}

QuadricProblem::QuadricProblem(std::span<const Eigen::Vector3d> points, const QuadricVector& b0,
                               const QuadricMap& G, RobustLoss loss, double loss_scale,
                               const QuadricMoments* moments, QuadricEvaluation evaluation)
    : points_(points), b0_(b0), G_(G), loss_(loss), loss_scale_(loss_scale) {
  RequireValue(G.cols() >= 1 && G.cols() <= kMaxLmParameters, "QuadricProblem.G.cols", G.cols(),
               "must be in [1, 9]");
  RequireValue(b0.allFinite(), "QuadricProblem.b0", "non-finite entry", "must be finite");
  RequireValue(G.allFinite(), "QuadricProblem.G", "non-finite entry", "must be finite");
  if (loss != RobustLoss::kNone) {
    RequireValue(std::isfinite(loss_scale) && loss_scale > 0.0, "QuadricProblem.loss_scale",
                 loss_scale, "must be finite and > 0 for a robust loss");
  }
  if (moments != nullptr && moments->count() != static_cast<int>(points.size())) {
    ThrowInvalid("QuadricProblem.moments.count", moments->count(),
                 "must equal the number of points (" + std::to_string(points.size()) + ")");
  }
  if (loss == RobustLoss::kNone && evaluation == QuadricEvaluation::kAuto) {
    if (moments == nullptr) {
      own_moments_.emplace(points);
      moments = &*own_moments_;
    }
    moments_ = moments;
  }
}

// The per-point row in tangent coordinates t = (dK, dtheta, dc_L), where the perturbed frame is
// R Exp(dtheta), c + R dc_L. Then q(t) = Exp(-dtheta) R^T (p - c) - dc_L, so
//   df/ddtheta = g . (q x e_i) = e_i . (g x q)    and    df/ddc_L = -g.
// The r-Jacobian follows from dR/dr_i = R [w_i]x with w_i = vee(R^T dR/dr_i) (the right
// Jacobian's columns): dq/dr_i = [w_i]x^T q = q x w_i, so df/dr_i = w_i . (g x q); and
// dc = R dc_L gives df/dc = -(R g)^T, both matching QuadricResidual.
template <RobustLoss kLoss>
double QuadricProblem::AccumulatePoints(const QuadricVector& b, Matrix9d* H9, Vector9d* g9) const {
  const double Kx = b(0);
  const double Ky = b(1);
  const double Kz = b(2);
  const Eigen::Matrix3d Rt = Exp(b.segment<3>(3)).transpose();
  const Eigen::Vector3d c = b.tail<3>();
  H9->setZero();
  g9->setZero();
  double cost = 0.0;
  Vector9d j;
  for (const Eigen::Vector3d& p : points_) {
    const Eigen::Vector3d q = Rt * (p - c);
    const double x2 = q.x() * q.x();
    const double y2 = q.y() * q.y();
    const double z2 = q.z() * q.z();
    const double f = Kx * x2 + Ky * y2 + Kz * z2 - 2.0 * q.z();
    const Eigen::Vector3d g(2.0 * Kx * q.x(), 2.0 * Ky * q.y(), 2.0 * Kz * q.z() - 2.0);
    j << x2, y2, z2, g.cross(q), -g;
    double w = 1.0;
    if constexpr (kLoss == RobustLoss::kNone) {
      cost += f * f;
    } else {
      const LossValue loss = EvaluateLoss(kLoss, loss_scale_, f * f);
      cost += loss.rho;
      w = loss.d_rho;
    }
    internal::AddOuterLower(H9, j, w);
    *g9 += (w * f) * j;
  }
  internal::SymmetrizeFromLower(H9);
  return 0.5 * cost;
}

// The same sums from the moments: q_k = A_k . p + b_k (A = R^T, b = -R^T c) is affine in p, so
// each row entry above and f are polynomials of degree <= 2 in p:
//   (g x q)_x = 2 (Ky - Kz) y z + 2 y,  (g x q)_y = 2 (Kz - Kx) x z - 2 x,
//   (g x q)_z = 2 (Kx - Ky) x y         (in local coordinates x, y, z = q).
// With their coefficient columns C = [c_j0 .. c_j8, c_f], C^T S C holds H9 (top left), g9 (last
// column) and 2F (the corner).
double QuadricProblem::AccumulateMoments(const QuadricVector& b, Matrix9d* H9, Vector9d* g9) const {
  const double Kx = b(0);
  const double Ky = b(1);
  const double Kz = b(2);
  const Eigen::Matrix3d A = Exp(b.segment<3>(3)).transpose();
  const Eigen::Vector3d offset = -A * b.tail<3>();
  Poly q[3];
  for (int k = 0; k < 3; ++k) {
    q[k].setZero();
    q[k](0) = offset(k);
    q[k].segment<3>(1) = A.row(k).transpose();
  }
  const Poly xx = Product(q[0], q[0]);
  const Poly yy = Product(q[1], q[1]);
  const Poly zz = Product(q[2], q[2]);
  const Poly xy = Product(q[0], q[1]);
  const Poly xz = Product(q[0], q[2]);
  const Poly yz = Product(q[1], q[2]);
  Eigen::Matrix<double, 10, 10> C;
  C.col(0) = xx;
  C.col(1) = yy;
  C.col(2) = zz;
  C.col(3) = 2.0 * (Ky - Kz) * yz + 2.0 * q[1];
  C.col(4) = 2.0 * (Kz - Kx) * xz - 2.0 * q[0];
  C.col(5) = 2.0 * (Kx - Ky) * xy;
  C.col(6) = -2.0 * Kx * q[0];
  C.col(7) = -2.0 * Ky * q[1];
  C.col(8) = -2.0 * Kz * q[2];
  C(0, 8) += 2.0;
  C.col(9) = Kx * xx + Ky * yy + Kz * zz - 2.0 * q[2];
  const Eigen::Matrix<double, 10, 10> SC = moments_->sums().lazyProduct(C);
  const Eigen::Matrix<double, 10, 10> Z = C.transpose().lazyProduct(SC);
  *H9 = 0.5 * (Z.topLeftCorner<9, 9>() + Z.topLeftCorner<9, 9>().transpose());
  *g9 = Z.col(9).head<9>();
  // Rounding can leave a tiny negative sum of squares for an exact fit.
  return 0.5 * std::max(Z(9, 9), 0.0);
}

double QuadricProblem::Tangent(const QuadricVector& b, Matrix9d* H9, Vector9d* g9) const {
  if (moments_ != nullptr) return AccumulateMoments(b, H9, g9);
  switch (loss_) {
    case RobustLoss::kNone:
      return AccumulatePoints<RobustLoss::kNone>(b, H9, g9);
    case RobustLoss::kHuber:
      return AccumulatePoints<RobustLoss::kHuber>(b, H9, g9);
    case RobustLoss::kCauchy:
      return AccumulatePoints<RobustLoss::kCauchy>(b, H9, g9);
  }
  return AccumulatePoints<RobustLoss::kNone>(b, H9, g9);
}

QuadricMap QuadricProblem::TangentMap(const QuadricVector& b) const {
  const Eigen::Vector3d r = b.segment<3>(3);
  const Eigen::Matrix3d R = Exp(r);
  const std::array<Eigen::Matrix3d, 3> dR = ExpDerivative(r);
  Eigen::Matrix3d Jr;
  for (int i = 0; i < 3; ++i) Jr.col(i) = Vee(R.transpose() * dR[static_cast<std::size_t>(i)]);
  QuadricMap M(9, G_.cols());
  M.topRows<3>() = G_.topRows<3>();
  M.middleRows<3>(3) = Jr * G_.middleRows<3>(3);
  M.bottomRows<3>() = R.transpose() * G_.bottomRows<3>();
  return M;
}

double QuadricProblem::Linearize(const LmVector& a, LmMatrix* H, LmVector* g) const {
  const QuadricVector b = Full(a);
  Matrix9d H9;
  Vector9d g9;
  const double cost = Tangent(b, &H9, &g9);
  const QuadricMap M = TangentMap(b);
  const QuadricMap H9M = H9.lazyProduct(M);
  *H = M.transpose().lazyProduct(H9M);
  *g = M.transpose().lazyProduct(g9);
  return cost;
}

QuadricStatistics QuadricProblem::Statistics(const LmVector& a, bool with_information) const {
  const QuadricVector b = Full(a);
  const Eigen::Vector3d K = b.head<3>();
  const Eigen::Matrix3d Rt = Exp(b.segment<3>(3)).transpose();
  const Eigen::Vector3d c = b.tail<3>();
  QuadricStatistics s;
  Matrix9d H9 = Matrix9d::Zero();
  Vector9d j;
  for (const Eigen::Vector3d& p : points_) {
    const Eigen::Vector3d q = Rt * (p - c);
    const double f = K.dot(q.cwiseProduct(q)) - 2.0 * q.z();
    const Eigen::Vector3d g = 2.0 * K.cwiseProduct(q) - 2.0 * Eigen::Vector3d::UnitZ();
    if (with_information && moments_ == nullptr) {
      j << q.cwiseProduct(q), g.cross(q), -g;
      internal::AddOuterLower(&H9, j, 1.0);
    }
    const LossValue loss = EvaluateLoss(loss_, loss_scale_, f * f);
    const double psi = loss.d_rho * f;
    s.sum_squared_residuals += f * f;
    s.sum_squared_influence += psi * psi;
    s.sum_influence_slope += loss.d_rho + 2.0 * f * f * loss.dd_rho;
    const double gn2 = g.squaredNorm();
    s.sum_squared_distances += gn2 > 0.0 ? f * f / gn2 : 0.0;
    ++s.count;
  }
  if (!with_information) return s;
  if (moments_ != nullptr) {
    Vector9d unused;
    AccumulateMoments(b, &H9, &unused);
  } else {
    internal::SymmetrizeFromLower(&H9);
  }
  const QuadricMap M = TangentMap(b);
  const QuadricMap H9M = H9.lazyProduct(M);
  s.information = M.transpose().lazyProduct(H9M);
  return s;
}

}  // namespace foothold
