// The canonical form of a patch: principal curvatures ordered so that |kx| <= |ky| (paper Sec. II,
// "without loss of generality we will let |kx| <= |ky|").
//
// A patch whose curvatures are out of order is turned into the same surface described in a local
// frame L' rotated by +90 deg about the local z axis: the axes of L' in L are x' = y, y' = -x,
// z' = z, so a local point u = (x, y) of L has coordinates u' = (y, -x) in L'. Then
//   zl'(x', y') = zl(-y', x'), so k' = (ky, kx) (Eq. 1);
//   ellipse and rectangle [dx, dy] -> [dy, dx]; circle unchanged;
//   quad [d1, d2, d3, d4, gamma] -> [d2, d3, d4, d1, pi/2 - gamma] (the vertex at angle phi in L
//   is at phi - pi/2 in L', so v2 at pi - gamma becomes the new v1 at pi/2 - gamma, and so on);
//   X_WL' = X_WL X_LL' with R_LL' = [y | -x | z] = Rz(+pi/2), t_LL' = 0.
// Every world point, normal and inside/outside classification of the patch is unchanged.
#pragma once

#include "foothold/patch/boundary.h"
#include "foothold/patch/patch.h"

namespace foothold {

/// The same region described in the local frame turned by +90 deg about z (u' = (y, -x)): see the
/// file comment for the parameter map. A quad's pi/2 - gamma is kept strictly below pi/2 (for a
/// gamma under half an ulp of pi/2 the difference would round to pi/2 itself).
Boundary QuarterTurnBoundary(const Boundary& boundary);

/// Whether |kx| <= |ky|.
bool IsCanonical(const Patch& patch);

/// An equivalent patch with |kx| <= |ky|: `patch` itself (bit for bit) when it is already
/// canonical, else the patch described in the quarter-turned frame (see above). A cylindric
/// paraboloid given as [kx, 0] becomes [0, kx] with its axis along the new local x. Planes,
/// circular paraboloids, spheres and cylinders are always canonical.
Patch Canonicalize(const Patch& patch);

}  // namespace foothold
