// Ground truth for a fitted surface in the fit's own conventions (foothold/fitting/surface_fit.h).
#pragma once

#include <span>

#include <Eigen/Core>

#include "foothold/geometry/pose.h"
#include "foothold/patch/patch.h"

namespace foothold::test {

/// The true normal (world) at the fitted surface's anchor point and the fitted apex's height (m)
/// above the true surface along it. Anchors: paraboloids and planes under constrain_apex at the
/// true surface point below the fitted apex (which lies on the line through the centroid m along
/// the plane normal), without it at the true apex; a sphere at the sphere point nearest m; a
/// cylinder where the line m + t n_p (n_p the plane-fit normal toward `viewpoint_W`) meets it.
struct FitTruth {
  Eigen::Vector3d normal_W;
  double apex_height_m;
};

FitTruth TrueAnchorValues(const Patch& truth, bool constrain_apex, const Pose& X_WL_fitted,
                          std::span<const Eigen::Vector3d> points,
                          const Eigen::Vector3d& viewpoint_W = Eigen::Vector3d::Zero());

}  // namespace foothold::test
