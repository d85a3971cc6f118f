// A simulated pinhole depth camera for tests and benchmarks (header-only, so that benchmarks
// can include it without linking the test support library).
//
// The camera looks along +z of its optical frame (x right, y down) from the origin. Pixel
// (col, row) casts the ray d = ((col - cx)/fx, (row - cy)/fy, 1); the nearest hit t > 0 on the
// scene's planes and spheres gives the point t d (so z = t is the depth), optionally moved by
// Gaussian noise along the ray, which keeps it on the pixel's ray. Misses, points beyond
// max_range_m and random "holes" are NaN.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "foothold/cloud/point_cloud.h"

namespace foothold::test {

struct SimCamera {
  int width = 640;
  int height = 480;
  double fx = 525.0;
  double fy = 525.0;
  double cx = 319.5;
  double cy = 239.5;
};

/// The plane n . p = offset (n unit, in the optical frame).
struct SimPlane {
  Eigen::Vector3d n;
  double offset;
};

struct SimSphere {
  Eigen::Vector3d center;
  double radius;
};

struct SimScene {
  std::vector<SimPlane> planes;
  std::vector<SimSphere> spheres;
  double max_range_m = 8.0;
};

/// A floor 0.8 m below a camera pitched 35 degrees down, a back wall, three balls on the floor.
inline SimScene DefaultScene() {
  const double pitch = 35.0 * M_PI / 180.0;
  const Eigen::Vector3d up(0.0, -std::cos(pitch), -std::sin(pitch));      // world up, optical frame
  const Eigen::Vector3d forward(0.0, -std::sin(pitch), std::cos(pitch));  // level heading
  SimScene s;
  s.planes.push_back({up, -0.8});        // floor: up . p = -0.8
  s.planes.push_back({-forward, -3.0});  // wall 3 m ahead
  for (const Eigen::Vector3d& at : {Eigen::Vector3d(0.0, 0.0, 1.2), Eigen::Vector3d(-0.4, 0.0, 1.7),
                                    Eigen::Vector3d(0.35, 0.0, 0.9)}) {
    const double radius = 0.12 + 0.05 * at.x();
    // at = (lateral, -, distance ahead) on the floor; place the centre radius above it.
    const Eigen::Vector3d right(1.0, 0.0, 0.0);
    const Eigen::Vector3d foot = -0.8 * up + at.x() * right + at.z() * forward;
    s.spheres.push_back({foot + radius * up, radius});
  }
  return s;
}

/// Renders `scene`; `hole_fraction` of the pixels, and a 40 x 30 block, are NaN; `noise_m` is the
/// standard deviation of the along-ray noise (m). Deterministic for a given `seed`.
inline PointCloud RenderDepth(const SimCamera& cam, const SimScene& scene, double hole_fraction,
                              double noise_m, std::uint64_t seed) {
  PointCloud cloud;
  cloud.width = static_cast<std::uint32_t>(cam.width);
  cloud.height = static_cast<std::uint32_t>(cam.height);
  cloud.points.resize(static_cast<std::size_t>(cam.width) * static_cast<std::size_t>(cam.height));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::normal_distribution<double> normal(0.0, 1.0);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int row = 0; row < cam.height; ++row) {
    for (int col = 0; col < cam.width; ++col) {
      const Eigen::Vector3d d((col - cam.cx) / cam.fx, (row - cam.cy) / cam.fy, 1.0);
      double t_best = std::numeric_limits<double>::infinity();
      for (const SimPlane& p : scene.planes) {
        const double nd = p.n.dot(d);
        if (nd != 0.0) {
          const double t = p.offset / nd;
          if (t > 0.0 && t < t_best) t_best = t;
        }
      }
      for (const SimSphere& s : scene.spheres) {
        // |t d - c|^2 = r^2: (d.d) t^2 - 2 (d.c) t + c.c - r^2 = 0; the nearer root.
        const double a = d.squaredNorm();
        const double b = d.dot(s.center);
        const double disc = b * b - a * (s.center.squaredNorm() - s.radius * s.radius);
        if (disc >= 0.0) {
          const double t = (b - std::sqrt(disc)) / a;
          if (t > 0.0 && t < t_best) t_best = t;
        }
      }
      const double hole = uniform(rng);
      const double jitter = normal(rng);
      const bool in_block = col >= 400 && col < 440 && row >= 100 && row < 130;
      Eigen::Vector3f& out = cloud.points[static_cast<std::size_t>(row) * cam.width + col];
      if (!std::isfinite(t_best) || t_best * d.norm() > scene.max_range_m || hole < hole_fraction ||
          in_block) {
        out = Eigen::Vector3f::Constant(nan);
      } else {
        out = ((t_best + noise_m * jitter) * d).cast<float>();
      }
    }
  }
  return cloud;
}

/// `cloud` with every point moved by X (rotation R, then translation t); NaN stays NaN.
inline PointCloud TransformCloud(const PointCloud& cloud, const Eigen::Matrix3d& R,
                                 const Eigen::Vector3d& t) {
  PointCloud out = cloud;
  for (Eigen::Vector3f& p : out.points) p = (R * p.cast<double>() + t).cast<float>();
  return out;
}

}  // namespace foothold::test
