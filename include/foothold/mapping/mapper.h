// The multi-frame mapper: a world patch map grown from a sequence of clouds, each with the pose
// of its sensor (paper Sec. I: the patch map follows the robot's motion).
//
// Each Add(cloud_S, X_WS) moves the cloud into the world W (TransformCloud), runs the pipeline on
// it there (pipeline.h; up = the world's up, normals to the frame's sensor) and fuses the frame's
// footholds into the map, in the frame's seed order:
//  1. seen again: the map footholds of the same surface (mapper_options.h) whose centres are
//     within merge_distance_m of the new one's (or in its cell) are the same foothold: the new
//     one replaces them all when it is better than each (the smaller noise sigma, then the
//     higher score) and may take its cell, else they stay; so no two footholds of one surface
//     are ever within merge_distance_m of each other (a frame's own included);
//  2. otherwise the frame's foothold goes to its cell: an empty cell takes it; a cell holding a
//     foothold of another surface takes it when the frame shows the old one changed (below) or
//     it scores higher, and keeps the old one otherwise;
//  3. changed: every map foothold the frame did not see again is judged against the frame's
//     points over its sole; when the frame saw it (min_seen_points) and something stands on it
//     (max_obstacle_points above the sole plane) or too few of the points lie on that plane
//     (min_consistent_share), it leaves the map;
//  4. the rolling region: footholds farther than region_radius_m (ground distance) from the
//     sensor leave the map.
// Up: the pipeline options' up_W when given (W's up). Otherwise EstimateUp on the first frame in
// its own sensor frame (where its camera-frame rules apply), carried into W by that frame's
// rotation, and kept for every later frame: one ground plane for the whole map.
// The result depends only on the frames, their poses and the options (not on the thread count,
// nor on where AnalyzeFrame ran). A Mapper is not safe to use from two threads at once (map()
// fills a cache); AnalyzeFrame is, on any number of frames in parallel.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "foothold/cloud/point_cloud.h"
#include "foothold/contact/foot.h"
#include "foothold/geometry/pose.h"
#include "foothold/map/map_patch.h"
#include "foothold/map/patch_map.h"
#include "foothold/mapping/mapper_options.h"
#include "foothold/pipeline/gravity.h"
#include "foothold/pipeline/pipeline.h"

namespace foothold {

/// What one frame did to the map.
struct MapUpdate {
  std::size_t frame = 0;      ///< The frame's index (0 for the first Add).
  std::size_t seeds = 0;      ///< Seeds the frame's pipeline tried.
  std::size_t footholds = 0;  ///< Footholds in the frame's own map (one per cell).
  std::size_t added = 0;      ///< Of those, put into an empty cell.
  std::size_t merged = 0;     ///< The same foothold as one in the map: one of the two kept.
  std::size_t replaced = 0;   ///< Put into a cell in place of another surface's foothold.
  std::size_t outranked = 0;  ///< Not kept: the cell's foothold of another surface stays.
  std::size_t changed = 0;    ///< Map footholds the frame showed changed, removed.
  std::size_t evicted = 0;    ///< Map footholds that left the rolling region.
  std::size_t map_size = 0;   ///< Footholds in the map after the frame.
  /// Pose check: the median signed distance (m) from the map's sole planes to the frame's
  /// footholds of the same surface nearby (within the cell size on the ground, normals within
  /// same_surface_angle_deg), over `offset_samples` pairs; NaN without pairs. Near 0 when the
  /// pose is right; a pose error of the frame shows as an offset.
  double surface_offset_m = std::numeric_limits<double>::quiet_NaN();
  std::size_t offset_samples = 0;
  /// Whether, over at least 10 pairs, |surface_offset_m| exceeds the pose error budget, the
  /// median over the pairs of pose_error_m + pose_error_rad * range + 2 sqrt(sigma_a^2 +
  /// sigma_b^2) (mapper_options.h): the frame's pose is likely off by more than the options
  /// allow, and `warning` says so in words (empty otherwise).
  bool pose_suspect = false;
  std::string warning;
  /// The frame's pipeline timings and the fusion's (s, wall clock).
  PipelineTimings pipeline_timings;
  double transform_s = 0.0;
  double fusion_s = 0.0;
};

/// One frame analysed for the map (the pipeline's part of Mapper::Add): what the fusion needs of
/// it, and nothing of the mapper's state, so frames can be analysed anywhere (threads,
/// processes, machines: docs/mapping.md) and fused in order, with the same map as Add's.
struct FrameAnalysis {
  /// The frame's own map, in W, in its order (one foothold per cell).
  std::vector<MapPatch> footholds;
  /// The frame's points the fusion judges map footholds with: every s-th valid point in W
  /// (s = ceil(valid / max_judge_points)) within the region's box about the sensor.
  std::vector<Eigen::Vector3f> judge_points_W;
  /// The sensor position (m, W).
  Eigen::Vector3d sensor_W = Eigen::Vector3d::Zero();
  /// The pipeline's noise model for the frame: sigma(p) = floor + quadratic |p - sensor|^2.
  double noise_floor_m = 0.0;
  double noise_quadratic_per_m = 0.0;
  /// The world's up the frame was analysed with, the pipeline's radius and the map's cell size.
  Eigen::Vector3d up_W = Eigen::Vector3d::UnitZ();
  double radius_m = 0.0;
  double cell_size_m = 0.0;
  std::size_t seeds = 0;
  PipelineTimings pipeline_timings;
  double transform_s = 0.0;
};

/// The world's up for a map whose first frame is cloud_S at X_WS (see the file comment): the
/// options' up_W when given, else EstimateUp on the frame in S carried into W.
/// @throws std::invalid_argument if the cloud breaks ValidatePointCloud.
UpEstimate MapperWorldUp(const PointCloud& cloud_S, const Pose& X_WS, const MapperOptions& options);

/// The pipeline's part of Mapper::Add for one frame, with the world's up `up_W` (MapperWorldUp
/// of the first frame).
/// @throws std::invalid_argument if the options are invalid, up_W is not finite and nonzero, or
///     the cloud breaks ValidatePointCloud.
FrameAnalysis AnalyzeFrame(const PointCloud& cloud_S, const Pose& X_WS, const Foot& foot,
                           const MapperOptions& options, const Eigen::Vector3d& up_W);

class Mapper {
 public:
  /// `foot` is copied (by its text form). @throws std::invalid_argument as options.Validate().
  Mapper(const Foot& foot, const MapperOptions& options);
  ~Mapper();
  Mapper(const Mapper&) = delete;
  Mapper& operator=(const Mapper&) = delete;
  Mapper(Mapper&&) noexcept;
  Mapper& operator=(Mapper&&) noexcept;

  /// Adds one frame: `cloud_S` in its sensor frame S (its viewpoint, if any, the sensor's pose in
  /// S), X_WS the pose of S in the world.
  /// @throws std::invalid_argument if the cloud breaks ValidatePointCloud.
  MapUpdate Add(const PointCloud& cloud_S, const Pose& X_WS);

  /// The fusion's part of Add, on a frame analysed elsewhere: Add(cloud, X) is
  /// Fuse(AnalyzeFrame(cloud, X, foot(), options(), up)) with up = MapperWorldUp of the first
  /// frame. The first fused frame sets the map's up from analysis.up_W (its UpEstimate is kGiven
  /// unless set_up() gave the estimate).
  /// @throws std::invalid_argument if the analysis's up, radius or cell size differ from the
  ///     map's (a frame analysed with other options), or its cell size is not > 0.
  MapUpdate Fuse(const FrameAnalysis& analysis);

  /// Sets how the map's up was found (before the first frame; Add does it itself).
  /// @throws std::logic_error after the first frame.
  void set_up(const UpEstimate& up);

  /// The map now: the footholds in the order of the cells' first filling, each with "frame"
  /// (the index of the frame its observation came from) and "observations" (how many frames
  /// saw it) in its extra fields. Rebuilt on the first call after an Add.
  /// @throws std::logic_error before the first Add (there is no up, hence no ground plane yet).
  const PatchMap& map() const;

  /// Frames added.
  std::size_t frames() const { return frames_; }
  /// The up of the map and how it was found (meaningful after the first Add).
  const UpEstimate& up() const { return up_; }
  /// The map's cell size and the pipeline's neighborhood radius (m; after the first Add).
  double cell_size_m() const { return cell_size_m_; }
  double radius_m() const { return radius_m_; }
  const MapperOptions& options() const { return options_; }
  const Foot& foot() const { return *foot_; }
  /// The latest sensor position (m, W).
  const Eigen::Vector3d& sensor_W() const { return sensor_W_; }

 private:
  struct Entry;
  struct Store;
  class Fusion;

  std::unique_ptr<Foot> foot_;
  MapperOptions options_;
  std::size_t frames_ = 0;
  UpEstimate up_;
  bool up_set_ = false;
  double cell_size_m_ = 0.0;
  double radius_m_ = 0.0;
  Eigen::Vector3d sensor_W_ = Eigen::Vector3d::Zero();
  std::unique_ptr<Store> store_;
};

}  // namespace foothold
