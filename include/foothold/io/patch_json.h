// Patches as JSON (format: docs/patch-json.md).
//
// One patch is an object
//   {"surface": "plane" | "elliptic_paraboloid" | "hyperbolic_paraboloid" |
//               "cylindric_paraboloid" | "circular_paraboloid" | "sphere" | "cylinder",
//    "boundary": "circle" | "ellipse" | "rectangle" | "quad",
//    "k": [kx, ky] (paraboloids and planes) or [k] (sphere, cylinder)   1/m
//    "d": [r] | [dx, dy] | [dx, dy] | [d1, d2, d3, d4, gamma]           m, gamma in rad
//    "r": [rx, ry, rz]   rotation vector of X_WL (rad)
//    "t": [x, y, z]      translation of X_WL, the apex in W (m)}
// with any other fields ("id", "residual", ...) kept as the record's `extra`. All six fields are
// required; numbers may be written as integers or decimals.
//
// A patch file holds one patch object, an array of patch objects, or an object
// {"patches": [...], ...} whose other top-level fields are kept as the file's `extra`.
//
// Errors. Functions on JSON values throw std::invalid_argument naming the JSON path of the field,
// its value and the rule, e.g. `patches[3].k[1] = "abc": must be a number`. Functions on text and
// files throw foothold::ParseError for everything that stops them producing patches: malformed
// JSON (the message names the source and the parser's byte position) and invalid content (the
// message names the source, then the field as above). Paths: in a {"patches": [...]} file the
// i-th patch is `patches[i]`, in a bare array `[i]`, and a single patch object is the root (its
// fields are named plainly, e.g. `k[1]`).
//
// Doubles are written in nlohmann::json's shortest round-trip form, so writing and reading a
// patch gives back the same doubles bit for bit.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "foothold/patch/patch.h"
#include "foothold/patch/patch_json.h"

namespace foothold {

/// One patch of a patch file and the other fields of its JSON object.
struct PatchRecord {
  Patch patch;
  /// The object's fields other than surface, boundary, k, d, r, t (an object, maybe empty).
  nlohmann::json extra = nlohmann::json::object();
};

/// The contents of a patch file.
struct PatchFile {
  std::vector<PatchRecord> patches;
  /// Top-level fields other than "patches" of a {"patches": [...]} file; an empty object for a
  /// file holding a single patch or a bare array.
  nlohmann::json extra = nlohmann::json::object();
};

/// The patch's fields merged with the record's extra fields.
/// @throws std::invalid_argument if `extra` is neither null nor an object, or holds a patch field.
nlohmann::json PatchRecordToJson(const PatchRecord& record);

/// A patch and its extra fields. @throws std::invalid_argument as PatchFromJson.
PatchRecord PatchRecordFromJson(const nlohmann::json& json, std::string_view path = "");

/// The patches of a patch file's text; `source` (a file name) starts every error message.
/// @throws foothold::ParseError for malformed JSON (with the parser's byte position), a top level
///     that is not a patch, an array or {"patches": [...]}, or an invalid patch (with its path).
PatchFile ParsePatches(std::string_view text, std::string_view source);

/// The patches of the file at `path` (see ParsePatches).
/// @throws foothold::ParseError naming the file if it cannot be read or parsed.
PatchFile ReadPatches(const std::filesystem::path& path);

/// The text of a {"patches": [...]} file holding `file` (2-space indented, newline-terminated).
/// @throws std::invalid_argument if `file.extra` is not an object or holds "patches", or a
///     record's extra is invalid (see PatchRecordToJson).
std::string FormatPatches(const PatchFile& file);

/// Writes FormatPatches(file) to `path`, replacing the file.
/// @throws std::invalid_argument as FormatPatches; std::runtime_error naming the file if it cannot
///     be written.
void WritePatches(const std::filesystem::path& path, const PatchFile& file);

}  // namespace foothold
