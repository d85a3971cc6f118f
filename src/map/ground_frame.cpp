#include "foothold/map/ground_frame.h"

#include <cmath>

#include <Eigen/Geometry>

#include "foothold/common/error.h"

namespace foothold {

GroundFrame::GroundFrame(const Eigen::Vector3d& up_W) {
  RequireValue(up_W.allFinite() && up_W.norm() > 0.0, "up_W", up_W.transpose(),
               "must be a finite nonzero vector");
  up_W_ = up_W.normalized();
  // e1: the world axis least aligned with up, made orthogonal to it (PatchMap's basis).
  Eigen::Index axis;
  up_W_.cwiseAbs().minCoeff(&axis);
  const Eigen::Vector3d a = Eigen::Vector3d::Unit(axis);
  e1_W_ = (a - a.dot(up_W_) * up_W_).normalized();
  e2_W_ = up_W_.cross(e1_W_);
}

Eigen::Vector3d GroundFrame::Heading(double yaw_rad) const {
  return std::cos(yaw_rad) * e1_W_ + std::sin(yaw_rad) * e2_W_;
}

double GroundFrame::Yaw(const Eigen::Vector3d& v_W) const {
  return std::atan2(v_W.dot(e2_W_), v_W.dot(e1_W_));
}

}  // namespace foothold
