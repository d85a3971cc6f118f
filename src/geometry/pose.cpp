#include "foothold/geometry/pose.h"

#include <cmath>
#include <string>

#include "foothold/common/error.h"
#include "foothold/geometry/so3.h"

namespace foothold {
namespace {

void RequireFinite(const Eigen::Vector3d& v, const char* field) {
  for (int i = 0; i < 3; ++i) {
    if (!std::isfinite(v(i))) {
      ThrowInvalid(std::string(field) + "[" + std::to_string(i) + "]", v(i), "must be finite");
    }
  }
}

}  // namespace

Pose::Pose()
    : r_(Eigen::Vector3d::Zero()), t_(Eigen::Vector3d::Zero()), R_(Eigen::Matrix3d::Identity()) {}

Pose::Pose(const Eigen::Vector3d& r, const Eigen::Vector3d& t) : r_(r), t_(t) {
  RequireFinite(r, "Pose.r");
  RequireFinite(t, "Pose.t");
  R_ = Exp(r_);
}

Pose Pose::FromRotation(const Eigen::Matrix3d& R_WL, const Eigen::Vector3d& t_WL) {
  if (!R_WL.allFinite()) ThrowInvalid("Pose.R", "non-finite entry", "must be finite");
  return Pose(Log(R_WL), t_WL);
}

Pose Pose::operator*(const Pose& X_LB) const {
  return FromRotation(R_ * X_LB.R_, R_ * X_LB.t_ + t_);
}

Pose Pose::Inverse() const { return Pose(-r_, -(R_.transpose() * t_)); }

}  // namespace foothold
