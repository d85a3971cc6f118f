// A PNG picture of a point cloud and a foothold map, for reports: the same content as the HTML
// view (html_view.h describes the map JSON) from one fixed oblique camera, drawn by a software
// rasterizer with a z-buffer.
//
// The camera frames the bounds of the cloud's valid points and the map's patches: it looks at
// their centre from above and behind the sensor (or from +x of the cloud's frame when the
// cloud has no viewpoint), 40 degrees above the horizontal (the plane normal to the map's
// "up"), turned 25 degrees about "up", with a 45 degree field of view. Drawn are
//  - every valid cloud point, coloured by height along "up" (dark blue to yellow between the
//    2nd and 98th height percentiles);
//  - each patch (MakeMesh, sampling.h) as a red Lambert-shaded surface with a dark red
//    boundary, lifted by 0.8% of the bounds' diagonal along its normals so that the noisy
//    points under it do not hide it;
//  - each contact's sole in green (a rectangle in the contact pose's xy plane, or a sphere
//    resting on the pose's origin) and its contact points as yellow dots; a footstep plan's
//    steps (entries with "side" and "step", html_view.h) in blue (left) or orange (right), each
//    numbered over its sole.
// Patches and contacts whose fields are missing or invalid are left out. The picture is
// rendered at twice the size and box-filtered down (anti-aliasing).
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "foothold/cloud/point_cloud.h"

namespace foothold {

/// Writes the picture (see the file comment), `width` x `height` pixels, to `path`.
/// @throws std::invalid_argument if width or height is outside [16, 8192], if `map` is neither
///     null nor an object, or its "patches" is present but not an array.
/// @throws std::runtime_error if the file cannot be written.
void WritePngView(const std::filesystem::path& path, const PointCloud& cloud,
                  const nlohmann::json& map, int width, int height);

}  // namespace foothold
