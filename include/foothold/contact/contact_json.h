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
#pragma once

#include <nlohmann/json.hpp>

#include "foothold/contact/contact_analysis.h"

namespace foothold {

/// The JSON form above.
nlohmann::json ContactToJson(const ContactAnalysis& analysis);

}  // namespace foothold
