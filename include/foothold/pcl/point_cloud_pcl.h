// Interoperability with PCL (the Point Cloud Library): pcl::PointCloud<pcl::PointXYZ> to and from
// foothold::PointCloud, a patch fit straight from a PCL cloud and indices, fits at seed indices,
// and the whole pipeline on a PCL cloud.
//
// Header-only and optional: the foothold library itself never depends on PCL; this header
// compiles where PCL's headers are available (include <pcl/point_cloud.h>, <pcl/point_types.h>;
// no PCL library needs to be linked). Both clouds store float xyz in meters in the same row-major
// grid (index = row * width + col), so the conversion copies the points bit for bit: NaN (invalid)
// points are kept and the organization is unchanged.
//
// Viewpoint. PCL always carries a sensor pose (sensor_origin_, a 4-vector whose first three
// entries are the origin in the cloud's frame, m, and sensor_orientation_) and has no flag for
// "none given"; foothold's PointCloud has has_viewpoint. FromPcl copies the pose and sets
// has_viewpoint when it differs from PCL's default (origin 0, identity orientation), which is
// also what pcl::io::loadPCDFile gives for a file without a VIEWPOINT line. ToPcl copies the
// pose (the default one when the cloud has none).
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/types.h>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "foothold/cloud/point_cloud.h"
#include "foothold/common/error.h"
#include "foothold/contact/foot.h"
#include "foothold/fitting/fit_options.h"
#include "foothold/fitting/neighborhood.h"
#include "foothold/fitting/patch_fit.h"
#include "foothold/fitting/seed_fit.h"
#include "foothold/pipeline/pipeline.h"
#include "foothold/pipeline/pipeline_options.h"

namespace foothold {

/// The foothold cloud of a PCL cloud: points bit for bit (NaN kept), width and height (an
/// organized PCL cloud, height > 1, stays organized), the viewpoint as described above, fields
/// x y z (float, 4 bytes), no colour.
/// @throws std::invalid_argument if points.size() != width * height (a PCL cloud whose grid was
///     not kept up to date) or the viewpoint is not finite.
inline PointCloud FromPcl(const pcl::PointCloud<pcl::PointXYZ>& cloud_pcl) {
  const std::size_t size = cloud_pcl.points.size();
  RequireValue(static_cast<std::size_t>(cloud_pcl.width) * cloud_pcl.height == size,
               "pcl::PointCloud.width * height",
               std::to_string(cloud_pcl.width) + " * " + std::to_string(cloud_pcl.height),
               "must equal points.size() = " + std::to_string(size));
  PointCloud cloud;
  cloud.points.resize(size);
  for (std::size_t i = 0; i < size; ++i) {
    const pcl::PointXYZ& p = cloud_pcl.points[i];
    cloud.points[i] = Eigen::Vector3f(p.x, p.y, p.z);
  }
  cloud.width = cloud_pcl.width;
  cloud.height = cloud_pcl.height;
  cloud.sensor_origin = cloud_pcl.sensor_origin_.head<3>().cast<double>();
  cloud.sensor_orientation = cloud_pcl.sensor_orientation_.cast<double>().normalized();
  RequireValue(cloud.sensor_origin.allFinite() && cloud.sensor_orientation.coeffs().allFinite(),
               "pcl::PointCloud.sensor_origin_/sensor_orientation_", "not finite",
               "the viewpoint must be finite with a nonzero quaternion");
  cloud.has_viewpoint =
      !cloud.sensor_origin.isZero(0.0) ||
      !cloud.sensor_orientation.coeffs().isApprox(Eigen::Quaterniond::Identity().coeffs(), 0.0);
  cloud.fields = {{"x", 'F', 4, 1}, {"y", 'F', 4, 1}, {"z", 'F', 4, 1}};
  return cloud;
}

/// The PCL cloud of a foothold cloud: points bit for bit (NaN kept), width and height, the
/// viewpoint (sensor_origin_ = (origin, 0)), is_dense = whether every point is valid. Colour and
/// the source fields are not carried (pcl::PointXYZ has none).
/// @throws std::invalid_argument if the cloud breaks ValidatePointCloud.
inline pcl::PointCloud<pcl::PointXYZ> ToPcl(const PointCloud& cloud) {
  ValidatePointCloud(cloud);
  pcl::PointCloud<pcl::PointXYZ> cloud_pcl;
  cloud_pcl.points.resize(cloud.size());
  bool dense = true;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const Eigen::Vector3f& p = cloud.points[i];
    cloud_pcl.points[i] = pcl::PointXYZ(p.x(), p.y(), p.z());
    dense = dense && IsValidPoint(p);
  }
  cloud_pcl.width = cloud.width;
  cloud_pcl.height = cloud.height;
  cloud_pcl.is_dense = dense;
  cloud_pcl.sensor_origin_ << cloud.sensor_origin.cast<float>(), 0.0f;
  cloud_pcl.sensor_orientation_ = cloud.sensor_orientation.cast<float>();
  return cloud_pcl;
}

/// The points of `cloud_pcl` at `indices`, in that order, as doubles (m, the cloud's frame);
/// invalid (NaN) points included.
/// @throws std::invalid_argument naming the index for one outside [0, points.size()).
inline std::vector<Eigen::Vector3d> GatherPoints(const pcl::PointCloud<pcl::PointXYZ>& cloud_pcl,
                                                 const pcl::Indices& indices) {
  std::vector<Eigen::Vector3d> points_W;
  points_W.reserve(indices.size());
  const auto size = static_cast<std::int64_t>(cloud_pcl.points.size());
  for (std::size_t i = 0; i < indices.size(); ++i) {
    const auto index = static_cast<std::int64_t>(indices[i]);
    RequireValue(index >= 0 && index < size, "indices[" + std::to_string(i) + "]", index,
                 "must be a point of the cloud, in [0, " + std::to_string(size) + ")");
    const pcl::PointXYZ& p = cloud_pcl.points[static_cast<std::size_t>(index)];
    points_W.emplace_back(p.x, p.y, p.z);
  }
  return points_W;
}

/// FitPatch (patch_fit.h) on the points of `cloud_pcl` at `indices` (e.g. from a pcl::KdTree
/// radius search). Invalid points are treated as FitPatch treats them (FitOptions::
/// drop_non_finite). options.viewpoint_W is used as given: to orient the patch toward the
/// sensor, set it from cloud_pcl.sensor_origin_.
/// @throws std::invalid_argument for an index out of range or invalid options.
inline PatchFit FitPatch(const pcl::PointCloud<pcl::PointXYZ>& cloud_pcl,
                         const pcl::Indices& indices, const FitOptions& options = {}) {
  const std::vector<Eigen::Vector3d> points_W = GatherPoints(cloud_pcl, indices);
  return FitPatch(points_W, options);
}

/// FitAtSeeds (seed_fit.h) on a PCL cloud at the points `seed_indices` (e.g. from a PCL keypoint
/// detector), in that order: FromPcl(cloud_pcl), a NeighborhoodIndex over it (the image window on
/// an organized pinhole cloud, else a k-d tree), and FitAtSeeds at the seed points. For many
/// calls on one cloud, convert it and build the index once instead. options.fit.viewpoint_W is
/// used as given (set it from cloud_pcl.sensor_origin_).
/// @throws std::invalid_argument for a cloud FromPcl rejects, a seed index out of range, a seed
///     at an invalid (NaN) point, or invalid options (as FitAtSeeds).
inline std::vector<SeedFit> FitAtSeeds(const pcl::PointCloud<pcl::PointXYZ>& cloud_pcl,
                                       const pcl::Indices& seed_indices,
                                       const SeedFitOptions& options) {
  const PointCloud cloud = FromPcl(cloud_pcl);
  const std::vector<Eigen::Vector3d> seeds_W = GatherPoints(cloud_pcl, seed_indices);
  const NeighborhoodIndex index(cloud);
  return FitAtSeeds(cloud, index, seeds_W, options);
}

/// RunPipeline (pipeline.h) on a PCL cloud: FromPcl(cloud_pcl), then RunPipeline, so the result
/// is that of the foothold cloud with the same points, bit for bit. Without
/// options.viewpoint_W the patch normals point to cloud_pcl.sensor_origin_ (as float: PCL
/// stores it so). Given seeds in PCL form, set options.seed_points_W = GatherPoints(cloud_pcl,
/// indices).
/// @throws std::invalid_argument for a cloud FromPcl rejects, invalid options or a seed point
///     that is not finite (as RunPipeline).
inline PipelineResult RunPipeline(const pcl::PointCloud<pcl::PointXYZ>& cloud_pcl, const Foot& foot,
                                  const PipelineOptions& options,
                                  const PipelineProgress& progress = {}) {
  return RunPipeline(FromPcl(cloud_pcl), foot, options, progress);
}

}  // namespace foothold
