// Synthetic point neighborhoods sampled from a known patch, for the fitting tests.
#pragma once

#include <random>
#include <vector>

#include <Eigen/Core>

#include "foothold/patch/patch.h"

namespace foothold::test {

/// Depth-sensor-like noise along the ray from the viewpoint, growing with the range rho (m):
/// sigma = min(max_m, base_m + quadratic_per_m * rho^2) (m), a structured-light sensor's shape.
struct DepthNoise {
  double base_m = 0.001;
  double quadratic_per_m = 0.001;
  double max_m = 0.003;
};

/// No noise at all.
inline DepthNoise NoNoise() { return {0.0, 0.0, 0.0}; }

/// `n` points with u uniform in the patch boundary (SampleBoundaryUniform), on the surface
/// z = zl(u), in the world by the patch pose, each moved along its ray from `viewpoint_W` by
/// Gaussian noise of the range-dependent sigma.
std::vector<Eigen::Vector3d> SampleDepthCloud(const Patch& patch, int n,
                                              const Eigen::Vector3d& viewpoint_W,
                                              const DepthNoise& noise, std::mt19937_64& rng);

/// A rotation whose z axis makes an angle of at most `max_tilt_rad` with `axis_W` (tilt uniform
/// in [0, max_tilt_rad] in a uniform direction) and whose spin about it is uniform.
Eigen::Matrix3d RandomRotationAbout(const Eigen::Vector3d& axis_W, double max_tilt_rad,
                                    std::mt19937_64& rng);

/// A patch seen by a sensor at the origin: its apex at `range_m` along the unit `direction_W`,
/// its normal within `max_tilt_rad` of pointing back at the sensor, random spin.
Patch PatchInView(SurfaceType surface, const Eigen::Vector2d& k, const Boundary& boundary,
                  const Eigen::Vector3d& direction_W, double range_m, double max_tilt_rad,
                  std::mt19937_64& rng);

}  // namespace foothold::test
