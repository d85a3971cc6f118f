// A self-contained HTML page that shows a point cloud and a foothold map in 3D.
//
// The page opens from file:// with no network: three.js (npm three@0.147.0, classic build) and
// its OrbitControls are inlined into it. It shows
//  - the cloud's valid points coloured by height along the map's "up" (a dark-blue-to-yellow
//    ramp between the 2nd and 98th height percentiles), at most kHtmlViewMaxPoints of them:
//    when there are more, every s-th valid point, s = ceil(valid / kHtmlViewMaxPoints);
//  - each patch as a red surface, triangulated in the page from its parameters;
//  - each patch's contact: the sole in green (a rectangle in the contact pose's xy plane, or a
//    sphere resting on the pose's origin) and the contact points as yellow dots;
//  - on a click on a patch, a panel with every field of that patch object.
// Drag to orbit, scroll to zoom, right-drag to pan.
//
// The map (all fields optional; W is the cloud's frame, meters, radians):
//   {"foot": "rect:LxW" (a sole L m long along its x, W m wide) | "sphere:R" (radius R m),
//    "up": [x, y, z] (default [0, 0, 1]),
//    "patches": [{"surface": "plane" | "elliptic_paraboloid" | ... (patch.h),
//                 "boundary": "circle" | "ellipse" | "rectangle" | "quad" (boundary.h),
//                 "k": [...], "d": [...], "r": [rx, ry, rz] (X_WL rotation vector),
//                 "t": [x, y, z] (X_WL translation),
//                 "contact": {"pose": {"r": [...], "t": [...]} (X_WS, the sole frame),
//                             "points_world": [[x, y, z], ...], "type": ...},
//                 "side": "left" | "right"   (a footstep plan's step: its sole in blue or
//                                              orange instead of green),
//                 "step": n                    (and its number, shown over the sole),
//                 ... any other fields (residual, score, yaw intervals ...): shown on click}]}
// Patches whose parameters are missing or invalid are left out of the drawing (the page counts
// them); the page never fails on them.
#pragma once

#include <cstddef>
#include <filesystem>

#include <nlohmann/json.hpp>

#include "foothold/cloud/point_cloud.h"

namespace foothold {

/// The most cloud points an HTML view draws (about 2.4 MB of float32 data).
inline constexpr std::size_t kHtmlViewMaxPoints = 200000;

/// Writes the page (see the file comment) to `path`. The cloud may be organized or not; NaN and
/// infinite points are left out. When the cloud has a viewpoint, the initial view looks from
/// the sensor's side.
/// @throws std::invalid_argument if `map` is neither null nor an object, or its "patches" is
///     present but not an array.
/// @throws std::runtime_error if the file cannot be written.
void WriteHtmlView(const std::filesystem::path& path, const PointCloud& cloud,
                   const nlohmann::json& map);

}  // namespace foothold
