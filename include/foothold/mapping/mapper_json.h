// The mapper's map file (a map file of pipeline/map_file.h, so `foothold plan`, `foothold
// evaluate`, the views and read_map_file read it) and the JSON of a frame's update.
//
//   {"foot": "rect:0.2x0.1", "up": [x, y, z] (W), "cell_size": m, "radius": m,
//    "frames": n, "up_source": "given" | "surfaces" | ..., "region_radius": m (null: unbounded),
//    "patches": [...]}   each patch a map entry (map_json.h) with "frame" and "observations"
#pragma once

#include <nlohmann/json.hpp>

#include "foothold/mapping/mapper.h"

namespace foothold {

/// The map file of the mapper's map now. @throws std::logic_error before the first frame.
nlohmann::json MapperMapFileJson(const Mapper& mapper);

/// {"frame", "seeds", "footholds", "added", "merged", "replaced", "outranked", "changed",
///  "evicted", "map_size", "surface_offset" (m, null without pairs), "offset_samples",
///  "pose_suspect", "warning", "ms" (the frame's wall time: transform, pipeline and fusion),
///  "fusion_ms"}.
nlohmann::json MapUpdateToJson(const MapUpdate& update);

/// A frame's analysis (mapper.h) as JSON, to send it where the fusion runs (the Dask path of
/// docs/mapping.md pickles it as CBOR): {"footholds": [map entries], "judge_points": [x, y, z,
/// ...] (float values), "sensor": [..], "noise_floor", "noise_quadratic", "up": [..], "radius",
/// "cell_size", "seeds", "transform_s", "pipeline_s"}. Numbers are written to round-trip, so
/// FrameAnalysisFromJson gives the analysis back exactly (the timings but the total are not kept).
nlohmann::json FrameAnalysisToJson(const FrameAnalysis& analysis);
/// @throws std::invalid_argument naming the field for bad content.
FrameAnalysis FrameAnalysisFromJson(const nlohmann::json& json);

}  // namespace foothold
