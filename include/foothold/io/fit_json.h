// The JSON form of a fit at a seed (what `foothold fit` writes, one entry of its "patches"):
//
// the patch's six fields (patch_json.h) when the fit produced a patch, and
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

#include <nlohmann/json.hpp>

#include "foothold/fitting/seed_fit.h"

namespace foothold {

/// The JSON form above. A fit without a patch (rejected by surface_fit or boundary_fit) has no
/// patch fields: it is not a patch record, and `foothold fit` lists it under "failed".
nlohmann::json SeedFitToJson(const SeedFit& seed_fit);

}  // namespace foothold
