#include "contact/circle_outside.h"

#include <algorithm>
#include <cmath>

#include "contact/ellipse_crossings.h"
#include "contact/polygon_boundary.h"

namespace foothold::internal {
namespace {

// ---------------------------------------------------------------------------------------------
// Closed forms. Each one writes the outside condition as  R cos(psi - theta) > c  and returns
// the arc  (theta - h, theta + h),  h = acos(c / R) = 2 atan2(sqrt(R - c), sqrt(R + c)), with
// R - c and R + c formed without cancellation where possible.

// Scales a double-double by 2^k (exact unless it underflows).
DoubleDouble Scaled(const DoubleDouble& x, int k) {
  return {std::ldexp(x.hi, k), std::ldexp(x.lo, k)};
}

// r^2 2^(2k) to double-double precision, for r_scaled = r 2^k: the given r2 = r^2 scaled where it
// neither overflowed nor lost digits to underflow, else r_scaled^2.
DoubleDouble ScaledSquare(const DoubleDouble& r2, double r_scaled, int k) {
  if (std::isfinite(r2.hi) && r2.hi >= 0x1p-916) return Scaled(r2, 2 * k);
  return TwoProduct(r_scaled, r_scaled);
}

// Polygon edge from vertex v to vertex w, inside to its left. With e = w - v and
// n = (e_y, -e_x) / |e| the unit outward normal, the point u = o + r (cos psi, sin psi) is
// outside when r cos(psi - theta_n) > c, where c = Cross(v - o, e) / |e| = (distance of the
// line) - n . o is the offset's signed clearance from the line through the two vertices. c is
// formed to double-double precision, so that r - c is exact to about eps r even for a small
// foot far from the patch origin.
//
// The arc depends only on the direction of e and on r and c up to a common scale, so each is
// scaled by a power of two (exactly): e to a largest component in [1/2, 1), then r and c to a
// larger one in [1, 2). The squares below thus neither overflow nor, where r and c are close,
// underflow, whatever the sizes (found by fuzz/contact_fuzzer.cpp: an edge longer than 1e154 m
// overflowed |e|^2, and the edge was skipped). Lengths above 2^1020 m are first scaled down so
// that the differences cannot overflow.
void AddEdgeArc(OutsideArcs& out, Eigen::Vector2d v, Eigen::Vector2d w, Eigen::Vector2d o, double r,
                DoubleDouble r2) {
  const double largest =
      std::max({v.cwiseAbs().maxCoeff(), w.cwiseAbs().maxCoeff(), o.cwiseAbs().maxCoeff(), r});
  if (largest > 0x1p1020) {
    const int k = 1020 - std::ilogb(largest);
    v *= std::ldexp(1.0, k);
    w *= std::ldexp(1.0, k);
    o *= std::ldexp(1.0, k);
    r = std::ldexp(r, k);
    r2 = ScaledSquare(r2, r, k);
  }
  const DoubleDouble ex_m = TwoSum(w.x(), -v.x());
  const DoubleDouble ey_m = TwoSum(w.y(), -v.y());
  const int ke = -1 - std::ilogb(std::max(std::abs(ex_m.hi), std::abs(ey_m.hi)));
  const DoubleDouble ex = Scaled(ex_m, ke);
  const DoubleDouble ey = Scaled(ey_m, ke);
  const DoubleDouble dx = TwoSum(v.x(), -o.x());
  const DoubleDouble dy = TwoSum(v.y(), -o.y());
  // Cross(d, e) = dx ey - dy ex; the lo * lo terms are below double-double precision.
  const DoubleDouble cross_m = Add(Add(TwoProduct(dx.hi, ey.hi), TwoProduct(-dy.hi, ex.hi)),
                                   dx.hi * ey.lo + dx.lo * ey.hi - dy.hi * ex.lo - dy.lo * ex.hi);
  const DoubleDouble e2 = Add(Square(ex), Square(ey));  // |e|^2
  const double length = std::sqrt(e2.value());
  // r and c (= cross / |e|, |e| in [1/2, 2)) scaled to a larger one in [1, 2). Where both are 0
  // (a foot that the scaling above took below the smallest double, on the line) the circle is a
  // point on the line: never beyond it (found by fuzz/contact_fuzzer.cpp: ilogb(0) is INT_MIN,
  // whose negation overflowed).
  const double larger = std::max(r, std::abs(cross_m.hi / length));
  if (larger == 0.0) return;
  const int kc = -std::ilogb(larger);
  const DoubleDouble cross = Scaled(cross_m, kc);
  r = std::ldexp(r, kc);
  r2 = ScaledSquare(r2, r, kc);
  const double c_hi = cross.hi / length;
  const double c_lo = (std::fma(-c_hi, length, cross.hi) + cross.lo) / length;
  // excess = r - c (how far the circle reaches past the line) and depth = r + c (how far it
  // reaches back inside); where one cancels it is formed as (r^2 - c^2) / (r -+ c).
  // r^2 - c^2 = (r^2 |e|^2 - Cross^2) / |e|^2, which also spares it the rounding of |e|.
  const double r2_minus_c2 = Add(Multiply(r2, e2), Negate(Square(cross))).value() / e2.value();
  const double excess = c_hi > 0.0 ? r2_minus_c2 / (r + c_hi) : (r - c_hi) - c_lo;
  const double depth = c_hi < 0.0 ? r2_minus_c2 / (r - c_hi) : (r + c_hi) + c_lo;
  const double tol = kTouchTolerance * (r + std::abs(c_hi));
  if (excess <= tol) return;  // Never beyond this edge's line (or touches it from inside).
  if (depth < -tol) {         // Always beyond it.
    out.all = true;
    return;
  }
  const double theta = std::atan2(-ex.hi, ey.hi);
  if (depth <= tol) {  // Touches the line from outside: inside only at psi = theta + pi.
    out.Add(theta + M_PI, kTwoPi);
    return;
  }
  const double h = 2.0 * std::atan2(std::sqrt(excess), std::sqrt(depth));
  out.Add(theta - h, 2.0 * h);
}

// Circle boundary of radius R: with m = |o| and theta the direction of o,
// |o + r u(psi)|^2 = m^2 + r^2 + 2 m r cos(psi - theta) > R^2, i.e. cos(psi - theta) > k with
// 1 - k = ((m + r)^2 - R^2) / (2 m r) and 1 + k = (R^2 - (m - r)^2) / (2 m r). Both numerators
// are formed from m^2, r^2 and m r = sqrt(m^2 r^2) to double-double precision.
void AddCircleBoundaryArc(OutsideArcs& out, double radius, const Eigen::Vector2d& o, double r,
                          const DoubleDouble& r2) {
  const DoubleDouble m2 = Add(TwoProduct(o.x(), o.x()), TwoProduct(o.y(), o.y()));
  const double m = std::sqrt(m2.value());
  const DoubleDouble mr = Sqrt(Multiply(m2, r2));
  const DoubleDouble two_mr{2.0 * mr.hi, 2.0 * mr.lo};
  const DoubleDouble sum = Add(m2, r2);
  const DoubleDouble radius2 = TwoProduct(radius, radius);
  const double far2 = Add(Add(sum, two_mr), Negate(radius2)).value();   // (m + r)^2 - R^2
  const double near2 = Add(Add(radius2, Negate(sum)), two_mr).value();  // R^2 - (m - r)^2
  // Lengths: the farthest point's excess m + r - R, the nearest point's depth R - |m - r|.
  const double tol = kTouchTolerance * (r + std::abs(m - radius));
  if (far2 <= tol * (m + r + radius)) return;  // The farthest point is inside.
  const double near_scale = tol * (radius + std::abs(m - r));
  if (near2 < -near_scale) {  // Even the nearest point, at psi = theta + pi, is outside.
    out.all = true;
    return;
  }
  const double theta = std::atan2(o.y(), o.x());
  if (near2 <= near_scale) {  // Touches from outside at the nearest point.
    out.Add(theta + M_PI, kTwoPi);
    return;
  }
  const double h = 2.0 * std::atan2(std::sqrt(far2), std::sqrt(near2));
  out.Add(theta - h, 2.0 * h);
}

// Ellipse about the circle's centre, semi-axes major > minor along directions theta and
// theta + pi/2. The circle of radius r (minor < r < major) meets it where
// x^2 = major^2 (r^2 - minor^2) / (major^2 - minor^2), y^2 = minor^2 (major^2 - r^2) / (...),
// i.e. at +-psi and pi +- psi from the major axis, tan psi = minor sqrt(major^2 - r^2) /
// (major sqrt(r^2 - minor^2)); the circle is inside near the major axis. The squared
// differences are formed to double-double precision.
void AddCenteredEllipseArcs(OutsideArcs& out, double a, double b, double r,
                            const DoubleDouble& r2) {
  const double major = std::max(a, b);
  const double minor = std::min(a, b);
  const double theta = a > b ? 0.0 : 0.5 * M_PI;
  const double inner = Add(r2, Negate(TwoProduct(minor, minor))).value();  // r^2 - minor^2
  const double outer = Add(TwoProduct(major, major), Negate(r2)).value();  // major^2 - r^2
  const double tol = kTouchTolerance * r;
  if (inner <= tol * (r + minor)) return;  // Inside (or touching the minor vertices).
  if (outer < -tol * (r + major)) {
    out.all = true;
    return;
  }
  double psi = 0.0;  // r within tol of major: touches from outside at the major vertices.
  if (outer > tol * (r + major)) {
    psi = std::atan2(minor * std::sqrt(outer), major * std::sqrt(inner));
  }
  out.Add(theta + psi, M_PI - 2.0 * psi);
  out.Add(theta + M_PI + psi, M_PI - 2.0 * psi);
}

}  // namespace

void OutsideArcs::Add(double start, double length) {
  if (!(length > 0.0)) return;
  if (count < arcs.size()) {
    arcs[count++] = {start, std::min(length, kTwoPi)};
    return;
  }
  OpenArc& last = arcs[count - 1];
  last.length = std::min(kTwoPi, std::max(last.length, start + length - last.start));
}

OutsideArcs CircleOutsideArcs(const Boundary& boundary, const Eigen::Vector2d& center_m,
                              double radius_m, const DoubleDouble& radius_squared_m2) {
  OutsideArcs out;
  const auto d = boundary.parameters();
  if (boundary.type() == BoundaryType::kRectangle || boundary.type() == BoundaryType::kQuad) {
    const std::array<Eigen::Vector2d, 4> v = PolygonVertices(boundary);
    for (std::size_t i = 0; i < 4 && !out.all; ++i) {
      AddEdgeArc(out, v[i], v[(i + 1) % 4], center_m, radius_m, radius_squared_m2);
    }
    return out;
  }
  // The arcs of circles and ellipses depend on the lengths only up to a common scale: where the
  // largest is above 2^500 m or below 2^-500 m, they are scaled by a power of two (exactly, but
  // for lengths 2^-1000 times smaller) to a largest in [1, 2), so that their squares neither
  // overflow nor underflow.
  const double largest = std::max({std::abs(center_m.x()), std::abs(center_m.y()), radius_m, d[0],
                                   boundary.type() == BoundaryType::kEllipse ? d[1] : 0.0});
  const int k = largest > 0x1p500 || largest < 0x1p-500 ? -std::ilogb(largest) : 0;
  const double s = std::ldexp(1.0, k);
  const double a = d[0] * s;
  const Eigen::Vector2d o = center_m * s;
  const double r = radius_m * s;
  const DoubleDouble r2 = ScaledSquare(radius_squared_m2, r, k);
  if (boundary.type() == BoundaryType::kCircle) {
    AddCircleBoundaryArc(out, a, o, r, r2);
    return out;
  }
  const double b = d[1] * s;
  if (a == b) {
    AddCircleBoundaryArc(out, a, o, r, r2);
  } else if (o.x() == 0.0 && o.y() == 0.0) {
    AddCenteredEllipseArcs(out, a, b, r, r2);
  } else {
    AddOffCenterEllipseArcs(out, a, b, o, r, r2);
  }
  return out;
}

}  // namespace foothold::internal
