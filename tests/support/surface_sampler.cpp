#include "support/surface_sampler.h"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "foothold/patch/sampling.h"

namespace foothold::test {

std::vector<Eigen::Vector3d> SampleDepthCloud(const Patch& patch, int n,
                                              const Eigen::Vector3d& viewpoint_W,
                                              const DepthNoise& noise, std::mt19937_64& rng) {
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<std::size_t>(n));
  for (const Eigen::Vector2d& u : SampleBoundaryUniform(patch.boundary(), n, rng)) {
    const Eigen::Vector3d p = patch.SurfacePointWorld(u);
    const Eigen::Vector3d ray = p - viewpoint_W;
    const double range = ray.norm();
    const double sigma =
        std::min(noise.max_m, noise.base_m + noise.quadratic_per_m * range * range);
    const double e = gauss(rng);
    points.push_back(range > 0.0 ? Eigen::Vector3d(p + (sigma * e / range) * ray) : p);
  }
  return points;
}

Eigen::Matrix3d RandomRotationAbout(const Eigen::Vector3d& axis_W, double max_tilt_rad,
                                    std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Eigen::Matrix3d to_axis =
      Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis_W.normalized())
          .toRotationMatrix();
  const double phi = 2.0 * M_PI * u(rng);
  const double tilt = max_tilt_rad * u(rng);
  const double spin = 2.0 * M_PI * u(rng);
  const Eigen::Matrix3d T(
      Eigen::AngleAxisd(tilt, Eigen::Vector3d(std::cos(phi), std::sin(phi), 0.0)));
  const Eigen::Matrix3d S(Eigen::AngleAxisd(spin, Eigen::Vector3d::UnitZ()));
  return to_axis * T * S;
}

Patch PatchInView(SurfaceType surface, const Eigen::Vector2d& k, const Boundary& boundary,
                  const Eigen::Vector3d& direction_W, double range_m, double max_tilt_rad,
                  std::mt19937_64& rng) {
  const Eigen::Vector3d d = direction_W.normalized();
  const Eigen::Matrix3d R = RandomRotationAbout(-d, max_tilt_rad, rng);
  return Patch(surface, k, boundary, Pose::FromRotation(R, range_m * d));
}

}  // namespace foothold::test
