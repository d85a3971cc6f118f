// Robust loss functions for the least-squares fits, in the convention of Ceres: a residual f adds
// (1/2) rho(f^2) to the cost, with rho(s) = s for plain least squares.
//
//  loss    rho(s)                                   rho'(s)             used for
//  none    s                                        1                   Gaussian noise
//  huber   s                  if s <= b^2           1                   mild outliers
//          2 b sqrt(s) - b^2  otherwise             b / sqrt(s)
//  cauchy  b^2 log(1 + s/b^2)                       1 / (1 + s/b^2)     gross outliers
//
// b > 0 is the scale, in the units of the residual. Inside Levenberg-Marquardt each residual's
// row of the Gauss-Newton system is weighted by rho'(f^2) (iteratively reweighted least squares;
// the second-order term of Triggs et al., "Bundle Adjustment - A Modern Synthesis", 2000, Sec.
// 4.3, is left out, so the normal matrix stays positive semidefinite).
#pragma once

#include <cmath>
#include <string_view>

namespace foothold {

enum class RobustLoss { kNone, kHuber, kCauchy };

/// "none", "huber" or "cauchy".
std::string_view ToString(RobustLoss loss);
/// @throws std::invalid_argument naming `field` for an unknown name.
RobustLoss RobustLossFromString(std::string_view name, std::string_view field = "robust_loss");

/// rho(s), rho'(s) and rho''(s) of one squared residual s.
struct LossValue {
  double rho;
  double d_rho;
  double dd_rho;
};

/// Evaluates `loss` with scale `b` (> 0, residual units; ignored for kNone) at s = f^2 >= 0.
inline LossValue EvaluateLoss(RobustLoss loss, double b, double s) {
  switch (loss) {
    case RobustLoss::kNone:
      return {s, 1.0, 0.0};
    case RobustLoss::kHuber: {
      const double b2 = b * b;
      if (s <= b2) return {s, 1.0, 0.0};
      const double root = std::sqrt(s);
      return {2.0 * b * root - b2, b / root, -0.5 * b / (s * root)};
    }
    case RobustLoss::kCauchy: {
      const double inv_b2 = 1.0 / (b * b);
      const double u = 1.0 + s * inv_b2;
      return {std::log(u) / inv_b2, 1.0 / u, -inv_b2 / (u * u)};
    }
  }
  return {s, 1.0, 0.0};
}

}  // namespace foothold
