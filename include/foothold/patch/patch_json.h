// One patch as a JSON object (format: docs/patch-json.md):
//   {"surface": "plane" | "elliptic_paraboloid" | "hyperbolic_paraboloid" |
//               "cylindric_paraboloid" | "circular_paraboloid" | "sphere" | "cylinder",
//    "boundary": "circle" | "ellipse" | "rectangle" | "quad",
//    "k": [kx, ky] (paraboloids and planes) or [k] (sphere, cylinder)   1/m
//    "d": [r] | [dx, dy] | [dx, dy] | [d1, d2, d3, d4, gamma]           m, gamma in rad
//    "r": [rx, ry, rz]   rotation vector of X_WL (rad)
//    "t": [x, y, z]      translation of X_WL, the apex in W (m)}
// All six fields are required; numbers may be written as integers or decimals. Doubles are
// written in nlohmann::json's shortest round-trip form, so writing and reading a patch gives back
// the same doubles bit for bit. Patch files (records with their other fields, whole files) are
// io/patch_json.h's.
#pragma once

#include <string_view>

#include <nlohmann/json.hpp>

#include "foothold/patch/patch.h"

namespace foothold {

/// The JSON object of a patch (the six patch fields only).
nlohmann::json PatchToJson(const Patch& patch);

/// The patch described by `json`; extra fields are ignored. `path` is the JSON path of `json`
/// used in error messages ("" for the root, e.g. "patches[3]").
/// @throws std::invalid_argument naming the field (path included), its value and the rule, for a
///     non-object, a missing field, a wrong type, a wrong array size or an invalid value.
Patch PatchFromJson(const nlohmann::json& json, std::string_view path = "");

/// Whether `key` is one of the six patch fields.
bool IsPatchField(std::string_view key);

}  // namespace foothold
