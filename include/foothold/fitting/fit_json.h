// The JSON form of a fit at a seed (what `foothold fit` writes, one entry of its "patches"):
//
// the patch's six fields (patch_json.h) when the fit produced a patch, and the fit's summary
// (fit_summary.h):
//   "seed": [x, y, z]        the neighborhood's centre (m, cloud frame)
//   "num_points": n          valid cloud points in the neighborhood
//   "valid": bool            whether every validation test passed
//   "residual": m | null     RMS exact point-to-surface distance (m); null if not reached
//   "coverage": c | null     in [0, 1]; null if not reached
//   "curvature_extent": e | null   max |k| r (1); null if not reached
//   "fit_status": "converged" | "max_iterations" | "too_few_points" | ...  (surface_fit.h)
//   "iterations": n          Levenberg-Marquardt steps over all solves
//   "covariance": 8 x 8 | null   row-major nested arrays over (dkx, dky (1/m), dtheta_x,
//                            dtheta_y, dtheta_z (rad), dc_x, dc_y, dc_z (m)) in the patch frame
//                            (SurfaceFit::covariance); null when the fit has none
//   "rejected_by": {"test": "coverage", "value": v | null, "threshold": t | null,
//                   "message": "coverage 0.62 < min_coverage 0.75"}   only when not valid;
//                            the test names are PatchRejection's (patch_fit.h)
// Numbers are written in the shortest round-trip form; NaN is written as null.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "foothold/fitting/fit_summary.h"
#include "foothold/fitting/seed_fit.h"

namespace foothold {

/// The JSON form above. A fit without a patch (rejected by surface_fit or boundary_fit) has no
/// patch fields: it is not a patch record, and `foothold fit` lists it under "failed".
nlohmann::json SeedFitToJson(const SeedFit& seed_fit);

/// The summary's fields above (no patch fields).
nlohmann::json FitSummaryToJson(const FitSummary& summary);

/// The summary read from the fields above of `json` (other fields are ignored); `path` is the
/// JSON path of `json` in error messages. FitSummaryToJson(FitSummaryFromJson(j)) gives j's
/// summary fields back exactly.
/// @throws std::invalid_argument naming the field (path included), its value and the rule for a
///     missing field, a wrong type, an unknown fit_status or test, or "rejected_by" present
///     exactly when "valid" is true.
FitSummary FitSummaryFromJson(const nlohmann::json& json, std::string_view path = "");

/// The document `foothold fit` writes:
///   {"cloud": "<the cloud's source>", "radius": m | null (null: one fit to the whole cloud),
///    "viewpoint": [x, y, z] (m), "patches": [...], "failed": [...]}
/// with each fit's SeedFitToJson under "patches" when it produced a patch (a patch file: `foothold
/// contact --patch` reads it) or under "failed" when it did not, in the order of `fits`.
nlohmann::json FitDocumentToJson(std::string_view cloud, std::optional<double> radius_m,
                                 const Eigen::Vector3d& viewpoint_W, std::span<const SeedFit> fits);

/// Whether `key` is one of the summary's fields above.
bool IsFitSummaryField(const std::string& key);

}  // namespace foothold
