// The JSON form of a map entry (one of a map file's "patches", pipeline/map_file.h):
//
//   the patch's six fields (patch_json.h),
//   the fit summary's fields (fit_json.h)            when MapPatch::fit is set,
//   "contained", "yaw_intervals", "contact"          when MapPatch::contact is set
//   (contact_json.h), "slope": rad, "noise_sigma": m,                  each when set, "footprint":
//   {...}                               when set (contact_json.h), "score_terms":
//   {"positive_residual", "stability", "slope", "fit"}   when set (score.h), "score": s,
//   "foothold": {"p": [x, y, z], "heading": [x, y, z]}      always, and the fields of
//   MapPatch::extra.
//
// Reading it back gives the same typed fields; writing those gives the same JSON. A field of the
// fit summary, of the contact or of the score terms brings the rest of its group with it: an entry
// with "valid" but no "seed", or with "contact" but no "contained", is an error.
#pragma once

#include <string_view>

#include <nlohmann/json.hpp>

#include "foothold/map/map_patch.h"
#include "foothold/map/score.h"

namespace foothold {

/// The entry's JSON object above.
/// @throws std::invalid_argument if `patch.extra` is neither null nor an object, or holds a field
///     that foothold writes itself.
nlohmann::json MapPatchToJson(const MapPatch& patch);

/// The entry of `json`; `path` names it in error messages (e.g. "patches[3]").
/// @throws std::invalid_argument naming the field (path included), its value and the rule.
MapPatch MapPatchFromJson(const nlohmann::json& json, std::string_view path = "");

/// {"positive_residual", "stability", "slope", "fit"}: the four factors (not their product).
nlohmann::json ScoreTermsToJson(const FootholdScore& score);
/// The four factors of `json`, with `score` as their product's value.
/// @throws std::invalid_argument naming the field for a missing field or a non-number.
FootholdScore ScoreTermsFromJson(const nlohmann::json& json, double score,
                                 std::string_view path = "");

}  // namespace foothold
