// Options of the multi-frame mapper (mapper.h): the pipeline each frame runs, and the rules that
// fuse a frame's footholds into the world map. Every length is in metres, every angle in degrees.
#pragma once

#include <cstddef>

#include "foothold/pipeline/pipeline_options.h"

namespace foothold {

struct MapperOptions {
  /// The pipeline that each frame runs, on the frame moved into the world W. Its up_W is the
  /// world's up (absent: found on the first frame, see mapper.h); seed_points_W must be empty
  /// and viewpoint_W absent (each frame seeds itself and looks from its own sensor pose).
  PipelineOptions pipeline;

  /// The map keeps the footholds within this ground distance of the latest sensor position (a
  /// disc about the sensor's foot on the ground plane), so that its size stays bounded over a
  /// long walk: at most about pi (region_radius_m / cell_size)^2 cells. > 0; infinity keeps all.
  double region_radius_m = 5.0;

  // ---- One surface seen twice ----
  /// Two footholds are of one surface when their sole normals are at most same_surface_angle_deg
  /// apart, in (0, 90), and each sole centre lies within the tolerance
  ///   tol = surface_sigmas sqrt(sigma_a^2 + sigma_b^2) + pose_error_m + pose_error_rad * range
  /// of the other's sole plane: sigma the sensor's noise at each (SeedResult::noise_sigma_m),
  /// range the newer foothold's distance to its sensor, and pose_error the error the frame
  /// poses may carry (a rotation error of theta moves a surface at range rho by about
  /// theta rho). surface_sigmas > 0, pose_error_m >= 0, pose_error_deg in [0, 10].
  double same_surface_angle_deg = 10.0;
  double surface_sigmas = 3.0;
  double pose_error_m = 0.01;
  double pose_error_deg = 1.0;
  /// A new foothold of the same surface as a map foothold whose centre is within this ground
  /// distance of it (in its cell or the next ones) is the same foothold seen again: one of the
  /// two is kept, the one with the smaller noise sigma (sigmas within 10 % count as equal; then
  /// the higher score). >= 0; 0: half the map's cell size.
  double merge_distance_m = 0.0;

  // ---- Change ----
  /// A frame judges a map foothold when at least min_seen_points of its points (taken every
  /// s-th, s = ceil(valid / max_judge_points)) lie over the foothold's sole (inside the foot's
  /// footprint outline at the contact pose), >= 1. It shows the foothold changed when more than
  /// max_obstacle_points of them lie more than the tolerance tol above the sole plane (something
  /// now stands on it), or fewer than min_consistent_share of them, in [0, 1), lie within tol of
  /// it (the surface moved or was taken away). A changed foothold leaves the map (its cell takes
  /// the frame's foothold, if any).
  std::size_t min_seen_points = 10;
  std::size_t max_obstacle_points = 5;
  double min_consistent_share = 0.2;
  std::size_t max_judge_points = 60000;

  /// @throws std::invalid_argument naming the option, its value and the rule it breaks (the
  ///     pipeline's as PipelineOptions::Validate, prefixed "pipeline.").
  void Validate() const;
};

}  // namespace foothold
