// The JSON form of a contact analysis (what `foothold contact` prints):
//
// {"contained": bool, "yaw_intervals": [[lo, hi], ...] (rad),
//  "contact": null | {
//     "yaw" (rad), "offset": [ox, oy] (m), "delta" (m), "type": "points" | "line" | "surface",
//     "points": [[x, y, z], ...]        every reported point in the patch frame L (m), as
//                                        ContactSet::AllPoints orders them,
//     "points_world": [[x, y, z], ...]   the same in the world (m),
//     "lines": [[[x, y, z], ...], ...]   each contact curve's points in L (segments: 2 points),
//     "pose": {"r": [rx, ry, rz] (rotation vector, rad), "t": [tx, ty, tz] (m)}   X_WS,
//     "stable": bool, "support_polygon": [[x, y], ...] (sole frame, m), "support_area" (m^2),
//     "margin" (m), "centre_inside": bool,
//     and when a cloud was given: "positive_residual" (m), "points_above", "points_in_footprint",
//     "max_height" (m, null when no point is in the footprint), "residual_threshold" (m),
//     "risky": bool},
//  "reason": null | "why there is no contact"}
//
// and of a footprint check (footprint_check.h, the "footprint" of a map entry):
//
// {"cells": n, "unseen": n, "supported": n, "centre_supported": bool, "points_high": n,
//  "points_shadowing": n (0 when absent)}
//
// The readers give back what the writers wrote: writing what they read gives the same JSON. They
// throw std::invalid_argument naming the field by its JSON path (`path` the path of the object
// read, "" for the root), its value and the rule, e.g.
// `patches[2].contact.pose.t[1] = "a": must be a number`.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "foothold/contact/contact_analysis.h"
#include "foothold/contact/foot.h"
#include "foothold/contact/footprint_check.h"
#include "foothold/contact/yaw_intervals.h"

namespace foothold {

/// The JSON form above.
nlohmann::json ContactToJson(const ContactAnalysis& analysis);

/// The document `foothold contact` prints for one foot on the patches of a patch file:
///   {"foot": "<Foot::Description>", "contacts": [...]}
/// with analyses[i]'s JSON form above and "patch": i (its patch's index) for each analysis.
nlohmann::json ContactDocumentToJson(const Foot& foot, std::span<const ContactAnalysis> analyses);

/// The contact object above (the "contact" of ContactToJson).
nlohmann::json ContactToJson(const Contact& contact);
/// The contact of a contact object. The lines' points and the isolated points are told apart by
/// "lines" (the points of "points" after the lines' are the isolated ones; a surface contact's
/// "points" are its outline). The support polygon's width_m and non_collinear, which the JSON
/// does not hold, are computed again from its vertices.
/// @throws std::invalid_argument naming the field for a missing field, a wrong type, a "points"
///     that does not start with the lines' points, or a pose or polygon that is not finite.
Contact ContactFromJson(const nlohmann::json& json, std::string_view path = "");

/// [[lo, hi], ...] (rad).
nlohmann::json YawIntervalsToJson(const std::vector<YawInterval>& intervals);
/// @throws std::invalid_argument naming the field unless each entry is [lo, hi] with
///     0 <= lo <= hi <= 2 pi.
std::vector<YawInterval> YawIntervalsFromJson(const nlohmann::json& json, std::string_view path);

/// The footprint check's object above.
nlohmann::json FootprintCheckToJson(const FootprintCheck& check);
/// @throws std::invalid_argument naming the field for a missing field or a wrong type.
FootprintCheck FootprintCheckFromJson(const nlohmann::json& json, std::string_view path = "");

}  // namespace foothold
