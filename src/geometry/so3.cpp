#include "foothold/geometry/so3.h"

#include <cmath>

#include <Eigen/Geometry>

namespace foothold {
namespace {

// Below this angle the coefficients are evaluated by their Taylor series (truncation error
// < 1e-18 at theta = 0.1); above it the closed forms lose at most ~2e-13 to cancellation.
constexpr double kSeriesAngle = 0.1;

struct ExpCoefficients {
  double alpha;   // sin(t)/t
  double beta;    // (1 - cos(t))/t^2
  double dalpha;  // (d alpha/dt)/t
  double dbeta;   // (d beta/dt)/t
};

ExpCoefficients Coefficients(double theta) {
  const double t2 = theta * theta;
  if (theta < kSeriesAngle) {
    return {1.0 - t2 / 6.0 * (1.0 - t2 / 20.0 * (1.0 - t2 / 42.0 * (1.0 - t2 / 72.0))),
            0.5 - t2 / 24.0 * (1.0 - t2 / 30.0 * (1.0 - t2 / 56.0 * (1.0 - t2 / 90.0))),
            -1.0 / 3.0 + t2 / 30.0 - t2 * t2 / 840.0 + t2 * t2 * t2 / 45360.0 -
                t2 * t2 * t2 * t2 / 3991680.0,
            -1.0 / 12.0 + t2 / 180.0 - t2 * t2 / 6720.0 + t2 * t2 * t2 / 453600.0 -
                t2 * t2 * t2 * t2 / 47900160.0};
  }
  const double s = std::sin(theta);
  const double c = std::cos(theta);
  return {s / theta, (1.0 - c) / t2, (theta * c - s) / (t2 * theta),
          (theta * s - 2.0 * (1.0 - c)) / (t2 * t2)};
}

}  // namespace

Eigen::Matrix3d Hat(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

Eigen::Matrix3d Exp(const Eigen::Vector3d& r) {
  // Beyond this angle alpha [r]x + beta [r]x^2 would overflow (theta^2 ~ 1e308 at theta ~ 1e154):
  // Rodrigues' formula with the unit axis instead. Found by fuzz/contact_fuzzer.cpp.
  constexpr double kLargeAngle = 1e100;
  const double scale = r.cwiseAbs().maxCoeff();
  if (scale > kLargeAngle) {
    const Eigen::Vector3d v = r / scale;  // largest component +-1, |v| in [1, sqrt 3]
    const Eigen::Vector3d u = v.normalized();
    double theta = scale * v.norm();
    // |r| beyond the double range: the angle carries no digits there; reduce s modulo 2 pi.
    if (!std::isfinite(theta)) theta = std::fmod(scale, 2.0 * M_PI) * v.norm();
    const Eigen::Matrix3d U = Hat(u);
    return Eigen::Matrix3d::Identity() + std::sin(theta) * U + (1.0 - std::cos(theta)) * (U * U);
  }
  const ExpCoefficients c = Coefficients(r.norm());
  const Eigen::Matrix3d K = Hat(r);
  return Eigen::Matrix3d::Identity() + c.alpha * K + c.beta * (K * K);
}

std::array<Eigen::Matrix3d, 3> ExpDerivative(const Eigen::Vector3d& r) {
  // d/dr_i of I + alpha K + beta K^2, with d theta/dr_i = r_i/theta:
  //   dalpha r_i K + alpha E_i + dbeta r_i K^2 + beta (E_i K + K E_i),  E_i = [e_i]x.
  const ExpCoefficients c = Coefficients(r.norm());
  const Eigen::Matrix3d K = Hat(r);
  const Eigen::Matrix3d K2 = K * K;
  std::array<Eigen::Matrix3d, 3> d;
  for (int i = 0; i < 3; ++i) {
    const Eigen::Matrix3d E = Hat(Eigen::Vector3d::Unit(i));
    d[static_cast<std::size_t>(i)] =
        c.dalpha * r(i) * K + c.alpha * E + c.dbeta * r(i) * K2 + c.beta * (E * K + K * E);
  }
  return d;
}

Eigen::Vector3d Log(const Eigen::Matrix3d& R) {
  Eigen::Quaterniond q(R);
  q.normalize();
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const Eigen::Vector3d v = q.vec();
  const double n = v.norm();
  const double w = q.w();
  // r = 2 atan2(n, w) v / n; for small n (then w ~ 1) use the series of atan2(n, w)/n.
  double scale;
  if (n < 1e-8) {
    scale = 2.0 / w * (1.0 - n * n / (3.0 * w * w));
  } else {
    scale = 2.0 * std::atan2(n, w) / n;
  }
  return scale * v;
}

Eigen::Vector3d NormalizeRotationVector(const Eigen::Vector3d& r) {
  if (r.norm() <= M_PI) return r;
  return Log(Exp(r));
}

}  // namespace foothold
