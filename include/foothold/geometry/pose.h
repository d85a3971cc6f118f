// A rigid pose X_WL: the local frame L of a patch (or foot) expressed in the world frame W.
// p_W = R_WL p_L + t_WL, where R_WL = Exp(r) and r is the exponential-map rotation vector.
#pragma once

#include <Eigen/Core>

namespace foothold {

class Pose {
 public:
  /// The identity pose.
  Pose();

  /// Pose with rotation vector `r` (radians) and translation `t` (meters).
  /// @throws std::invalid_argument if any component is not finite.
  Pose(const Eigen::Vector3d& r, const Eigen::Vector3d& t);

  /// Pose from a rotation matrix (orthonormal to ~1e-9) and a translation.
  /// @throws std::invalid_argument if any entry is not finite.
  static Pose FromRotation(const Eigen::Matrix3d& R_WL, const Eigen::Vector3d& t_WL);

  const Eigen::Vector3d& r() const { return r_; }
  const Eigen::Vector3d& t() const { return t_; }
  const Eigen::Matrix3d& R() const { return R_; }

  /// p_W = R p_L + t.
  Eigen::Vector3d ToWorld(const Eigen::Vector3d& p_L) const { return R_ * p_L + t_; }
  /// p_L = R^T (p_W - t).
  Eigen::Vector3d ToLocal(const Eigen::Vector3d& p_W) const { return R_.transpose() * (p_W - t_); }
  /// A direction (no translation) from L to W.
  Eigen::Vector3d DirectionToWorld(const Eigen::Vector3d& v_L) const { return R_ * v_L; }
  /// A direction (no translation) from W to L.
  Eigen::Vector3d DirectionToLocal(const Eigen::Vector3d& v_W) const {
    return R_.transpose() * v_W;
  }

  /// X_WL * X_LB = X_WB.
  Pose operator*(const Pose& X_LB) const;
  /// X_LW.
  Pose Inverse() const;

 private:
  Eigen::Vector3d r_;
  Eigen::Vector3d t_;
  Eigen::Matrix3d R_;
};

}  // namespace foothold
