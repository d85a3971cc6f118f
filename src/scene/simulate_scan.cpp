#include "foothold/scene/simulate_scan.h"

#include <cmath>
#include <limits>

#include "scene/pixel_random.h"

namespace foothold {
namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

/// Steps 2 and 3 of the depth model: the measured depth (m), or NaN when quantization leaves
/// no positive disparity.
double MeasureDepth(const DepthNoiseModel& model, double true_depth_m,
                    internal::PixelRandom& random) {
  double depth = true_depth_m + model.Sigma(true_depth_m) * random.Normal();
  if (model.subpixel_steps > 0) {
    const double fb = model.disparity_focal_px * model.baseline_m;
    if (!(depth > 0.0)) return std::numeric_limits<double>::quiet_NaN();
    const double steps = std::round(fb / depth * model.subpixel_steps);
    if (!(steps > 0.0)) return std::numeric_limits<double>::quiet_NaN();
    depth = fb * model.subpixel_steps / steps;
  }
  return depth;
}

}  // namespace

SimulatedScan SimulateScan(const Terrain& terrain, const DepthCamera& camera, std::uint64_t seed) {
  const CameraIntrinsics& K = camera.intrinsics;
  const DepthNoiseModel& model = camera.noise;
  K.Validate();
  model.Validate();
  const Pose& X_WC = camera.X_WC;
  const std::size_t count = static_cast<std::size_t>(K.width) * K.height;

  SimulatedScan scan;
  PointCloud& cloud = scan.cloud;
  cloud.width = static_cast<std::uint32_t>(K.width);
  cloud.height = static_cast<std::uint32_t>(K.height);
  cloud.points.assign(count, Eigen::Vector3f::Constant(kNaN));
  cloud.sensor_origin = X_WC.t();
  cloud.sensor_orientation = Eigen::Quaterniond(X_WC.R());
  cloud.has_viewpoint = true;
  cloud.fields = {{"x", 'F', 4, 1}, {"y", 'F', 4, 1}, {"z", 'F', 4, 1}};
  scan.element.assign(count, -1);
  scan.normal_W.assign(count, Eigen::Vector3f::Zero());
  scan.true_point_W.assign(count, Eigen::Vector3f::Constant(kNaN));
  scan.status.assign(count, ReturnStatus::kNoHit);

  const double cos_max_incidence = std::cos(model.max_incidence_rad);
  const Eigen::Vector3d projector_W = X_WC.ToWorld(Eigen::Vector3d(model.baseline_m, 0.0, 0.0));
  for (int row = 0; row < K.height; ++row) {
    for (int col = 0; col < K.width; ++col) {
      const std::size_t index = static_cast<std::size_t>(row) * K.width + col;
      // d_C has z = 1, so the ray parameter of a hit is its depth.
      const Ray ray{X_WC.t(), X_WC.DirectionToWorld(K.PixelRay(col, row))};
      const std::optional<TerrainHit> hit = terrain.Intersect(ray);
      if (!hit) continue;
      const double true_depth = hit->hit.t;
      scan.element[index] = hit->element;
      scan.normal_W[index] = hit->hit.normal_W.cast<float>();
      scan.true_point_W[index] = hit->hit.point_W.cast<float>();

      internal::PixelRandom random(seed, index);
      const double dropout_draw = random.Uniform();
      const double cos_incidence =
          std::abs(hit->hit.normal_W.dot(ray.direction_W)) / ray.direction_W.norm();
      ReturnStatus& status = scan.status[index];
      if (cos_incidence < cos_max_incidence) {
        status = ReturnStatus::kGrazing;
        continue;
      }
      if (model.projector_shadows) {
        // Anything between the projector and the point (t in (0, 1)) casts a shadow; the end
        // is kept clear of the point's own surface by a relative margin.
        const Ray to_point{projector_W, hit->hit.point_W - projector_W};
        if (terrain.Intersect(to_point, 1e-9, 1.0 - 1e-7)) {
          status = ReturnStatus::kShadow;
          continue;
        }
      }
      if (dropout_draw < model.dropout_rate) {
        status = ReturnStatus::kDropout;
        continue;
      }
      const double depth = MeasureDepth(model, true_depth, random);
      if (!(depth >= model.min_depth_m && depth <= model.max_depth_m)) {
        status = ReturnStatus::kOutOfRange;
        continue;
      }
      status = ReturnStatus::kValid;
      cloud.points[index] = X_WC.ToWorld(depth * K.PixelRay(col, row)).cast<float>();
    }
  }
  return scan;
}

}  // namespace foothold
