// How well a patch's points cover its boundary: the grid-cell test of Kanoulas and Vona (ICRA
// 2013; the original's PatchCoverage).
//
// In the local xy plane (heights ignored), with N points and boundary area a_b:
//  1. cells of side w tile the boundary's bounding box, enlarged to hold every point; the grid
//     has a cell corner at the origin (cell (i, j) = [i w, (i+1) w] x [j w, (j+1) w]).
//  2. w = cell_size_m, or, when that is 0, sqrt(bounding-box area / target_cells) (the boundary's
//     own box, so about target_cells cells cover it).
//  3. n_e = N w^2 / a_b points are expected per cell; t_i = inside_threshold n_e and
//     t_o = outside_threshold n_e.
//  4. per cell: a_i = min(A / w^2, 1), A the exact area of the cell inside the boundary
//     (CellOverlapArea), a_o = 1 - a_i; i_c and o_c count its points inside (Boundary::Contains)
//     and outside the boundary.
//  5. a cell is good iff i_c >= round(a_i t_i) and o_c <= round(a_o t_o).
//  6. e_o counts the cells entirely outside the boundary (A = 0) with no points, n_c all cells and
//     n_g the good ones; the coverage is (n_g - e_o) / (n_c - e_o) in [0, 1].
//  7. with a finite ball (CoverageOptions::ball_center_W, ball_radius_m: the points are N(c, r),
//     as FitAtSeed gathers them): a cell with no points that is not good and lies entirely farther
//     than r from c's projection onto the local xy plane is unreachable (u): no point of the ball
//     can project there (the projection is 1-Lipschitz), so its emptiness is the neighborhood's
//     shape, not a hole in the surface (a rectangle bounding a disc of points has four such
//     corners). The coverage is then (n_g - e_o) / (n_c - e_o - u), never lower than without
//     the ball; a hole within the ball's reach still counts.
//  8. with a ball, a cell that the disc D of radius r about c's projection partly covers (its
//     nearest point within r, its farthest beyond) expects points only over its part in D: rule
//     5's inside share is a_i = min(A, A_D) / w^2, A_D the exact area of the cell in D
//     (DiskRectangleArea). Points of the ball project into D, so the cell's part outside D holds
//     none whatever the surface; min(A, A_D) bounds the area of the cell in both the boundary
//     and D from above, so the test asks no fewer points than that area would. The outside share
//     a_o stays 1 - A / w^2. A cell at the ball's edge is then no longer failed for the ball's
//     shape (a rectangle bounding a disc of points has a ring of them), and the rule, like 7,
//     never lowers the coverage: it only lowers thresholds.
// The original keeps a patch when the coverage is at least 0.75. When n_e is small the
// thresholds round to 0 and every cell passes: give at least a few points per cell (N >= 2 or 3
// times target_cells).
#pragma once

#include <limits>
#include <span>

#include <Eigen/Core>

#include "foothold/patch/patch.h"

namespace foothold {

struct CoverageOptions {
  /// Cell side w (m); 0: sqrt(boundary bounding-box area / target_cells).
  double cell_size_m = 0;
  /// Cells over the boundary's bounding box when cell_size_m is 0 (the original's nc = 50).
  int target_cells = 50;
  /// t_i / n_e and t_o / n_e (the original's 0.5 and 0.5).
  double inside_threshold = 0.5;
  double outside_threshold = 0.5;
  /// The ball the points were gathered in, for rules 7 and 8: its centre c (m, world frame),
  /// finite, and its radius r (m), >= 0; infinity (the default) means no ball: no cell is
  /// unreachable (the original's test). FitAtSeed sets both to each seed's.
  Eigen::Vector3d ball_center_W = Eigen::Vector3d::Zero();
  double ball_radius_m = std::numeric_limits<double>::infinity();
};

/// The counts behind a coverage value.
struct CoverageResult {
  double coverage = 0.0;           ///< (n_g - e_o) / (n_c - e_o - u), in [0, 1].
  int cells = 0;                   ///< n_c.
  int good_cells = 0;              ///< n_g.
  int empty_outside_cells = 0;     ///< e_o.
  int unreachable_cells = 0;       ///< u (rule 7; 0 without a ball).
  double cell_size_m = 0.0;        ///< w (m).
  double expected_per_cell = 0.0;  ///< n_e.
};

/// The coverage test above for `points_W` (m, world frame) against `patch`.
/// @throws std::invalid_argument if points_W is empty or holds a non-finite point, an option is
///     out of range (cell_size_m < 0 or not finite, target_cells < 1, thresholds < 0 or not
///     finite, a ball centre not finite, ball_radius_m < 0 or NaN), or the grid over the
///     boundary would have more than 10^7 cells.
CoverageResult ComputeCoverage(const Patch& patch, std::span<const Eigen::Vector3d> points_W,
                               const CoverageOptions& options = {});

/// ComputeCoverage(...).coverage.
double Coverage(const Patch& patch, std::span<const Eigen::Vector3d> points_W,
                const CoverageOptions& options = {});

}  // namespace foothold
