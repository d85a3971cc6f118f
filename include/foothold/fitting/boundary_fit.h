// Fitting a patch's boundary to the points it models (paper Sec. II; the original's step 6).
//
// The points go to the patch's local frame, u_i = (R_WL^T (p_i - t_WL)).xy (heights are
// ignored), and the boundary is sized from their second moments.
//
// Uniform scale. The original sizes boundaries as if u were Gaussian, lambda = sqrt(-2 ln(1-p))
// standard deviations, which overshoots the region that evenly spread points cover (at p = 0.95:
// 1.22x a disk's radius, 1.41x a rectangle's half-widths), so the boundary claims ground that no
// point saw, and the contact containment trusts the boundary to keep the foot off unseen
// terrain. foothold sizes for an even (uniform) spread, from the exact moments of uniform regions:
//     disk of radius R:          E[x^2] = E[y^2] = R^2 / 4          ->  R = 2 sigma
//     ellipse of radii a, b:     E[x^2] = a^2 / 4, E[y^2] = b^2 / 4  ->  a = 2 sigma_x, b = 2
//     sigma_y rectangle, half-widths a, b: E[x^2] = a^2 / 3                   ->  a = sqrt(3)
//     sigma_x
// (for the disk, E[x^2] = (1/(pi R^2)) int_0^R int_0^2pi r^2 cos^2 t r dt dr = R^2 / 4; for the
// interval [-a, a], E[x^2] = a^2 / 3), so points spread evenly over a region give it back.
//
// Coverage probability p in (0, 1]. The estimate is then scaled by sqrt(p) about its centre:
// the similar region that holds the fraction p of an even spread (areas scale with the square of
// lengths). p = 1 keeps the estimate; the default 0.95 shortens every length by 2.5%, a margin
// against the moments' sampling noise, so that the boundary stays on observed ground.
//
// Outliers. An even spread over ANY convex region lies within Mahalanobis distance
// sqrt(n (n + 2)) = 2 sqrt(2) (n = 2) of its centroid, under its own covariance (Kannan, Lovasz
// and Simonovits 1995; tight for triangles). Points beyond 1.1 times that bound (slack for the
// sample covariance) cannot belong to such a spread and are dropped before sizing; this is done
// twice, recomputing the moments.
//
// Per type (d as in patch/boundary.h):
//  plane: the origin moves to the kept points' centroid in the local xy plane (z unchanged);
//    circle     radius 2 sqrt(lambda_min(C)), C their covariance: the largest circle inside the
//               moment ellipse, so an elongated spread does not get a circle that overhangs it.
//    ellipse    frame spun about z to C's principal axes (x the major); radii 2 sqrt(lambda_i).
//    rectangle  frame spun to the sides of the minimum-area rectangle enclosing the points'
//               convex hull (the moments of a square are isotropic and cannot orient it), x the
//               side of larger variance; half-widths sqrt(3) sigma along those axes.
//    quad       the largest quadrilateral inside the points' convex hull (MaxAreaInscribedQuad,
//               so it never claims ground outside the hull). The origin moves to the crossing O
//               of its diagonals and the frame spins so that x bisects the angle between the
//               half-diagonals to v4 and v1: with u_i the unit vector from O to vertex v_i,
//               x = (u1 + u4)/|u1 + u4| and gamma = angle(u4, u1)/2 in (0, pi/2); then v1, v2,
//               v3, v4 lie at angles gamma, pi - gamma, pi + gamma, -gamma (v2 and v3 opposite
//               v4 and v1 through O), d_i = |v_i - O|. Of the four vertex labelings the one with
//               the smallest spin is used. The sqrt(p) scaling is about O.
//  other surfaces: the apex stays put; M = E[u u^T] are the raw moments about it.
//    circular paraboloid, sphere (circle):     radius 2 sqrt(lambda_min(M)).
//    elliptic, hyperbolic paraboloid (ellipse): the largest axis-aligned ellipse inside the
//               moment ellipse u^T (4 M)^-1 u <= 1 (its axes are fixed by the curvatures). With
//               Q = (4 M)^-1, the ellipse u^T diag(e1, e2) u <= 1 lies inside iff
//               diag(e) - Q is positive semidefinite; the smallest e1 e2 on that set is
//               e1 = q11 + |q12| sqrt(q11/q22), e2 = q22 + |q12| sqrt(q22/q11), radii 1/sqrt(e_i)
//               (= 2 sigma_x, 2 sigma_y when the moments are aligned).
//    cylindric paraboloid, cylinder (rectangle): the apex slides along the axis (local x, or y
//               for a cylindric paraboloid with k = [kx, 0]) to the centroid; half-widths as for
//               the ellipse with 3 M in place of 4 M (sqrt(3) sigma when aligned).
//    sphere needs |k| r <= 1 and cylinder |k| dy <= 1 (the rim of the hemisphere or half
//               cylinder): a longer radius is clamped to the largest double with |k| d <= 1.
#pragma once

#include <span>

#include <Eigen/Core>

#include "foothold/geometry/pose.h"
#include "foothold/patch/boundary.h"
#include "foothold/patch/patch.h"

namespace foothold {

/// The original's default coverage probability (bcp).
inline constexpr double kDefaultCoverageProbability = 0.95;

struct BoundaryFit {
  Boundary boundary;
  /// The patch pose with the origin possibly moved in the local xy plane and the frame possibly
  /// spun about the local z axis (see above); the surface itself is unchanged.
  Pose X_WL;
};

/// Fits a `boundary` for a patch of type `surface` with principal curvatures `k` (1/m, as in
/// Patch) at pose X_WL to `points_W` (m, world frame), with coverage probability in (0, 1].
/// @throws std::invalid_argument if the boundary is not allowed for the surface, k is not
///     finite, coverage_probability is not in (0, 1], there are fewer than 3 points, a point is
///     not finite, the points (after dropping outliers) lie at one location or on one line in
///     the local xy plane, or, for a quad, their convex hull has fewer than 4 vertices.
BoundaryFit FitBoundary(SurfaceType surface, const Eigen::Vector2d& k, const Pose& X_WL,
                        BoundaryType boundary, std::span<const Eigen::Vector3d> points_W,
                        double coverage_probability);

/// The largest axis-aligned ellipse inside the ellipse u^T (c^2 M)^-1 u <= 1 (M symmetric
/// positive definite, c > 0): its radii (dx, dy) as derived above.
Eigen::Vector2d AlignedRadiiInsideMomentEllipse(const Eigen::Matrix2d& M, double c);

}  // namespace foothold
