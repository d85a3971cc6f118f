// Open arcs of angles on the circle and the closed complement of their union.
#pragma once

#include <cstddef>
#include <span>
#include <vector>

#include "foothold/contact/yaw_intervals.h"

namespace foothold::internal {

constexpr double kTwoPi = 2.0 * M_PI;

/// The open arc of angles (start, start + length) (rad), taken modulo 2 pi; 0 < length <= 2 pi.
/// A length of 2 pi is the whole circle but the single angle `start`.
struct OpenArc {
  double start = 0.0;
  double length = 0.0;
};

/// `angle` (rad, finite, within a few turns of [0, 2 pi)) reduced to [0, 2 pi).
double WrapAngle(double angle);

/// Forbidden arcs that overlap, or are apart, by less than this (rad) are taken to meet in a
/// point, and a forbidden arc shorter than this is ignored: rounding must neither erase a yaw
/// where the footprint touches the boundary, nor leave a sliver where it should be one yaw, nor
/// invent an isolated forbidden yaw.
constexpr double kArcMeetTolerance = 1e-12;

/// The most arcs ComplementOfOpenArcs accepts.
constexpr std::size_t kMaxArcs = 32;

/// The closed set [0, 2 pi] minus the union of `arcs` (at most kMaxArcs), as sorted, disjoint
/// closed intervals. 0 and 2 pi are the same angle: either both are in the result (as the end
/// of the first interval [0, b] and of the last [a, 2 pi]) or neither. Arcs that overlap or
/// are apart by less than kArcMeetTolerance leave the degenerate interval [m, m] in the middle
/// (at 0 or 2 pi when the gap ends there); arcs shorter than kArcMeetTolerance are dropped. No
/// arcs gives [[0, 2 pi]].
std::vector<YawInterval> ComplementOfOpenArcs(std::span<const OpenArc> arcs);

}  // namespace foothold::internal
