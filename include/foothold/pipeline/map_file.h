// The map file of `foothold run` (docs/pipeline.md):
//
//   {"foot": "rect:0.2x0.1",           the foot (foot_factory.h text form)
//    "up": [x, y, z],                  unit up in the cloud frame
//    "cell_size": m,                   the map's ground cells (m)
//    "radius": m,                      the neighborhood radius (m)
//    "viewpoint": [x, y, z],           where patch normals point to (m)
//    "seeds": n,                       seeds tried
//    "outcomes": {"foothold": n, "no_patch": n, "rejected": n, "too_steep": n,
//                 "no_contact": n, "outranked": n},   what became of them ("outranked": a
//                                      foothold that lost its cell to a better one)
//    "patches": [...]}                 the footholds, one per cell
//
// Each patch is the fit JSON of `foothold fit` (fitting/fit_json.h) plus
//   "contained": bool, "yaw_intervals": [[lo, hi], ...] (rad)   as `foothold contact` gives,
//   "contact": {...}                   the contact object of `foothold contact` (contact_json.h:
//                                      yaw, delta, type, points, pose, stable, margin,
//                                      positive_residual, ...),
//   "slope": rad,                      the sole normal's angle to up,
//   "noise_sigma": m,                  the sensor's noise sigma at the seed,
//   "footprint": {"cells", "unseen", "supported", "centre_supported", "points_high",
//                                      "points_shadowing"}
//                                      the footprint check (contact_json.h),
//   "score": s, "score_terms": {"positive_residual", "stability", "slope", "fit"}   (score.h),
//   "foothold": {"p": [x, y, z], "heading": [x, y, z]}   the sole centre and x axis (W).
// The file is a patch file (patch_json.h): `foothold contact --patch` reads it. In memory each
// entry is a typed MapPatch (map_patch.h); map_json.h writes and reads it.
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "foothold/contact/foot.h"
#include "foothold/map/patch_map.h"
#include "foothold/pipeline/pipeline.h"

namespace foothold {

/// The map file's JSON for `result` of RunPipeline with `foot`.
nlohmann::json MapFileToJson(const PipelineResult& result, const Foot& foot);

/// The text of a map file's JSON: indented by 2 spaces, with a final newline (what
/// `foothold run --out` writes).
std::string MapFileText(const nlohmann::json& map_file);
/// MapFileText(MapFileToJson(result, foot)).
std::string MapFileText(const PipelineResult& result, const Foot& foot);

/// Writes MapFileText(map_file) to `path`, replacing it.
/// @throws std::runtime_error naming the file if it cannot be written.
void WriteMapFile(const std::filesystem::path& path, const nlohmann::json& map_file);
/// WriteMapFile(path, MapFileToJson(result, foot)).
void WriteMapFile(const std::filesystem::path& path, const PipelineResult& result,
                  const Foot& foot);

/// A map file read back.
struct MapFile {
  std::string foot;  ///< The foot's text form ("" when the file has none).
  PatchMap map;
  nlohmann::json extra = nlohmann::json::object();  ///< The other top-level fields.
};

/// The map of a map file's JSON (PatchMap::FromJson) and its foot.
/// @throws std::invalid_argument naming the field for bad content.
MapFile MapFileFromJson(const nlohmann::json& json);

/// Reads a map file. @throws foothold::ParseError naming the file for bad JSON or content.
MapFile ReadMapFile(const std::filesystem::path& path);

}  // namespace foothold
