// Error-free transformations for the few sums that decide a tangency: where a corner circle
// nearly touches an edge or a conic, the gap is a small difference of large terms, and plain
// rounding (about eps |offset|) would swamp it for a small foot far from the patch origin.
#pragma once

#include <cmath>

namespace foothold::internal {

/// hi + lo represents a value to about twice double precision (|lo| <= ulp(hi) / 2).
struct DoubleDouble {
  double hi = 0.0;
  double lo = 0.0;
  double value() const { return hi + lo; }
};

/// a + b exactly (Knuth's TwoSum).
inline DoubleDouble TwoSum(double a, double b) {
  const double s = a + b;
  const double bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}

/// a * b exactly (with a fused multiply-add).
inline DoubleDouble TwoProduct(double a, double b) {
  const double p = a * b;
  return {p, std::fma(a, b, -p)};
}

/// x + y, each a DoubleDouble, to about double-double precision.
inline DoubleDouble Add(const DoubleDouble& x, const DoubleDouble& y) {
  const DoubleDouble s = TwoSum(x.hi, y.hi);
  const double lo = s.lo + x.lo + y.lo;
  return TwoSum(s.hi, lo);
}

/// x + y for a DoubleDouble x and a double y.
inline DoubleDouble Add(const DoubleDouble& x, double y) { return Add(x, DoubleDouble{y, 0.0}); }

/// x^2 for x = hi + lo, to about double-double precision.
inline DoubleDouble Square(const DoubleDouble& x) {
  const DoubleDouble p = TwoProduct(x.hi, x.hi);
  return TwoSum(p.hi, p.lo + 2.0 * x.hi * x.lo);
}

/// -x.
inline DoubleDouble Negate(const DoubleDouble& x) { return {-x.hi, -x.lo}; }

/// x * y to about double-double precision.
inline DoubleDouble Multiply(const DoubleDouble& x, const DoubleDouble& y) {
  const DoubleDouble p = TwoProduct(x.hi, y.hi);
  return TwoSum(p.hi, p.lo + x.hi * y.lo + x.lo * y.hi);
}

/// sqrt(x) for x >= 0 to about double-double precision (one Newton correction).
inline DoubleDouble Sqrt(const DoubleDouble& x) {
  const double s = std::sqrt(x.hi);
  if (!(s > 0.0)) return {0.0, 0.0};
  return TwoSum(s, (std::fma(-s, s, x.hi) + x.lo) / (2.0 * s));
}

/// a / b to about double-double precision.
inline DoubleDouble Divide(double a, double b) {
  const double q = a / b;
  return {q, std::fma(-q, b, a) / b};
}

}  // namespace foothold::internal
