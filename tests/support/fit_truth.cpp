#include "support/fit_truth.h"

#include <cmath>

#include <Eigen/Eigenvalues>

namespace foothold::test {

FitTruth TrueAnchorValues(const Patch& truth, bool constrain_apex, const Pose& X_WL_fitted,
                          std::span<const Eigen::Vector3d> points,
                          const Eigen::Vector3d& viewpoint_W) {
  const Eigen::Vector3d apex = X_WL_fitted.t();
  const SurfaceType type = truth.surface();
  if (type != SurfaceType::kSphere && type != SurfaceType::kCylinder) {
    const Eigen::Vector3d u = truth.pose().ToLocal(apex);
    const Eigen::Vector2d at =
        constrain_apex ? Eigen::Vector2d(u.head<2>()) : Eigen::Vector2d::Zero();
    return {truth.NormalWorld(at), u.z() - truth.Height(u.head<2>())};
  }
  const double k = truth.k().y();
  const double sign = k < 0 ? 1.0 : -1.0;  // the outward (sensor-side) normal is sign * radial
  const Eigen::Vector3d o = truth.apex_W() + truth.apex_normal_W() / k;
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) m += p;
  m /= static_cast<double>(points.size());
  if (type == SurfaceType::kSphere) {
    const Eigen::Vector3d radial = (m - o).normalized();
    return {sign * radial, sign * ((apex - o).norm() - 1.0 / std::abs(k))};
  }
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points) S += (p - m) * (p - m).transpose();
  Eigen::Vector3d n = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(S).eigenvectors().col(0);
  if (n.dot(viewpoint_W - m) < 0) n = -n;
  const Eigen::Vector3d a = truth.pose().R().col(0);
  const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - a * a.transpose();
  // |P (m + t n - o)|^2 = R^2, a quadratic in t: the root nearest m.
  const Eigen::Vector3d w = P * (m - o);
  const Eigen::Vector3d v = P * n;
  const double A = v.squaredNorm();
  const double B = 2.0 * v.dot(w);
  const double C = w.squaredNorm() - 1.0 / (k * k);
  const double root = std::sqrt(std::max(B * B - 4 * A * C, 0.0));
  const double t1 = (-B + root) / (2 * A);
  const double t2 = (-B - root) / (2 * A);
  const Eigen::Vector3d anchor = m + (std::abs(t1) < std::abs(t2) ? t1 : t2) * n;
  const Eigen::Vector3d radial = (P * (anchor - o)).normalized();
  return {sign * radial, sign * ((P * (apex - o)).norm() - 1.0 / std::abs(k))};
}

}  // namespace foothold::test
