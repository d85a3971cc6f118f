// Which way is up in a cloud, when the user does not say: the rule, in order,
//  1. a cloud whose VIEWPOINT orientation is not the identity has been registered into a world
//     frame (the sensor's orientation in it is known), and world frames are z up (ROS REP 103,
//     and every mapping and simulation frame foothold meets): up = +z;
//  2. otherwise up is the normal of the largest group of surfaces that face the sensor in
//     nearly one direction (SurfaceCells whose normals lie within cluster_angle_deg of the
//     group's mean, weighted by their area), among the directions a sensor's up can plausibly
//     take (below): the floor, the ground or the treads that the sensor looks down on;
//  3. without such surfaces (too few points, nothing flat), the cloud frame's +z.
// The plausible directions of step 2 keep walls from winning. A camera-frame cloud (an organized
// cloud whose points lie in front of the origin, z forward) is held with its image rows near
// level and does not look up: up is within 40 degrees of the plane of the image's up (-y) and the
// optical axis (z), and its angle to -y is at most 90 degrees (a camera may look straight down,
// not up). Any other cloud (lidar scans, elevation maps, registered world clouds) is z up within
// max_tilt_from_z_deg (default 60). The group must also be seen from above: the sensor origin on
// the side its normal points to (true of every normal by construction, since normals are turned
// to the sensor).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "foothold/cloud/point_cloud.h"
#include "foothold/fitting/surface_cells.h"

namespace foothold {

/// How the up of a run was found.
enum class UpSource {
  kGiven,      ///< The user gave it.
  kViewpoint,  ///< Rule 1: a registered cloud (VIEWPOINT orientation not the identity), +z.
  kSurfaces,   ///< Rule 2: the dominant up-facing surfaces.
  kDefault,    ///< Rule 3: nothing to go by, +z.
};

/// "given", "viewpoint", "surfaces" or "default".
std::string_view ToString(UpSource source);

struct UpEstimateOptions {
  /// The cells' size (m), > 0.
  double cell_size_m = 0.1;
  /// A cell counts as flat when its thickness is at most this fraction of its width
  /// (spread_m.x <= flatness * spread_m.y), in (0, 1].
  double flatness = 0.3;
  /// Surfaces whose normals are within this angle (degrees) of a group's mean join it, in
  /// (0, 90).
  double cluster_angle_deg = 15.0;
  /// Non-camera clouds: up is at most this far (degrees) from +z, in (0, 180].
  double max_tilt_from_z_deg = 60.0;
  /// The groups must hold at least this area (m^2) of flat surface, >= 0.
  double min_area_m2 = 0.05;
  /// The cells use at most this many points (SurfaceCellOptions::max_points), >= 1: with
  /// fewer, the rings of a lidar thin out to lines in most cells (a 1024 x 128 ring scan of the
  /// scene sampled at every 7th point tilts up by 16 degrees toward its slope).
  std::size_t max_points = 60000;

  /// @throws std::invalid_argument naming the option, its value and the rule it breaks.
  void Validate() const;
};

struct UpEstimate {
  Eigen::Vector3d up_W = Eigen::Vector3d::UnitZ();  ///< Unit.
  UpSource source = UpSource::kDefault;
  /// The flat area (m^2) of the group that gave up (kSurfaces), and of all flat cells.
  double group_area_m2 = 0.0;
  double flat_area_m2 = 0.0;
  /// Whether the cloud was taken as a camera-frame cloud (rule 2's plausible directions).
  bool camera_frame = false;
  /// One sentence for the user: which up, and how it was found.
  std::string explanation;
};

/// Up for `cloud` by the rule in the file comment; normals are turned to `viewpoint_W`.
/// @throws std::invalid_argument if the options are invalid.
UpEstimate EstimateUp(const PointCloud& cloud, const Eigen::Vector3d& viewpoint_W,
                      const UpEstimateOptions& options = {});

}  // namespace foothold
