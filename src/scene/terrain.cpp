#include "foothold/scene/terrain.h"

#include <cmath>
#include <numbers>
#include <utility>

#include "foothold/common/error.h"
#include "foothold/geometry/so3.h"
#include "scene/quadratic.h"

namespace foothold {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

Pose YawPose(double yaw_rad, const Eigen::Vector3d& t_W) {
  return Pose(Eigen::Vector3d(0.0, 0.0, yaw_rad), t_W);
}

}  // namespace

void Terrain::Add(std::string label, Primitive shape) {
  elements_.push_back({std::move(label), std::move(shape)});
}

std::optional<TerrainHit> Terrain::Intersect(const Ray& ray, double t_min, double t_max) const {
  internal::RequireValidRay(ray);
  std::optional<TerrainHit> nearest;
  for (std::size_t i = 0; i < elements_.size(); ++i) {
    const std::optional<RayHit> hit = foothold::Intersect(elements_[i].shape, ray, t_min);
    if (hit && hit->t < t_max && (!nearest || hit->t < nearest->hit.t)) {
      nearest = TerrainHit{*hit, static_cast<int>(i)};
    }
  }
  return nearest;
}

Terrain DefaultTerrain() {
  Terrain terrain;
  const ParaboloidBowl bowl(Eigen::Vector2d(1.00, 0.40), 0.0, 0.25, 0.06);
  terrain.Add("ground", GroundPlane(0.0, {Disc{bowl.center_xy(), bowl.radius_m()}}));
  terrain.Add("bowl", bowl);

  // A staircase on the right: boxes standing on the ground (centre at half their height),
  // each deeper one higher, turned 10 degrees about z.
  const double stair_yaw = 10.0 * kDegree;
  const Eigen::Matrix3d R_stair = Exp(Eigen::Vector3d(0.0, 0.0, stair_yaw));
  const Eigen::Vector3d stair_origin(1.05, -0.62, 0.0);
  for (int i = 0; i < 3; ++i) {
    const double height = 0.08 * (i + 1);
    const double x_start = 0.25 * i;  // along the stair's x from stair_origin
    const double x_end = 0.80;
    const Eigen::Vector3d center_S(0.5 * (x_start + x_end), 0.0, 0.5 * height);
    terrain.Add("step " + std::to_string(i + 1),
                Box(YawPose(stair_yaw, stair_origin + R_stair * center_S),
                    Eigen::Vector3d(0.5 * (x_end - x_start), 0.25, 0.5 * height)));
  }

  // A slope: a slab pitched 15 degrees so that its top face rises with x, half buried.
  {
    const double pitch = 15.0 * kDegree;
    const Eigen::Vector3d half(0.32, 0.28, 0.05);
    // Rotating by -pitch about y tilts the slab's +x end up. Its top face's lower edge lies on
    // the ground at x = 1.55.
    const Eigen::Matrix3d R = Exp(Eigen::Vector3d(0.0, -pitch, 0.0));
    const Eigen::Vector3d low_edge_S(-half.x(), 0.0, half.z());  // middle of the top's low edge
    const Eigen::Vector3d low_edge_W(1.55, 0.55, 0.0);
    terrain.Add("slope", Box(Pose::FromRotation(R, low_edge_W - R * low_edge_S), half));
  }

  // A ridge: a cylinder lying on the ground, its axis (local x) in the ground plane.
  terrain.Add("ridge",
              Cylinder(YawPose(90.0 * kDegree + 30.0 * kDegree, Eigen::Vector3d(0.62, 0.05, 0.0)),
                       0.07, 0.35));

  // Rocks: balls and ellipsoids sunk into the ground, their visible parts caps.
  terrain.Add("rock 1", Ellipsoid(YawPose(0.0, Eigen::Vector3d(1.40, 0.02, -0.04)),
                                  Eigen::Vector3d(0.10, 0.10, 0.10)));
  terrain.Add("rock 2", Ellipsoid(YawPose(0.4, Eigen::Vector3d(0.80, -0.48, -0.01)),
                                  Eigen::Vector3d(0.12, 0.08, 0.06)));
  terrain.Add("rock 3", Ellipsoid(YawPose(0.0, Eigen::Vector3d(0.55, 0.48, -0.02)),
                                  Eigen::Vector3d(0.06, 0.06, 0.06)));
  terrain.Add("rock 4", Ellipsoid(YawPose(-0.3, Eigen::Vector3d(1.80, -0.05, -0.02)),
                                  Eigen::Vector3d(0.09, 0.14, 0.07)));
  terrain.Add("rock 5", Ellipsoid(YawPose(0.0, Eigen::Vector3d(1.10, -0.12, 0.0)),
                                  Eigen::Vector3d(0.04, 0.04, 0.04)));
  terrain.Add("rock 6", Ellipsoid(YawPose(0.9, Eigen::Vector3d(2.15, 0.10, -0.03)),
                                  Eigen::Vector3d(0.13, 0.09, 0.07)));
  return terrain;
}

}  // namespace foothold
