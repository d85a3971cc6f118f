#include "contact/circle_outside.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "contact/polygon_boundary.h"

namespace foothold::internal {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
// Relative tolerance below which a circle is taken to touch the boundary exactly.
constexpr double kTouch = 16.0 * kEps;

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
  // r and c (= cross / |e|, |e| in [1/2, 2)) scaled to a larger one in [1, 2).
  const int kc = -std::ilogb(std::max(r, std::abs(cross_m.hi / length)));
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
  const double tol = kTouch * (r + std::abs(c_hi));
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
  const double tol = kTouch * (r + std::abs(m - radius));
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
  const double tol = kTouch * r;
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

// ---------------------------------------------------------------------------------------------
// Ellipse off the circle's centre.
//
// f(psi) = (ox + r cos psi)^2 / a^2 + (oy + r sin psi)^2 / b^2 - 1
//        = C0 + C1 cos psi + S1 sin psi + C2 cos 2 psi,
// C0 = ox^2/a^2 + oy^2/b^2 - 1 + r^2 (1/a^2 + 1/b^2) / 2, C1 = 2 r ox / a^2, S1 = 2 r oy / b^2,
// C2 = r^2 (1/a^2 - 1/b^2) / 2. It has at most 4 roots in a turn (a quartic in tan(psi/2)), and
// |f''| <= M2 = sqrt(C1^2 + S1^2) + 4 |C2|.
//
// The turn is cut into kGridCells cells; a cell [l, r] of width h is settled when
//  (i)  f is monotone on it: |f'(l) + f'(r)| / 2 > M2 h / 2 (as f' is M2-Lipschitz, f' keeps
//       the sign of f'(l) + f'(r) on the cell); then it holds a crossing exactly when f(l) and
//       f(r) differ in sign, which Newton (on tan of the half angle, so without trigonometric
//       calls) safeguarded by bisection polishes to rounding;
//  (ii) f keeps its sign on it: f(l), f(r) share a sign and min(|f(l)|, |f(r)|) > M2 h^2 / 8
//       (f lies within M2 h^2 / 8 of its chord);
// both with margins for rounding. Otherwise it is halved. A cell narrower than kMinCell that is
// still unsettled holds a near-tangency: its extremum (a sign change of f') is located by
// bisection and decides whether the cell holds two crossings, one touching point or none.
// Every crossing is thus found, and no crossing is reported that f does not have (up to the
// touch tolerance).
//
// Near a tangency a crossing is ill-conditioned (it moves like the square root of an error in
// f), and f in double is only good to a few eps of its terms. So where |f| is within that
// rounding a sample's side is decided by f in double-double, and a crossing whose double root
// is uncertain by more than 1e-12 rad (rounding / |f'|) is re-solved on its cell in
// double-double. C0 = Implicit(offset) + ... is formed in double-double too.
constexpr int kGridCells = 16;
constexpr double kMinCell = 1e-10;  // rad
constexpr int kMaxStack = 64;
// Most halvings per circle (a quartic has at most 4 crossings, so a handful of near-tangencies
// need at most ~40 each); past it the cells left are treated as near-tangencies. Only values at
// the edge of the double range come near it.
constexpr int kMaxSplits = 100000;

struct UnitGrid {
  std::array<double, kGridCells + 1> c;
  std::array<double, kGridCells + 1> s;
};

const UnitGrid& Grid() {
  static const UnitGrid grid = [] {
    UnitGrid g;
    for (int k = 0; k < kGridCells; ++k) {
      const double psi = kTwoPi * k / kGridCells;
      g.c[static_cast<std::size_t>(k)] = std::cos(psi);
      g.s[static_cast<std::size_t>(k)] = std::sin(psi);
    }
    g.c[kGridCells] = g.c[0];  // 2 pi is 0: the same values close the turn.
    g.s[kGridCells] = g.s[0];
    return g;
  }();
  return grid;
}

// f and f' at one angle, with the angle's unit vector.
struct Sample {
  double psi;
  double c;
  double s;
  double v;      // f
  double d;      // f'
  bool outside;  // f > 0, decided in double-double where |f| is within its rounding
  bool Outside() const { return outside; }
};

class EllipseCrossings {
 public:
  EllipseCrossings(double a, double b, const Eigen::Vector2d& o, double r,
                   const DoubleDouble& radius_squared)
      : a_(a), b_(b), ox_(o.x()), oy_(o.y()), r_(Sqrt(radius_squared)) {
    const double r2 = radius_squared.value();
    const double ia2 = 1.0 / (a * a);
    const double ib2 = 1.0 / (b * b);
    // C0 = Implicit(o) + r^2 (1/a^2 + 1/b^2) / 2, with Implicit(o) = (ox/a)^2 + (oy/b)^2 - 1
    // to double-double precision: near a tangency f is small, and for a small foot far from the
    // origin Implicit(o) is a small difference of terms of order 1.
    const double implicit =
        Add(Add(Square(Divide(o.x(), a)), Square(Divide(o.y(), b))), -1.0).value();
    const double spread = r2 * (ia2 + ib2);
    c0_ = implicit + 0.5 * spread;
    c1_ = 2.0 * r * o.x() * ia2;
    s1_ = 2.0 * r * o.y() * ib2;
    c2_ = 0.5 * r2 * (ia2 - ib2);
    r1_ = std::hypot(c1_, s1_);
    m2_ = r1_ + 4.0 * std::abs(c2_);
    m3_ = r1_ + 8.0 * std::abs(c2_);
    // Rounding in f and f' (a few eps of the terms' sizes); also the touch tolerance.
    tol_ = kTouch * (std::abs(implicit) + spread + r1_);
    slope_tol_ = kTouch * (r1_ + 4.0 * std::abs(c2_));
  }

  void AddArcs(OutsideArcs& out) {
    out_ = &out;
    // Beyond the double range (lengths far outside the documented 1e-150 .. 1e150 m, e.g. an
    // ellipse 1e-320 m wide) the coefficients overflow; no yaw is certified to fit there. Found
    // by fuzz/contact_fuzzer.cpp, which hung here: with NaN coefficients no cell ever settled.
    if (!std::isfinite(c0_) || !std::isfinite(r1_) || !std::isfinite(c2_) || !std::isfinite(m2_) ||
        !std::isfinite(m3_) || !std::isfinite(tol_) || !std::isfinite(slope_tol_)) {
      out.all = true;
      return;
    }
    splits_left_ = kMaxSplits;
    if (c0_ + r1_ + std::abs(c2_) <= tol_) return;  // max f <= 0: always inside.
    if (c0_ - r1_ - std::abs(c2_) > tol_) {         // min f > 0: always outside.
      out.all = true;
      return;
    }
    const UnitGrid& grid = Grid();
    Sample left = At(0.0, grid.c[0], grid.s[0]);
    outside_at_zero_ = left.Outside();
    outside_ = outside_at_zero_;
    wrap_open_ = outside_at_zero_;
    for (int k = 1; k <= kGridCells; ++k) {
      const auto i = static_cast<std::size_t>(k);
      const Sample right =
          At(k == kGridCells ? kTwoPi : kTwoPi * k / kGridCells, grid.c[i], grid.s[i]);
      SettleCell(left, right);
      left = right;
    }
    if (outside_at_zero_) {
      if (wrap_open_) {  // Never left the outside.
        out.all = true;
      } else {
        AddArc(enter_, first_leave_ + kTwoPi - enter_);
      }
    }
  }

 private:
  // f and f' at psi = atan2(s, c), with `outside` from f in double (see At).
  Sample Plain(double psi, double c, double s) const {
    const double v = c0_ + c1_ * c + s1_ * s + c2_ * (c - s) * (c + s);
    return {psi, c, s, v, s1_ * c - c1_ * s - 4.0 * c2_ * c * s, v > 0.0};
  }
  // As Plain, with the side decided in double-double where |f| is within its rounding: the
  // cells' ends must be on the right side even next to a tangency.
  Sample At(double psi, double c, double s) const {
    Sample p = Plain(psi, c, s);
    if (std::abs(p.v) <= tol_) p.outside = PreciseValue(c, s) > 0.0;
    return p;
  }
  // The sample halfway (in angle) between two samples less than pi apart.
  Sample Mid(const Sample& l, const Sample& r) const {
    const double c = l.c + r.c;
    const double s = l.s + r.s;
    const double n = std::sqrt(c * c + s * s);
    return At(0.5 * (l.psi + r.psi), c / n, s / n);
  }

  // Sweep events, in increasing psi.
  void Enter(double psi) {
    outside_ = true;
    enter_ = psi;
  }
  void Leave(double psi) {
    if (wrap_open_) {  // Ends the arc that runs through psi = 0; added at the end of the turn.
      first_leave_ = psi;
      wrap_open_ = false;
    } else {
      AddArc(enter_, psi - enter_);
    }
    outside_ = false;
  }

  // Adds an outside arc unless f stays within the touch tolerance on it: rounding turns a
  // circle that touches the ellipse from inside into a sliver of "outside" of width about
  // sqrt(rounding / |f''|), which is a touch. The test bounds f on the arc by Taylor's theorem
  // about its middle m, with f'' <= f''(m) + M3 |t| (|f'''| <= M3 = sqrt(C1^2 + S1^2) + 8 |C2|).
  void AddArc(double start, double length) {
    if (!(length > 0.0)) return;
    const double half = 0.5 * length;
    const double mid = start + half;
    const Sample m = Plain(mid, std::cos(mid), std::sin(mid));
    const double f2 = -c1_ * m.c - s1_ * m.s - 4.0 * c2_ * (m.c - m.s) * (m.c + m.s);
    const double bend = std::max(0.0, f2 + m3_ * half);
    if (m.v + std::abs(m.d) * half + 0.5 * bend * half * half <= tol_) return;
    out_->Add(start, length);
  }
  void Cross(const Sample& l, double psi) {
    if (l.Outside()) {
      Leave(psi);
    } else {
      Enter(psi);
    }
  }

  void SettleCell(const Sample& l0, const Sample& r0) {
    int top = 0;
    stack_[top++] = {l0, r0};
    while (top > 0) {
      const auto [l, r] = stack_[--top];
      const double h = r.psi - l.psi;
      if (std::abs(l.d + r.d) * 0.5 > 0.5 * m2_ * h + slope_tol_) {  // (i) monotone.
        if (l.Outside() != r.Outside()) Cross(l, Polish(l, r));
        continue;
      }
      if (l.Outside() == r.Outside() &&
          std::min(std::abs(l.v), std::abs(r.v)) > 0.125 * m2_ * h * h + tol_) {
        continue;  // (ii) no crossing.
      }
      if (h < kMinCell || top + 2 > kMaxStack || --splits_left_ < 0) {
        NearTangency(l, r);
        continue;
      }
      const Sample m = Mid(l, r);
      stack_[top++] = {m, r};  // Left half first: events stay in increasing psi.
      stack_[top++] = {l, m};
    }
  }

  // A crossing in a cell where f is monotone. Newton runs on t = tan((psi - l) / 2), which
  // gives the unit vector at psi without trigonometric calls,
  //   (cos psi, sin psi) = Rz(l) (1 - t^2, 2 t) / (1 + t^2),   d psi / dt = 2 / (1 + t^2),
  // from the secant point, kept inside the shrinking bracket by bisection.
  double Polish(const Sample& l, const Sample& r) const {
    // t at the cell's right end: tan(h / 2) = sin h / (1 + cos h), h < pi.
    const double t_r = (l.c * r.s - l.s * r.c) / (1.0 + l.c * r.c + l.s * r.s);
    const bool lo_outside = l.Outside();
    double lo = 0.0;
    double hi = t_r;
    double t = l.v == r.v ? 0.5 * t_r : std::clamp(t_r * l.v / (l.v - r.v), lo, hi);
    double slope = 0.5 * (l.d + r.d);
    for (int i = 0; i < 64; ++i) {
      const double w = 1.0 / (1.0 + t * t);
      const double ux = (1.0 - t * t) * w;
      const double uy = 2.0 * t * w;
      const Sample p = Plain(0.0, l.c * ux - l.s * uy, l.s * ux + l.c * uy);
      slope = p.d;
      (p.Outside() == lo_outside ? lo : hi) = t;
      double next = t - p.v / (2.0 * w * p.d);
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      // One more (quadratically convergent) step is taken after the step falls below this.
      const bool done = std::abs(next - t) <= 1e-14 * t_r || hi - lo <= 4.0 * kEps * t_r;
      t = next;
      if (done) break;
    }
    const double psi = l.psi + 2.0 * std::atan(t);
    // In double the root is good to about tol / |f'|. Near a tangency f' is small: there it is
    // re-solved on the cell with f in double-double (the ends' sides are decided that way).
    return tol_ > 1e-12 * std::abs(slope) ? RefineRoot(l, r, psi) : psi;
  }

  // f to double-double precision at the unit vector (c, s) (returned as a double: its rounding
  // is then relative to f itself). (c, s) is rescaled by 1 / |(c, s)| (to first order in its
  // rounding), so that its residual error only moves the point along the circle.
  double PreciseValue(double c, double s) const {
    const double norm_error = Add(Add(TwoProduct(c, c), TwoProduct(s, s)), -1.0).value();
    const DoubleDouble r = Multiply(r_, {1.0, -0.5 * norm_error});  // r / |(c, s)|
    const DoubleDouble x = Add(Multiply(r, {c, 0.0}), ox_);
    const DoubleDouble y = Add(Multiply(r, {s, 0.0}), oy_);
    const auto over = [](const DoubleDouble& v, double d) {
      const double q = v.hi / d;
      return DoubleDouble{q, (std::fma(-q, d, v.hi) + v.lo) / d};
    };
    return Add(Add(Square(over(x, a_)), Square(over(y, b_))), -1.0).value();
  }

  // The crossing in the cell [l, r] (whose ends are on either side), by Newton from `psi`
  // safeguarded by bisection, on f in double-double.
  double RefineRoot(const Sample& l, const Sample& r, double psi) const {
    double lo = l.psi;
    double hi = r.psi;
    const bool lo_outside = l.Outside();
    double x = std::clamp(psi, lo, hi);
    for (int i = 0; i < 64; ++i) {
      const double c = std::cos(x);
      const double s = std::sin(x);
      const double v = PreciseValue(c, s);
      ((v > 0.0) == lo_outside ? lo : hi) = x;
      double next = x - v / Plain(x, c, s).d;
      if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
      const bool done = std::abs(next - x) <= 4.0 * kEps || hi - lo <= 8.0 * kEps;
      x = next;
      if (done) break;
    }
    return x;
  }

  // Bisection between samples on either side of the boundary.
  double Bisect(Sample l, Sample r) const {
    const bool l_outside = l.Outside();
    while (r.psi - l.psi > 2.0 * kEps * kTwoPi) {
      const Sample m = Mid(l, r);
      if (m.psi <= l.psi || m.psi >= r.psi) break;
      (m.Outside() == l_outside ? l : r) = m;
    }
    return 0.5 * (l.psi + r.psi);
  }

  // A cell narrower than kMinCell that (i) and (ii) could not settle.
  void NearTangency(const Sample& l, const Sample& r) {
    if (l.Outside() != r.Outside()) {
      Cross(l, Bisect(l, r));
      return;
    }
    // Same side at both ends: only a minimum inside the cell (when outside) or a maximum (when
    // inside) can make f cross or touch zero. Locate it by bisection on the sign of f'.
    if ((l.d > 0.0) == (r.d > 0.0)) return;
    const bool maximum = l.d > 0.0;
    if (maximum == l.Outside()) return;
    Sample lo = l;
    Sample hi = r;
    const bool lo_rising = l.d > 0.0;
    while (hi.psi - lo.psi > 2.0 * kEps * kTwoPi) {
      const Sample m = Mid(lo, hi);
      if (m.psi <= lo.psi || m.psi >= hi.psi) break;
      ((m.d > 0.0) == lo_rising ? lo : hi) = m;
    }
    if (l.Outside()) {  // Outside at both ends, a minimum between: does f dip inside?
      const Sample& e = lo.v < hi.v ? lo : hi;
      if (e.v < -tol_) {
        Leave(Bisect(l, e));
        Enter(Bisect(e, r));
      } else if (e.v <= tol_) {  // Touches: inside only at the minimum.
        Leave(e.psi);
        Enter(e.psi);
      }
    } else {  // Inside at both ends, a maximum between: does f poke outside?
      const Sample& e = lo.v > hi.v ? lo : hi;
      if (e.v > tol_) {
        Enter(Bisect(l, e));
        Leave(Bisect(e, r));
      }
    }
  }

  double a_, b_, ox_, oy_;
  DoubleDouble r_;  // The circle's radius to double-double precision.
  // f = c0 + c1 cos + s1 sin + c2 cos 2 psi; r1 = |(c1, s1)|; m2, m3 bound |f''|, |f'''|.
  double c0_ = 0.0, c1_ = 0.0, s1_ = 0.0, c2_ = 0.0, r1_ = 0.0, m2_ = 0.0, m3_ = 0.0;
  double tol_ = 0.0, slope_tol_ = 0.0;
  // Cells still to settle (depth-first; left uninitialized, it is written before it is read).
  struct Cell {
    Sample l;
    Sample r;
  };
  std::array<Cell, kMaxStack> stack_;
  OutsideArcs* out_ = nullptr;
  int splits_left_ = kMaxSplits;
  bool outside_at_zero_ = false;
  bool outside_ = false;
  bool wrap_open_ = false;  // The arc through psi = 0 has not been closed yet.
  double enter_ = 0.0;
  double first_leave_ = 0.0;
};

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
    EllipseCrossings(a, b, o, r, r2).AddArcs(out);
  }
  return out;
}

}  // namespace foothold::internal
