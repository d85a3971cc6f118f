#include "contact/ellipse_crossings.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>

#include "contact/angle_arcs.h"

namespace foothold::internal {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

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
    tol_ = kTouchTolerance * (std::abs(implicit) + spread + r1_);
    slope_tol_ = kTouchTolerance * (r1_ + 4.0 * std::abs(c2_));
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

void AddOffCenterEllipseArcs(OutsideArcs& out, double a, double b, const Eigen::Vector2d& o,
                             double r, const DoubleDouble& r2) {
  EllipseCrossings(a, b, o, r, r2).AddArcs(out);
}

}  // namespace foothold::internal
