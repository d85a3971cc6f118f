// Where a circle runs outside a patch boundary.
//
// Every corner of a yawed rectangle footprint moves on one circle, of radius |(hx, hy)| about
// the footprint's centre, so the yaws at which a corner is outside the boundary are the angles
// at which that circle is outside, shifted by the corner's own polar angle (yaw_intervals.cpp).
#pragma once

#include <array>
#include <cstddef>
#include <limits>

#include <Eigen/Core>

#include "contact/angle_arcs.h"
#include "contact/compensated.h"
#include "foothold/patch/boundary.h"

namespace foothold::internal {

/// Relative tolerance below which a circle is taken to touch the boundary exactly (16 machine
/// epsilons of the lengths involved: see CircleOutsideArcs).
inline constexpr double kTouchTolerance = 16.0 * std::numeric_limits<double>::epsilon();

/// Room for the outside arcs of one circle: a polygon gives at most one per edge (4), an
/// ellipse at most 2 (its crossing equation has at most 4 roots).
constexpr std::size_t kMaxOutsideArcs = 8;

/// The open arcs of angles psi (rad) at which center + radius (cos psi, sin psi) is outside a
/// boundary (Implicit > 0), or `all` when it is outside at every psi.
struct OutsideArcs {
  std::array<OpenArc, kMaxOutsideArcs> arcs;
  std::size_t count = 0;
  bool all = false;

  /// Appends the arc (start, start + length); ignores length <= 0. Should rounding ever produce
  /// more arcs than there is room for, the extra arc is merged into the last one (which can
  /// only forbid more, never less).
  void Add(double start, double length);
};

/// Outside arcs of the circle of `radius_m` > 0 about `center_m` (patch local xy) for
/// `boundary`, exact up to rounding:
///  - polygon edge and circle boundary: closed form, one arc per edge (circle: per boundary);
///  - ellipse about the origin: closed form (the paper's intersection points, Sec. IV-B);
///  - ellipse off the origin: the crossings of the degree-2 trigonometric polynomial
///      f(psi) = (cx + r cos psi)^2 / a^2 + (cy + r sin psi)^2 / b^2 - 1,
///    isolated by subdivision certified with the bound |f''| <= M2 and polished by safeguarded
///    Newton (AddOffCenterEllipseArcs, ellipse_crossings.h).
/// `radius_squared_m2` is radius_m^2 to double-double precision (e.g. hx^2 + hy^2 formed exactly):
/// the closed forms decide near-tangencies from squared lengths, where it keeps the foot's size
/// from being rounded twice. A circle that reaches the boundary only tangentially (its excursion
/// past, or its depth inside, is within 16 machine epsilons of the lengths involved) is treated
/// as touching exactly: touching from inside forbids nothing, touching from outside leaves only
/// the touching angle (an arc of length 2 pi). Polygons and circles: lengths of any size (each
/// arc is computed at its own scale); ellipses off the origin: lengths between about 1e-150 and
/// 1e150 m.
OutsideArcs CircleOutsideArcs(const Boundary& boundary, const Eigen::Vector2d& center_m,
                              double radius_m, const DoubleDouble& radius_squared_m2);

}  // namespace foothold::internal
