// The ground frame G of an up direction: the plane through the world origin orthogonal to up,
// with ground coordinates g = (p_W . e1, p_W . e2) and heights h = p_W . up for a fixed
// right-handed basis (e1, e2, up): e1 the world axis least aligned with up, made orthogonal to
// it. The patch map's cells (patch_map.h) and the footstep planner both work in it. For a z-up
// world, g = (x, y), h = z and a yaw is measured from +x toward +y.
#pragma once

#include <Eigen/Core>

namespace foothold {

class GroundFrame {
 public:
  /// @throws std::invalid_argument unless up_W is finite and nonzero (it is normalized).
  explicit GroundFrame(const Eigen::Vector3d& up_W);

  const Eigen::Vector3d& up_W() const { return up_W_; }
  const Eigen::Vector3d& e1_W() const { return e1_W_; }
  const Eigen::Vector3d& e2_W() const { return e2_W_; }

  Eigen::Vector2d Ground(const Eigen::Vector3d& p_W) const {
    return {p_W.dot(e1_W_), p_W.dot(e2_W_)};
  }
  double Height(const Eigen::Vector3d& p_W) const { return p_W.dot(up_W_); }
  /// The point of W with ground coordinates g_G and height h_m.
  Eigen::Vector3d Point(const Eigen::Vector2d& g_G, double h_m) const {
    return g_G.x() * e1_W_ + g_G.y() * e2_W_ + h_m * up_W_;
  }
  /// The unit ground direction of yaw_rad (from e1 toward e2), in W.
  Eigen::Vector3d Heading(double yaw_rad) const;
  /// The yaw (rad, in (-pi, pi]) of a direction's ground projection; 0 for a vertical one.
  double Yaw(const Eigen::Vector3d& v_W) const;

 private:
  Eigen::Vector3d up_W_, e1_W_, e2_W_;
};

}  // namespace foothold
