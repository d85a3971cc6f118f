#include "contact/angle_arcs.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace foothold::internal {
namespace {

// A forbidden open interval (lo, hi) of the line; the pieces of an arc that covers 0 = 2 pi
// extend past 0 or 2 pi so that those two points count as covered.
struct Piece {
  double lo;
  double hi;
};

// Which kind of point ends a valid interval: the end 0 or 2 pi of [0, 2 pi], or the end of a
// (shrunk) forbidden arc.
enum class EndKind { kDomain, kArc };

}  // namespace

double WrapAngle(double angle) {
  while (angle < 0.0) angle += kTwoPi;
  while (angle >= kTwoPi) angle -= kTwoPi;
  return angle;
}

std::vector<YawInterval> ComplementOfOpenArcs(std::span<const OpenArc> arcs) {
  // Every arc is shrunk by delta at both ends, the exact complement is taken, and each
  // resulting interval is shrunk back by delta at its arc ends. For arcs that overlap by at
  // least 2 delta = kArcMeetTolerance or are further apart than that this is the exact
  // complement; two arcs that overlap or are apart by less leave a gap that shrinks back to
  // one angle (its middle, or 0 or 2 pi if it ends there) instead of vanishing or staying a
  // sliver.
  constexpr double delta = 0.5 * kArcMeetTolerance;
  std::array<Piece, 2 * kMaxArcs> pieces;
  std::size_t count = 0;
  for (const OpenArc& arc : arcs.first(std::min(arcs.size(), kMaxArcs))) {
    const double length = arc.length - 2.0 * delta;
    if (length <= 0.0) continue;
    const double lo = WrapAngle(arc.start + delta);
    const double hi = lo + length;
    if (hi <= kTwoPi) {
      pieces[count++] = {lo, hi};
    } else {  // Covers 2 pi = 0: (lo, 2 pi] and [0, hi - 2 pi).
      pieces[count++] = {lo, kTwoPi + 1.0};
      pieces[count++] = {-1.0, hi - kTwoPi};
    }
  }
  std::sort(pieces.begin(), pieces.begin() + static_cast<std::ptrdiff_t>(count),
            [](const Piece& a, const Piece& b) { return a.lo < b.lo; });

  // At most one valid interval before each piece and one after the last.
  std::array<YawInterval, 2 * kMaxArcs + 1> out;
  std::size_t out_count = 0;
  const auto emit = [&](double a, EndKind a_kind, double b, EndKind b_kind) {
    double lo = a_kind == EndKind::kArc ? a + delta : a;
    double hi = b_kind == EndKind::kArc ? b - delta : b;
    if (hi - lo < kArcMeetTolerance) {  // Arcs that (nearly) meet: one angle.
      lo = hi = a_kind == EndKind::kDomain ? a : b_kind == EndKind::kDomain ? b : 0.5 * (a + b);
    }
    lo = std::clamp(lo, 0.0, kTwoPi);
    hi = std::clamp(hi, 0.0, kTwoPi);
    out[out_count++] = {lo, hi};
  };
  // Sweep: `frontier` is the first angle not yet known to be covered.
  double frontier = 0.0;
  EndKind frontier_kind = EndKind::kDomain;
  for (std::size_t i = 0; i < count; ++i) {
    const Piece& p = pieces[i];
    if (p.lo >= frontier) emit(frontier, frontier_kind, p.lo, EndKind::kArc);
    if (p.hi > frontier) {
      frontier = p.hi;
      frontier_kind = EndKind::kArc;
    }
  }
  if (frontier <= kTwoPi) emit(frontier, frontier_kind, kTwoPi, EndKind::kDomain);
  return {out.begin(), out.begin() + static_cast<std::ptrdiff_t>(out_count)};
}

}  // namespace foothold::internal
