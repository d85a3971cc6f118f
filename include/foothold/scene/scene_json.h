// JSON descriptions of the simulated scene and its ground truth.
//
// Primitive (world frame W, meters, radians; "r" is a rotation vector, "t" a translation, as in
// the patch JSON format):
//   {"type": "ground_plane", "height": h, "holes": [{"center": [x, y], "radius": r}, ...]}
//   {"type": "ellipsoid", "r": [..], "t": [..], "semi_axes": [a, b, c]}
//   {"type": "box", "r": [..], "t": [..], "half_extents": [hx, hy, hz]}
//   {"type": "cylinder", "r": [..], "t": [..], "radius": r, "half_length": h}   (axis: local x)
//   {"type": "paraboloid_bowl", "center": [x, y], "rim_height": z, "radius": R, "depth": h,
//    "curvature": 2 h / R^2}
// each with "id" (its index) and "label" when part of a terrain.
//
// Scan truth:
//   {"frame": "world", "up": [0, 0, 1], "units": "m",
//    "primitives": [...],
//    "camera": {"width", "height", "fx", "fy", "cx", "cy", "pose": {"r", "t"} (X_WC, optical
//               frame: x right, y down, z forward), "noise": {the DepthNoiseModel fields}},
//    "seed": s,
//    "status_counts": {"valid": n, "no_hit": n, "grazing": n, "shadow": n, "dropout": n,
//                      "out_of_range": n},
//    "pixels": {"width": w, "height": h,
//               "primitive_id": [w h ints, row-major, -1 for no hit],
//               "normal": [3 w h numbers nx, ny, nz per pixel (W, rounded to 1e-6), 0 0 0
//                          for no hit]}}
#pragma once

#include <cstdint>
#include <filesystem>
#include <string_view>

#include <nlohmann/json.hpp>

#include "foothold/scene/depth_camera.h"
#include "foothold/scene/primitives.h"
#include "foothold/scene/simulate_scan.h"
#include "foothold/scene/terrain.h"

namespace foothold {

/// The JSON of one primitive (see the file comment), without id and label.
nlohmann::json ToJson(const Primitive& primitive);
/// The list of a terrain's primitives, each with "id" and "label".
nlohmann::json ToJson(const Terrain& terrain);
/// The camera: intrinsics, pose and noise model.
nlohmann::json ToJson(const DepthCamera& camera);
/// The whole ground truth of a scan (see the file comment).
nlohmann::json ScanTruthToJson(const Terrain& terrain, const DepthCamera& camera,
                               std::uint64_t seed, const SimulatedScan& scan);

/// What a scan truth file needs to render its scan again: the terrain, the camera and the seed
/// (SimulateScan(terrain, camera, seed) gives the scan, pixel for pixel).
struct ScanTruth {
  Terrain terrain;
  DepthCamera camera;
  std::uint64_t seed = 0;
};

/// The primitive of ToJson(Primitive) (id and label ignored).
/// @throws std::invalid_argument naming the field (under `path`) that is missing or breaks its
///     rule, or the primitive's own rule (primitives.h).
Primitive PrimitiveFromJson(const nlohmann::json& json, std::string_view path = "primitive");
/// The terrain of ToJson(Terrain). @throws std::invalid_argument as PrimitiveFromJson.
Terrain TerrainFromJson(const nlohmann::json& json, std::string_view path = "primitives");
/// The camera of ToJson(DepthCamera). @throws std::invalid_argument naming the field.
DepthCamera DepthCameraFromJson(const nlohmann::json& json, std::string_view path = "camera");
/// The terrain, camera and seed of ScanTruthToJson's object (the per-pixel arrays are not read:
/// SimulateScan renders them again). @throws std::invalid_argument naming the field.
ScanTruth ScanTruthFromJson(const nlohmann::json& json);

/// Reads a scan truth file (`foothold scene --truth`).
/// @throws foothold::ParseError naming the file for a file that cannot be read, bad JSON or bad
///     content (the message of ScanTruthFromJson after the file's name).
ScanTruth ReadScanTruth(const std::filesystem::path& path);

}  // namespace foothold
