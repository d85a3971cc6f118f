#include "foothold/patch/distance.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <queue>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>

namespace foothold {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

using Eigen::Vector2d;
using Eigen::Vector3d;

constexpr auto& kAllTypes = kAllSurfaceTypes;

bool IsCap(SurfaceType s) { return s == SurfaceType::kSphere || s == SurfaceType::kCylinder; }

// The curvature of a sphere or cylinder (k of Eqs. 5-6).
double CapK(SurfaceType s, const Vector2d& k) { return s == SurfaceType::kSphere ? k.x() : k.y(); }

// ---------------------------------------------------------------------------------------------
// Reference geometry, written independently of src/patch/distance.cpp.

// A surface point over u (for the caps |u| resp. |y| <= 1/|k|).
Vector3d SurfacePoint(SurfaceType s, const Vector2d& k, const Vector2d& u) {
  if (!IsCap(s)) return {u.x(), u.y(), 0.5 * (k.x() * u.x() * u.x() + k.y() * u.y() * u.y())};
  const double kk = CapK(s, k);
  const double r2 = s == SurfaceType::kSphere ? u.squaredNorm() : u.y() * u.y();
  return {u.x(), u.y(), kk * r2 / (1.0 + std::sqrt(std::max(0.0, 1.0 - kk * kk * r2)))};
}

// A patch of the surface, for its normal (the boundary does not matter here).
Patch MakePatch(SurfaceType s, const Vector2d& k) {
  const double scale = 0.5 / std::max({std::abs(k.x()), std::abs(k.y()), 1e-3});
  switch (s) {
    case SurfaceType::kPlane:
      return Patch(s, k, Boundary::Circle(1.0), Pose());
    case SurfaceType::kEllipticParaboloid:
    case SurfaceType::kHyperbolicParaboloid:
      return Patch(s, k, Boundary::Ellipse(scale, scale), Pose());
    case SurfaceType::kCylindricParaboloid:
    case SurfaceType::kCylinder:
      return Patch(s, k, Boundary::Rectangle(scale, scale), Pose());
    default:
      return Patch(s, k, Boundary::Circle(scale), Pose());
  }
}

// ---------------------------------------------------------------------------------------------
// Brute force: best-first branch and bound over a 2D parameter box, with rigorous lower bounds
// of the distance over each cell, then Nelder-Mead from the most promising cells.

struct Cell {
  Vector2d lo;
  Vector2d hi;
  double center_distance;
  double lower_bound;
};

struct Parametrization {
  Vector2d lo;
  Vector2d hi;
  std::function<Vector2d(const Cell&)> extent;     // a cell's side lengths (m), to split
  std::function<Vector3d(const Vector2d&)> point;  // clamps into the box
  std::function<double(const Cell&)> lower_bound;  // of |q - point| over the cell
  // The polish runs in tau = to_tau(t), t = from_tau(tau): a smooth map of R^2 onto the box
  // with zero derivative at its clamped edges, so that a minimum on or near an edge is a smooth
  // critical point for the simplex (identity by default).
  std::function<Vector2d(const Vector2d&)> to_tau = [](const Vector2d& t) { return t; };
  std::function<Vector2d(const Vector2d&)> from_tau = [](const Vector2d& t) { return t; };
};

struct BruteForce {
  double distance;
  Vector3d p;
  int cells;
};

// Minimises f from `start` with a simplex of `size`; returns the best value and point.
double NelderMead(const std::function<double(const Vector2d&)>& f, const Vector2d& start,
                  const Vector2d& size, Vector2d* argmin) {
  Vector2d x[3] = {start, start + Vector2d(size.x(), 0.0), start + Vector2d(0.0, size.y())};
  double fx[3] = {f(x[0]), f(x[1]), f(x[2])};
  for (int iteration = 0; iteration < 1000; ++iteration) {
    int b = 0;
    int w = 0;
    for (int i = 1; i < 3; ++i) {
      if (fx[i] < fx[b]) b = i;
      if (fx[i] > fx[w]) w = i;
    }
    if (b == w) w = (b + 1) % 3;
    const int m = 3 - b - w;
    // Converged when the values agree to rounding (the squared distance, so ~1e-16 relative in
    // the distance) on a small simplex (not merely along a flat, clamped direction), or the
    // simplex has collapsed.
    const double diameter = std::max((x[w] - x[b]).norm(), (x[m] - x[b]).norm());
    const double size = 1.0 + x[b].norm();
    if ((fx[w] - fx[b] <= 1e-16 * fx[b] && diameter <= 1e-8 * size) || diameter <= 1e-16 * size) {
      break;
    }
    const Vector2d c = 0.5 * (x[b] + x[m]);
    const Vector2d xr = c + (c - x[w]);
    const double fr = f(xr);
    if (fr < fx[b]) {
      const Vector2d xe = c + 2.0 * (c - x[w]);
      const double fe = f(xe);
      if (fe < fr) {
        x[w] = xe;
        fx[w] = fe;
      } else {
        x[w] = xr;
        fx[w] = fr;
      }
    } else if (fr < fx[m]) {
      x[w] = xr;
      fx[w] = fr;
    } else {
      const Vector2d xc = fr < fx[w] ? c + 0.5 * (xr - c) : c + 0.5 * (x[w] - c);
      const double fc = f(xc);
      if (fc < std::min(fr, fx[w])) {
        x[w] = xc;
        fx[w] = fc;
      } else {
        for (int i = 0; i < 3; ++i) {
          if (i == b) continue;
          x[i] = x[b] + 0.5 * (x[i] - x[b]);
          fx[i] = f(x[i]);
        }
      }
    }
  }
  int b = 0;
  for (int i = 1; i < 3; ++i) {
    if (fx[i] < fx[b]) b = i;
  }
  *argmin = x[b];
  return fx[b];
}

// Minimises f over [lo, hi] by dense sampling and golden-section refinement of the best bracket.
double Minimise1d(const std::function<double(double)>& f, double lo, double hi, double* argmin) {
  constexpr int kSamples = 2000;
  int best = 0;
  double best_value = f(lo);
  for (int i = 1; i <= kSamples; ++i) {
    const double v = f(lo + (hi - lo) * i / kSamples);
    if (v < best_value) {
      best_value = v;
      best = i;
    }
  }
  double a = lo + (hi - lo) * std::max(best - 1, 0) / kSamples;
  double b = lo + (hi - lo) * std::min(best + 1, kSamples) / kSamples;
  const double ratio = 0.5 * (std::sqrt(5.0) - 1.0);
  double c = b - ratio * (b - a);
  double d = a + ratio * (b - a);
  double fc = f(c);
  double fd = f(d);
  for (int i = 0; i < 200 && b - a > 1e-16 * (std::abs(a) + std::abs(b)); ++i) {
    if (fc < fd) {
      b = d;
      d = c;
      fd = fc;
      c = b - ratio * (b - a);
      fc = f(c);
    } else {
      a = c;
      c = d;
      fc = fd;
      d = a + ratio * (b - a);
      fd = f(d);
    }
  }
  const double candidates[] = {c, d, lo + (hi - lo) * best / kSamples};
  double value = std::numeric_limits<double>::infinity();
  for (double t : candidates) {
    if (f(t) < value) {
      value = f(t);
      *argmin = t;
    }
  }
  return value;
}

BruteForce Minimise(const Vector3d& q, const Parametrization& par) {
  auto make = [&](const Vector2d& lo, const Vector2d& hi) {
    Cell cell{lo, hi, (par.point(0.5 * (lo + hi)) - q).norm(), 0.0};
    cell.lower_bound = par.lower_bound(cell);
    return cell;
  };
  auto later = [](const Cell& a, const Cell& b) { return a.lower_bound > b.lower_bound; };
  std::priority_queue<Cell, std::vector<Cell>, decltype(later)> queue(later);
  Cell root = make(par.lo, par.hi);
  double best = root.center_distance;
  Vector2d best_t = 0.5 * (par.lo + par.hi);
  queue.push(root);
  int cells = 1;
  while (!queue.empty() && cells < 300000) {
    const Cell cell = queue.top();
    if (cell.lower_bound >= best - (1e-2 * best + 1e-10)) break;
    queue.pop();
    // Halve along the longer side (in meters).
    const Vector2d extent = par.extent(cell);
    const int axis = extent.x() >= extent.y() ? 0 : 1;
    const double mid = 0.5 * (cell.lo[axis] + cell.hi[axis]);
    Vector2d hi_a = cell.hi;
    Vector2d lo_b = cell.lo;
    hi_a[axis] = mid;
    lo_b[axis] = mid;
    for (const Cell& child : {make(cell.lo, hi_a), make(lo_b, cell.hi)}) {
      ++cells;
      if (child.center_distance < best) {
        best = child.center_distance;
        best_t = 0.5 * (child.lo + child.hi);
      }
      queue.push(child);
    }
  }
  // Polish the best point and the most promising open cells (any cell whose lower bound is below
  // the best value may hold the minimum), taking at most one cell per neighbourhood.
  std::vector<Cell> open;
  while (!queue.empty()) {
    if (queue.top().lower_bound <= best) open.push_back(queue.top());
    queue.pop();
  }
  std::sort(open.begin(), open.end(),
            [](const Cell& a, const Cell& b) { return a.center_distance < b.center_distance; });
  std::vector<Cell> picked;
  for (const Cell& cell : open) {
    if (picked.size() == 8) break;
    const Vector2d c = 0.5 * (cell.lo + cell.hi);
    const bool near = std::any_of(picked.begin(), picked.end(), [&](const Cell& other) {
      const Vector2d reach = 2.0 * (cell.hi - cell.lo).cwiseMax(other.hi - other.lo);
      return ((0.5 * (other.lo + other.hi) - c).cwiseAbs() - reach).maxCoeff() <= 0.0;
    });
    if (!near) picked.push_back(cell);
  }
  open = picked;
  auto squared = [&](const Vector2d& tau) {
    return (par.point(par.from_tau(tau)) - q).squaredNorm();
  };
  std::vector<std::pair<Vector2d, Vector2d>> starts = {
      {best_t, 1e-3 * (par.hi - par.lo).cwiseAbs()}};
  for (const Cell& cell : open)
    starts.push_back({0.5 * (cell.lo + cell.hi), 0.5 * (cell.hi - cell.lo)});
  double best_sq = best * best;
  best_t = par.to_tau(best_t);
  for (const auto& [start, size] : starts) {
    Vector2d t = par.to_tau(start);
    const Vector2d step = size;
    double value = squared(t);
    // Restart at full size from the best point while that still improves (a collapsed simplex
    // can stall in a curved valley).
    for (int restart = 0; restart < 6; ++restart) {
      Vector2d next;
      const double v = NelderMead(squared, t, step, &next);
      if (!(v < value)) break;
      value = v;
      t = next;
    }
    if (value < best_sq) {
      best_sq = value;
      best_t = t;
    }
  }
  return {std::sqrt(best_sq), par.point(par.from_tau(best_t)), cells};
}

// The range of t^2 over [lo, hi].
void SquareRange(double lo, double hi, double* min, double* max) {
  *min = (lo <= 0.0 && hi >= 0.0) ? 0.0 : std::min(lo * lo, hi * hi);
  *max = std::max(lo * lo, hi * hi);
}

double DistanceToBox(const Vector3d& q, const Vector3d& lo, const Vector3d& hi) {
  const Vector3d gap = (lo - q).cwiseMax(q - hi).cwiseMax(Vector3d::Zero());
  return gap.norm();
}

// Damped Newton descent on f (value, gradient, Hessian) from x: pure Newton while it descends.
template <typename F>
Vector2d NewtonPolish(const F& f, Vector2d x) {
  Vector2d gradient;
  Eigen::Matrix2d hessian;
  double value = f(x, &gradient, &hessian);
  double mu = 0.0;
  for (int iteration = 0; iteration < 100 && mu < 1e9; ++iteration) {
    Eigen::Matrix2d damped = hessian;
    damped.diagonal().array() += mu * (1.0 + hessian.diagonal().cwiseAbs().maxCoeff());
    const Vector2d next = x - damped.ldlt().solve(gradient);
    Vector2d next_gradient;
    Eigen::Matrix2d next_hessian;
    const double next_value = f(next, &next_gradient, &next_hessian);
    if (next_value < value) {
      x = next;
      value = next_value;
      gradient = next_gradient;
      hessian = next_hessian;
      mu = mu < 1e-12 ? 0.0 : 0.1 * mu;
    } else {
      mu = std::max(1e-12, 10.0 * mu);
    }
  }
  return x;
}

BruteForce BruteForceClosest(SurfaceType s, const Vector2d& k, const Vector3d& q) {
  Parametrization par;
  if (!IsCap(s)) {
    // Paraboloid over u. |u* - q_u| <= d* <= min(vertical distance, distance to the apex).
    const double vertical = std::abs(q.z() - SurfacePoint(s, k, q.head<2>()).z());
    const double w = std::min(vertical, q.norm()) * (1.0 + 1e-9);
    if (w == 0.0) return {0.0, q, 0};
    par.lo = q.head<2>() - Vector2d(w, w);
    par.hi = q.head<2>() + Vector2d(w, w);
    par.extent = [](const Cell& c) -> Vector2d { return c.hi - c.lo; };
    par.point = [s, k](const Vector2d& u) { return SurfacePoint(s, k, u); };
    par.lower_bound = [k, q](const Cell& c) {
      double x0, x1, y0, y1;
      SquareRange(c.lo.x(), c.hi.x(), &x0, &x1);
      SquareRange(c.lo.y(), c.hi.y(), &y0, &y1);
      const double a = 0.5 * k.x();
      const double b = 0.5 * k.y();
      const double zmin = std::min(a * x0, a * x1) + std::min(b * y0, b * y1);
      const double zmax = std::max(a * x0, a * x1) + std::max(b * y0, b * y1);
      return DistanceToBox(q, Vector3d(c.lo.x(), c.lo.y(), zmin),
                           Vector3d(c.hi.x(), c.hi.y(), zmax));
    };
    BruteForce result = Minimise(q, par);
    // Damped Newton on D from there, in u and in polar coordinates about the axis (a curved
    // valley of near-minimisers, such as the ring beyond a circular paraboloid's centre of
    // curvature, is straight in one of them).
    const auto cartesian = [&](const Vector2d& u, Vector2d* gradient, Eigen::Matrix2d* hessian) {
      const double e = SurfacePoint(s, k, u).z() - q.z();
      const Vector2d slope(k.x() * u.x(), k.y() * u.y());
      *gradient = 2.0 * ((u - q.head<2>()) + e * slope);
      *hessian = 2.0 * (Eigen::Matrix2d::Identity() + slope * slope.transpose());
      hessian->diagonal() += 2.0 * e * k;
      return (SurfacePoint(s, k, u) - q).squaredNorm();
    };
    const auto polar = [&](const Vector2d& t, Vector2d* gradient, Eigen::Matrix2d* hessian) {
      const double c = std::cos(t.y());
      const double sn = std::sin(t.y());
      const Vector2d u = t.x() * Vector2d(c, sn);
      Vector2d g;
      Eigen::Matrix2d h;
      const double value = cartesian(u, &g, &h);
      Eigen::Matrix2d jacobian;
      jacobian << c, -t.x() * sn, sn, t.x() * c;
      *gradient = jacobian.transpose() * g;
      *hessian = jacobian.transpose() * h * jacobian;
      (*hessian)(0, 1) += g.dot(Vector2d(-sn, c));
      (*hessian)(1, 0) += g.dot(Vector2d(-sn, c));
      (*hessian)(1, 1) += g.dot(Vector2d(-t.x() * c, -t.x() * sn));
      return value;
    };
    Vector2d u = NewtonPolish(cartesian, result.p.head<2>());
    const Vector2d start(u.norm(), std::atan2(u.y(), u.x()));
    if (start.x() > 0.0) {
      const Vector2d t = NewtonPolish(polar, start);
      const Vector2d v = t.x() * Vector2d(std::cos(t.y()), std::sin(t.y()));
      if ((SurfacePoint(s, k, v) - q).squaredNorm() < (SurfacePoint(s, k, u) - q).squaredNorm())
        u = v;
    }
    const double value = (SurfacePoint(s, k, u) - q).squaredNorm();
    if (value < result.distance * result.distance) {
      result.distance = std::sqrt(value);
      result.p = SurfacePoint(s, k, u);
    }
    return result;
  }
  const double kk = CapK(s, k);
  const double radius = 1.0 / std::abs(kk);
  const double sigma = kk > 0.0 ? 1.0 : -1.0;
  if (s == SurfaceType::kSphere) {
    // (theta, phi): polar angle from the apex direction, azimuth. z = sigma R (1 - cos theta).
    par.lo = Vector2d(0.0, -M_PI);
    par.hi = Vector2d(M_PI / 2, M_PI);
    par.extent = [radius](const Cell& c) -> Vector2d {
      return radius * Vector2d(c.hi.x() - c.lo.x(), std::sin(c.hi.x()) * (c.hi.y() - c.lo.y()));
    };
    par.point = [radius, sigma](const Vector2d& t) {
      const double theta = std::clamp(t.x(), 0.0, M_PI / 2);
      const double sh = std::sin(0.5 * theta);
      return Vector3d(radius * std::sin(theta) * std::cos(t.y()),
                      radius * std::sin(theta) * std::sin(t.y()), sigma * radius * 2.0 * sh * sh);
    };
    // Chord <= arc length <= R sqrt(dtheta^2 + sin^2(theta_max) dphi^2).
    par.lower_bound = [radius](const Cell& c) {
      const Vector2d h = 0.5 * (c.hi - c.lo);
      const double s_max = std::sin(std::min(c.hi.x(), M_PI / 2));
      return c.center_distance - radius * std::sqrt(h.x() * h.x() + s_max * s_max * h.y() * h.y());
    };
    // theta = (pi/4)(1 - cos tau) maps R onto [0, pi/2].
    par.to_tau = [](const Vector2d& t) {
      return Vector2d(std::acos(std::clamp(1.0 - 4.0 * t.x() / M_PI, -1.0, 1.0)), t.y());
    };
    par.from_tau = [](const Vector2d& tau) {
      return Vector2d(0.25 * M_PI * (1.0 - std::cos(tau.x())), tau.y());
    };
    BruteForce result = Minimise(q, par);
    // The rim circle (theta = pi/2), searched on its own: a minimum on the edge of the
    // parameter box is a kink for the simplex.
    double phi = 0.0;
    auto rim = [&](double t) { return (par.point(Vector2d(M_PI / 2, t)) - q).squaredNorm(); };
    const double rim_d2 = Minimise1d(rim, -M_PI, M_PI, &phi);
    if (rim_d2 < result.distance * result.distance) {
      result.distance = std::sqrt(rim_d2);
      result.p = par.point(Vector2d(M_PI / 2, phi));
    }
    return result;
  }
  // Cylinder: (x, theta), y = R sin theta, z = sigma R (1 - cos theta). |x* - qx| <= |q|.
  const double w = q.norm() * (1.0 + 1e-9) + 1e-300;
  par.lo = Vector2d(q.x() - w, -M_PI / 2);
  par.hi = Vector2d(q.x() + w, M_PI / 2);
  par.extent = [radius](const Cell& c) -> Vector2d {
    return Vector2d(c.hi.x() - c.lo.x(), radius * (c.hi.y() - c.lo.y()));
  };
  par.point = [radius, sigma](const Vector2d& t) {
    const double theta = std::clamp(t.y(), -M_PI / 2, M_PI / 2);
    const double sh = std::sin(0.5 * theta);
    return Vector3d(t.x(), radius * std::sin(theta), sigma * radius * 2.0 * sh * sh);
  };
  par.lower_bound = [radius](const Cell& c) {
    const Vector2d h = 0.5 * (c.hi - c.lo);
    return c.center_distance - std::sqrt(h.x() * h.x() + radius * radius * h.y() * h.y());
  };
  // theta = (pi/2) sin tau maps R onto [-pi/2, pi/2].
  par.to_tau = [](const Vector2d& t) {
    return Vector2d(t.x(), std::asin(std::clamp(2.0 * t.y() / M_PI, -1.0, 1.0)));
  };
  par.from_tau = [](const Vector2d& tau) {
    return Vector2d(tau.x(), 0.5 * M_PI * std::sin(tau.y()));
  };
  BruteForce result = Minimise(q, par);
  for (double theta : {-M_PI / 2, M_PI / 2}) {  // the two rim lines, searched on their own
    double x = 0.0;
    auto rim = [&](double t) { return (par.point(Vector2d(t, theta)) - q).squaredNorm(); };
    const double rim_d2 = Minimise1d(rim, par.lo.x(), par.hi.x(), &x);
    if (rim_d2 < result.distance * result.distance) {
      result.distance = std::sqrt(rim_d2);
      result.p = par.point(Vector2d(x, theta));
    }
  }
  return result;
}

// ---------------------------------------------------------------------------------------------
// Checks of one analytic answer: a point of the surface, at the reported distance, with q - p
// along the normal (interior minimum) or p on the rim (caps), and the sign of (q - p).n.

struct Errors {
  double on_surface = 0.0;  // |G(p)| scaled to meters, over max(1, |q|)
  double normal = 0.0;      // |(q - p) - s n| over max(1, |q|)
  double distance = 0.0;    // |distance - |q - p||
};

void CheckAnswer(SurfaceType s, const Vector2d& k, const Vector3d& q, const ClosestPoint& c,
                 Errors* errors) {
  const Vector3d& p = c.p_L;
  const double scale = std::max(1.0, q.norm());
  double on_surface = 0.0;
  bool rim = false;
  if (IsCap(s)) {
    const double kk = CapK(s, k);
    const Vector3d pc = s == SurfaceType::kSphere ? p : Vector3d(0.0, p.y(), p.z());
    on_surface = std::abs(kk * pc.squaredNorm() - 2.0 * p.z()) / 2.0;  // ~ distance to the sphere
    EXPECT_LE(kk * p.z(), 1.0 + 1e-12) << "off the cap: q " << q.transpose();
    rim = kk * p.z() >= 1.0 - 1e-12;
  } else {
    on_surface = std::abs(p.z() - SurfacePoint(s, k, p.head<2>()).z());
  }
  errors->on_surface = std::max(errors->on_surface, on_surface / scale);
  EXPECT_LE(on_surface, 1e-12 * scale) << ToString(s) << " q " << q.transpose();

  const Vector3d v = q - p;
  errors->distance = std::max(errors->distance, std::abs(c.distance_m - v.norm()));
  EXPECT_NEAR(c.distance_m, v.norm(), 1e-12 * scale);
  EXPECT_EQ(std::abs(c.signed_distance_m), c.distance_m);
  const Patch patch = MakePatch(s, k);
  const Vector3d n = patch.NormalLocal(p.head<2>());
  if (!rim) {
    const double e = (v - c.signed_distance_m * n).norm();
    errors->normal = std::max(errors->normal, e / scale);
    EXPECT_LE(e, 1e-9 * scale) << ToString(s) << " k " << k.transpose() << " q " << q.transpose();
  } else {
    const double radius = 1.0 / std::abs(CapK(s, k));
    const double w = s == SurfaceType::kSphere ? p.head<2>().norm() : std::abs(p.y());
    EXPECT_NEAR(w, radius, 1e-12 * scale);
  }
  const double side = v.dot(n);
  if (std::abs(side) > 1e-12 * scale) {
    EXPECT_EQ(side > 0.0, c.signed_distance_m > 0.0) << ToString(s) << " q " << q.transpose();
  }
}

// ---------------------------------------------------------------------------------------------
// Random surfaces and queries.

Vector2d RandomCurvatures(std::mt19937& rng, SurfaceType s) {
  std::uniform_real_distribution<double> exponent(-2.0, 2.0);
  std::bernoulli_distribution coin(0.5);
  auto magnitude = [&] { return std::pow(10.0, exponent(rng)); };
  const double sign = coin(rng) ? 1.0 : -1.0;
  switch (s) {
    case SurfaceType::kPlane:
      return {0.0, 0.0};
    case SurfaceType::kEllipticParaboloid: {
      double a = magnitude();
      double b = magnitude();
      while (a == b) b = magnitude();
      return {sign * a, sign * b};
    }
    case SurfaceType::kHyperbolicParaboloid:
      return {sign * magnitude(), -sign * magnitude()};
    case SurfaceType::kCylindricParaboloid:
      return coin(rng) ? Vector2d(sign * magnitude(), 0.0) : Vector2d(0.0, sign * magnitude());
    case SurfaceType::kCylinder:
      return {0.0, sign * magnitude()};
    default: {
      const double a = sign * magnitude();
      return {a, a};
    }
  }
}

Vector3d RandomUnit(std::mt19937& rng) {
  std::normal_distribution<double> normal(0.0, 1.0);
  Vector3d v;
  do {
    v = Vector3d(normal(rng), normal(rng), normal(rng));
  } while (v.norm() < 1e-6);
  return v.normalized();
}

// The length scale of a surface: 1/|k| of its largest curvature (1 m for a plane).
double LengthScale(const Vector2d& k) {
  const double kmax = k.cwiseAbs().maxCoeff();
  return kmax > 0.0 ? 1.0 / kmax : 1.0;
}

// A point near the surface: a surface point within one length scale of the apex, moved by
// 1e-6 to 1 length scales in a random direction.
Vector3d NearQuery(std::mt19937& rng, SurfaceType s, const Vector2d& k) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> exponent(-6.0, 0.0);
  const double length = LengthScale(k);
  Vector2d u(unit(rng), unit(rng));
  if (s == SurfaceType::kSphere && u.norm() > 0.99) u *= 0.99 / u.norm();
  if (s == SurfaceType::kCylinder) u.y() *= 0.99;
  const Vector3d p = SurfacePoint(s, k, length * u);
  return p + length * std::pow(10.0, exponent(rng)) * RandomUnit(rng);
}

// A point anywhere up to 1 km away: radius log-uniform from one length scale to 1e3 m.
Vector3d FarQuery(std::mt19937& rng, const Vector2d& k) {
  const double lo = std::log10(LengthScale(k));
  std::uniform_real_distribution<double> exponent(lo, 3.0);
  return std::pow(10.0, exponent(rng)) * RandomUnit(rng);
}

TEST(ClosestPointOnSurface, MatchesBruteForceOnRandomSurfaces) {
  std::mt19937 rng(2024);
  constexpr int kSurfacesPerType = 500;
  double max_disagreement = 0.0;
  double max_relative = 0.0;
  Errors errors;
  int cases = 0;
  long total_cells = 0;
  int max_cells = 0;
  for (SurfaceType s : kAllTypes) {
    double type_max = 0.0;
    for (int i = 0; i < kSurfacesPerType; ++i) {
      const Vector2d k = RandomCurvatures(rng, s);
      for (const Vector3d& q : {NearQuery(rng, s, k), FarQuery(rng, k)}) {
        const ClosestPoint c = ClosestPointOnSurface(s, k, q);
        const BruteForce b = BruteForceClosest(s, k, q);
        ++cases;
        CheckAnswer(s, k, q, c, &errors);
        // The answer is a surface point, so it can only be as close as the true minimum: the
        // brute force bounds it from above, and agrees within 1e-9 m when it found it too.
        const double gap = c.distance_m - b.distance;
        EXPECT_LE(std::abs(gap), 1e-9)
            << ToString(s) << " k " << k.transpose() << " q " << q.transpose() << " analytic "
            << c.distance_m << " brute " << b.distance << " cells " << b.cells;
        type_max = std::max(type_max, std::abs(gap));
        total_cells += b.cells;
        max_cells = std::max(max_cells, b.cells);
        max_relative = std::max(max_relative, std::abs(gap) / std::max(b.distance, 1e-300));
      }
    }
    std::printf("  %-22s max |analytic - brute force| = %.3g m  cells mean %ld max %d\n",
                std::string(ToString(s)).c_str(), type_max, total_cells / (2 * kSurfacesPerType),
                max_cells);
    total_cells = 0;
    max_cells = 0;
    max_disagreement = std::max(max_disagreement, type_max);
  }
  std::printf(
      "  %d cases: max disagreement %.3g m (relative %.3g); max on-surface error %.3g, "
      "normal error %.3g (over max(1 m, |q|))\n",
      cases, max_disagreement, max_relative, errors.on_surface, errors.normal);
}

// Compares the analytic answer with the brute force and the invariants; returns the gap (m).
double ExpectMatchesBruteForce(SurfaceType s, const Vector2d& k, const Vector3d& q) {
  Errors errors;
  const ClosestPoint c = ClosestPointOnSurface(s, k, q);
  CheckAnswer(s, k, q, c, &errors);
  const BruteForce b = BruteForceClosest(s, k, q);
  EXPECT_NEAR(c.distance_m, b.distance, 1e-9)
      << ToString(s) << " k " << k.transpose() << " q " << q.transpose();
  return std::abs(c.distance_m - b.distance);
}

TEST(ClosestPointOnSurface, PlaneIsVerticalProjection) {
  std::mt19937 rng(1);
  for (int i = 0; i < 100; ++i) {
    const Vector3d q = FarQuery(rng, Vector2d::Zero());
    const ClosestPoint c = ClosestPointOnSurface(SurfaceType::kPlane, Vector2d::Zero(), q);
    EXPECT_EQ(c.p_L, Vector3d(q.x(), q.y(), 0.0));
    EXPECT_EQ(c.distance_m, std::abs(q.z()));
    EXPECT_EQ(c.signed_distance_m, q.z());
  }
}

TEST(ClosestPointOnSurface, SurfacePointsHaveZeroDistance) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (SurfaceType s : kAllTypes) {
    for (int i = 0; i < 200; ++i) {
      const Vector2d k = RandomCurvatures(rng, s);
      Vector2d u = LengthScale(k) * Vector2d(unit(rng), unit(rng));
      if (s == SurfaceType::kSphere && u.norm() * std::abs(k.x()) > 1.0)
        u /= u.norm() * std::abs(k.x());
      const Vector3d p = SurfacePoint(s, k, u);
      const ClosestPoint c = ClosestPointOnSurface(s, k, p);
      EXPECT_LE(c.distance_m, 1e-14 * std::max(1.0, p.norm()))
          << ToString(s) << " p " << p.transpose();
      EXPECT_LE((c.p_L - p).norm(), 1e-12 * std::max(1.0, p.norm())) << ToString(s);
    }
  }
}

// On the convex side the epigraph (or the ball, or the solid cylinder) is convex, so every
// q = p + t n_out projects back to p, however far: exact far-field ground truth up to 1 km.
TEST(ClosestPointOnSurface, ConvexSidePointsProjectBackExactly) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> exponent(-6.0, 3.0);
  const SurfaceType convex[] = {SurfaceType::kEllipticParaboloid, SurfaceType::kCylindricParaboloid,
                                SurfaceType::kCircularParaboloid, SurfaceType::kSphere,
                                SurfaceType::kCylinder,           SurfaceType::kPlane};
  double worst = 0.0;
  for (SurfaceType s : convex) {
    for (int i = 0; i < 300; ++i) {
      const Vector2d k = RandomCurvatures(rng, s);
      Vector2d u = 0.9 * LengthScale(k) * Vector2d(unit(rng), unit(rng));
      if (s == SurfaceType::kSphere && u.norm() > 0.9 * LengthScale(k))
        u *= 0.9 * LengthScale(k) / u.norm();
      const Vector3d p = SurfacePoint(s, k, u);
      const Vector3d n = MakePatch(s, k).NormalLocal(u);
      const double kk = k.x() != 0.0 ? k.x() : k.y();
      // The convex side is against the normal for k > 0 and along it for k < 0.
      const double side =
          s == SurfaceType::kPlane ? (unit(rng) > 0 ? 1.0 : -1.0) : (kk > 0 ? -1.0 : 1.0);
      const double t = std::pow(10.0, exponent(rng));
      const Vector3d q = p + side * t * n;
      const ClosestPoint c = ClosestPointOnSurface(s, k, q);
      EXPECT_NEAR(c.distance_m, t, 1e-9 + 1e-14 * t)
          << ToString(s) << " k " << k.transpose() << " q " << q.transpose();
      EXPECT_NEAR(c.signed_distance_m, side * t, 1e-9 + 1e-14 * t);
      EXPECT_LE((c.p_L - p).norm(), 1e-9 * std::max(1.0, t))
          << ToString(s) << " q " << q.transpose();
      worst = std::max(worst, std::abs(c.distance_m - t));
    }
  }
  std::printf("  max |distance - t| = %.3g m\n", worst);
}

// A circular paraboloid z = k r^2/2 and a point on its axis: at or before the centre of
// curvature (k z <= 1) the apex is closest; beyond it the closest points form the circle
// r^2 = 2 (z - 1/k)/k, at height z - 1/k and distance sqrt(r^2 + 1/k^2). Points just off the
// axis must agree with that limit (the pole lambda = -1/k of the multiplier equation).
TEST(ClosestPointOnSurface, CircularParaboloidAxisLeavesTheAxisBeyondTheCentre) {
  for (double k : {-100.0, -3.0, -0.01, 0.01, 3.0, 100.0}) {
    const Vector2d kv(k, k);
    for (double kz : {-5.0, -1.0, 0.0, 0.5, 1.0, 1.0 + 1e-9, 1.5, 4.0, 1e3}) {
      const double z = kz / k;
      for (double offset : {0.0, 1e-300, 1e-200, 1e-15, 1e-12, 1e-9}) {
        const Vector3d q(offset / std::abs(k), 0.0, z);
        const ClosestPoint c = ClosestPointOnSurface(SurfaceType::kCircularParaboloid, kv, q);
        // The distance is 1-Lipschitz in q; the offset moves it by at most offset_m.
        const double offset_m = q.x();
        if (kz <= 1.0) {
          if (offset == 0.0) {
            EXPECT_EQ(c.p_L, Vector3d::Zero());
            EXPECT_EQ(c.distance_m, std::abs(z));
          } else {
            EXPECT_NEAR(c.distance_m, std::abs(z), 1e-12 * std::max(1.0, std::abs(z)) + offset_m);
          }
        } else {
          const double r2 = 2.0 * (z - 1.0 / k) / k;
          const double rho = std::sqrt(r2);
          const double expected = std::sqrt(r2 + 1.0 / (k * k));
          EXPECT_NEAR(c.distance_m, expected, 1e-12 * std::max(1.0, expected) + offset_m)
              << "k " << k << " kz " << kz << " offset " << offset;
          // rho^2 is proportional to k z - 1 (relative rounding eps / (kz - 1)), and
          // d rho / d r = 1 / (k^2 rho^2) off the axis: the point is ill conditioned near kz = 1.
          const double rho_tolerance =
              (1e-12 + 4.0 * kEps / (kz - 1.0)) * rho + 2.0 * offset_m / (k * k * r2);
          EXPECT_NEAR(c.p_L.head<2>().norm(), rho, rho_tolerance)
              << "k " << k << " kz " << kz << " offset " << offset;
          EXPECT_GE(c.p_L.x(), 0.0);
          EXPECT_NEAR(c.p_L.z(), z - 1.0 / k,
                      1e-12 * std::max(1.0, std::abs(z)) + std::abs(k) * rho * rho_tolerance)
              << "k " << k << " kz " << kz << " offset " << offset;
        }
        if (std::abs(z) < 1e3) ExpectMatchesBruteForce(SurfaceType::kCircularParaboloid, kv, q);
      }
    }
  }
}

// An elliptic paraboloid and a point on its symmetry plane x = 0 beyond the osculating centre
// of the section across it: lambda sits at the pole -1/kx, y = qy/(1 - ky/kx), and x leaves
// the plane with kx x^2 = 2 (qz - 1/kx) - ky y^2 (two mirror minimisers).
TEST(ClosestPointOnSurface, EllipticSymmetryPlaneBeyondTheOsculatingCentre) {
  const double kx = 4.0;
  const double ky = 1.5;
  const Vector2d k(kx, ky);
  for (double qy : {0.0, 0.01, -0.03}) {
    for (double qz : {0.3, 1.0 / kx, 0.26, 0.5, 2.0}) {
      const Vector3d q(0.0, qy, qz);
      const ClosestPoint c = ClosestPointOnSurface(SurfaceType::kEllipticParaboloid, k, q);
      const double y = qy / (1.0 - ky / kx);
      const double x2 = (2.0 * (qz - 1.0 / kx) - ky * y * y) / kx;
      if (x2 > 0.0) {
        const Vector3d p(std::sqrt(x2), y, 0.5 * (kx * x2 + ky * y * y));
        EXPECT_NEAR(c.distance_m, (q - p).norm(), 1e-14) << "qy " << qy << " qz " << qz;
        EXPECT_LE((c.p_L - p).norm(), 1e-12);
        // The mirror image is as close.
        const Vector3d mirror(-p.x(), p.y(), p.z());
        EXPECT_NEAR((q - mirror).norm(), c.distance_m, 1e-14);
      } else {
        EXPECT_EQ(c.p_L.x(), 0.0) << "qy " << qy << " qz " << qz;
      }
      ExpectMatchesBruteForce(SurfaceType::kEllipticParaboloid, k, q);
      for (double offset : {1e-300, 1e-14, 1e-10}) {
        const Vector3d near(offset, qy, qz);
        EXPECT_NEAR(ClosestPointOnSurface(SurfaceType::kEllipticParaboloid, k, near).distance_m,
                    c.distance_m, 1e-9);
      }
    }
  }
}

// A saddle has a lower pole (kx > 0) for points above and an upper pole (ky < 0) for points
// below; on the matching symmetry plane beyond the osculating centre the closest point leaves
// the plane.
TEST(ClosestPointOnSurface, HyperbolicSymmetryPlanesAtBothPoles) {
  const Vector2d k(2.0, -5.0);
  const Vector3d cases[] = {{0.0, 0.1, 0.8},    {0.0, 0.0, 3.0},    {1e-13, 0.2, 1.0},
                            {0.3, 0.0, -0.5},   {0.0, 0.0, -2.0},   {0.1, -1e-300, -0.21},
                            {0.0, 0.0, 0.4999}, {0.0, 0.0, -0.2001}};
  for (const Vector3d& q : cases) {
    const ClosestPoint c = ClosestPointOnSurface(SurfaceType::kHyperbolicParaboloid, k, q);
    ExpectMatchesBruteForce(SurfaceType::kHyperbolicParaboloid, k, q);
    if (q.x() == 0.0 && q.y() == 0.0 && q.z() > 0.5) {
      // Above the lower pole's centre 1/kx: x^2 = 2 (qz - 1/kx)/kx, y = 0.
      EXPECT_NEAR(c.p_L.x(), std::sqrt(2.0 * (q.z() - 0.5) / 2.0), 1e-12);
      EXPECT_EQ(c.p_L.y(), 0.0);
    }
    if (q.x() == 0.0 && q.y() == 0.0 && q.z() < -0.2) {
      // Below the upper pole's centre 1/ky: y^2 = 2 (qz - 1/ky)/ky, x = 0.
      EXPECT_NEAR(c.p_L.y(), std::sqrt(2.0 * (q.z() + 0.2) / -5.0), 1e-12);
      EXPECT_EQ(c.p_L.x(), 0.0);
    }
  }
}

// Nearly equal curvatures put both poles of the multiplier equation next to each other: the
// hardest conditioning for the closest point, though not for the distance.
TEST(ClosestPointOnSurface, NearlyCircularEllipticNearItsFocalAxis) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double worst = 0.0;
  for (double ratio : {1.0 + 1e-12, 1.0 + 1e-9, 1.0 + 1e-6, 1.001}) {
    for (double kx : {-20.0, 0.5, 7.0}) {
      const Vector2d k(kx, kx * ratio);
      for (int i = 0; i < 20; ++i) {
        const double spread = std::pow(10.0, -12.0 + 12.0 * std::abs(unit(rng)));
        const Vector3d q(spread * unit(rng) / std::abs(kx), spread * unit(rng) / std::abs(kx),
                         (1.0 + 3.0 * std::abs(unit(rng))) / kx);
        worst = std::max(worst, ExpectMatchesBruteForce(SurfaceType::kEllipticParaboloid, k, q));
      }
    }
  }
  std::printf("  max |analytic - brute force| = %.3g m\n", worst);
}

// The cylindric paraboloid is a parabola (a cubic in lambda) swept along its straight axis,
// either x or y.
TEST(ClosestPointOnSurface, CylindricParaboloidSweepsTheParabola) {
  for (const Vector2d& k : {Vector2d(0.0, 2.0), Vector2d(-3.0, 0.0)}) {
    const int curved = k.x() != 0.0 ? 0 : 1;
    const double kk = k[curved];
    for (double along : {-50.0, 0.0, 0.7}) {
      for (double kz : {-2.0, 0.5, 1.0, 3.0}) {
        Vector3d q = Vector3d::Zero();
        q[1 - curved] = along;
        q.z() = kz / kk;
        const ClosestPoint c = ClosestPointOnSurface(SurfaceType::kCylindricParaboloid, k, q);
        EXPECT_EQ(c.p_L[1 - curved], along);
        if (kz <= 1.0) {
          EXPECT_EQ(c.distance_m, std::abs(q.z()));
        } else {
          const double w2 = 2.0 * (q.z() - 1.0 / kk) / kk;
          EXPECT_NEAR(c.p_L[curved], std::sqrt(w2), 1e-12);
          EXPECT_NEAR(c.distance_m, std::sqrt(w2 + 1.0 / (kk * kk)), 1e-12);
        }
        ExpectMatchesBruteForce(SurfaceType::kCylindricParaboloid, k, q);
      }
    }
  }
}

// Curvatures from 1e-6 to 1e3 1/m, points near the apex and up to 1 km away.
TEST(ClosestPointOnSurface, ExtremeCurvaturesAndFarPoints) {
  std::mt19937 rng(6);
  double worst = 0.0;
  for (SurfaceType s : kAllTypes) {
    if (s == SurfaceType::kPlane) continue;
    for (double magnitude : {1e-6, 1e-3, 1e3}) {
      for (double sign : {-1.0, 1.0}) {
        const double m = sign * magnitude;
        Vector2d k;
        switch (s) {
          case SurfaceType::kEllipticParaboloid:
            k = Vector2d(m, 0.5 * m);
            break;
          case SurfaceType::kHyperbolicParaboloid:
            k = Vector2d(m, -0.3 * m);
            break;
          case SurfaceType::kCylindricParaboloid:
          case SurfaceType::kCylinder:
            k = Vector2d(0.0, m);
            break;
          default:
            k = Vector2d(m, m);
            break;
        }
        for (int i = 0; i < 8; ++i) {
          const double radius = std::pow(10.0, -3.0 + 6.0 * i / 7.0);  // 1 mm .. 1 km
          const Vector3d q = radius * RandomUnit(rng);
          worst = std::max(worst, ExpectMatchesBruteForce(s, k, q));
        }
      }
    }
  }
  std::printf("  max |analytic - brute force| = %.3g m\n", worst);
}

// Independent reference for the caps: | |q - c| - R | in extended precision, on the cap side
// (k qz <= 1); the rim otherwise.
long double CapReference(SurfaceType s, double k, const Vector3d& q) {
  const long double kl = k;
  const long double w = s == SurfaceType::kSphere
                            ? std::sqrt((long double)q.x() * q.x() + (long double)q.y() * q.y())
                            : (long double)std::abs(q.y());
  const long double dz = (long double)q.z() - 1.0L / kl;
  const long double radius = 1.0L / std::abs(kl);
  if (kl * q.z() <= 1.0L) return std::abs(std::sqrt(w * w + dz * dz) - radius);
  return std::sqrt((w - radius) * (w - radius) + dz * dz);
}

TEST(ClosestPointOnSurface, SphereAndCylinderCapsRimAndCentre) {
  std::mt19937 rng(7);
  for (SurfaceType s : {SurfaceType::kSphere, SurfaceType::kCylinder}) {
    for (double k : {-1e3, -2.0, -1e-6, 1e-6, 0.5, 1e3}) {
      const Vector2d kv = s == SurfaceType::kSphere ? Vector2d(k, k) : Vector2d(0.0, k);
      const double radius = 1.0 / std::abs(k);
      // The centre: every cap point is at distance R; the apex is returned, on the normal side
      // for k > 0 (inside the bowl).
      const ClosestPoint centre = ClosestPointOnSurface(s, kv, Vector3d(0.0, 0.0, 1.0 / k));
      EXPECT_NEAR(centre.distance_m, radius, 1e-15 * radius);
      EXPECT_EQ(centre.signed_distance_m > 0.0, k > 0.0);
      EXPECT_LE(centre.p_L.norm(), 1e-15 * radius);
      // Beyond the rim plane on the axis: the rim, at sqrt(R^2 + h^2); inside the bowl (k > 0,
      // the normal side) or under the dome (k < 0, the back side).
      const double h = 0.25 * radius;
      const ClosestPoint beyond =
          ClosestPointOnSurface(s, kv, Vector3d(0.0, 0.0, 1.0 / k + (k > 0 ? h : -h)));
      EXPECT_NEAR(beyond.distance_m, std::hypot(radius, h), 1e-15 * radius);
      EXPECT_EQ(beyond.signed_distance_m > 0.0, k > 0.0);
      EXPECT_NEAR(s == SurfaceType::kSphere ? beyond.p_L.x() : beyond.p_L.y(), radius,
                  1e-15 * radius);
      EXPECT_NEAR(beyond.p_L.z(), 1.0 / k, 1e-15 * radius);
      // Beside the rim, outside: the rim again; behind a bowl, on the outer side of a dome.
      const Vector3d beside(0.0, 2.0 * radius, 1.0 / k + (k > 0 ? h : -h));
      const ClosestPoint side = ClosestPointOnSurface(s, kv, beside);
      EXPECT_EQ(side.signed_distance_m > 0.0, k < 0.0);
      EXPECT_NEAR(side.distance_m, std::hypot(radius, h), 1e-15 * radius);
      // Random points against the extended-precision reference (stable as k -> 0 too).
      for (int i = 0; i < 200; ++i) {
        const Vector3d q = std::pow(10.0, -3.0 + 6.0 * (i % 20) / 19.0) * RandomUnit(rng);
        const ClosestPoint c = ClosestPointOnSurface(s, kv, q);
        const double reference = static_cast<double>(CapReference(s, k, q));
        EXPECT_NEAR(c.distance_m, reference, 1e-12 * std::max(1.0, q.norm()))
            << ToString(s) << " k " << k << " q " << q.transpose();
        if (s == SurfaceType::kCylinder) {
          EXPECT_EQ(c.p_L.x(), q.x());
        }
      }
    }
  }
}

// Which side is positive: the side the normal points to.
TEST(ClosestPointOnSurface, SignedDistanceIsPositiveOnTheNormalSide) {
  const auto signed_distance = [](SurfaceType s, const Vector2d& k, const Vector3d& q) {
    return ClosestPointOnSurface(s, k, q).signed_distance_m;
  };
  // Bowls: above the apex and inside the bowl is positive; below is negative.
  EXPECT_GT(signed_distance(SurfaceType::kCircularParaboloid, {2.0, 2.0}, {0.0, 0.0, 0.1}), 0.0);
  EXPECT_LT(signed_distance(SurfaceType::kCircularParaboloid, {2.0, 2.0}, {0.0, 0.0, -0.1}), 0.0);
  EXPECT_GT(signed_distance(SurfaceType::kSphere, {2.0, 2.0}, {0.0, 0.0, 0.1}), 0.0);
  EXPECT_LT(signed_distance(SurfaceType::kSphere, {2.0, 2.0}, {0.0, 0.0, -0.1}), 0.0);
  // Domes: above is positive, inside (below) is negative.
  EXPECT_GT(signed_distance(SurfaceType::kSphere, {-2.0, -2.0}, {0.0, 0.0, 0.1}), 0.0);
  EXPECT_LT(signed_distance(SurfaceType::kSphere, {-2.0, -2.0}, {0.0, 0.0, -0.1}), 0.0);
  EXPECT_LT(signed_distance(SurfaceType::kCylinder, {0.0, -2.0}, {3.0, 0.1, -0.2}), 0.0);
  EXPECT_GT(signed_distance(SurfaceType::kHyperbolicParaboloid, {1.0, -1.0}, {2.0, 0.0, 2.1}), 0.0);
  EXPECT_LT(signed_distance(SurfaceType::kHyperbolicParaboloid, {1.0, -1.0}, {2.0, 0.0, 1.9}), 0.0);
}

TEST(ClosestPointOnSurface, WorldPointsUseThePatchPose) {
  std::mt19937 rng(8);
  const Patch patch(SurfaceType::kEllipticParaboloid, {3.0, -0.0 + 1.0},
                    Boundary::Ellipse(0.2, 0.1),
                    Pose(Vector3d(0.4, -1.0, 2.0), Vector3d(1.0, -2.0, 3.0)));
  std::vector<Vector3d> points;
  std::vector<Eigen::Vector3f> points_f;
  double sum = 0.0;
  for (int i = 0; i < 50; ++i) {
    const Vector3d q_W = patch.apex_W() + 0.3 * RandomUnit(rng);
    const ClosestPoint world = ClosestPointOnSurface(patch, q_W);
    const ClosestPoint local =
        ClosestPointOnSurface(patch.surface(), patch.k(), patch.pose().ToLocal(q_W));
    EXPECT_EQ(world.p_L, local.p_L);
    EXPECT_EQ(world.distance_m, local.distance_m);
    EXPECT_EQ(DistanceToSurface(patch, q_W), local.distance_m);
    EXPECT_EQ(SignedDistanceToSurface(patch, q_W), local.signed_distance_m);
    EXPECT_GT(local.distance_m, 0.0);
    EXPECT_NEAR((patch.pose().ToWorld(world.p_L) - q_W).norm(), world.distance_m, 1e-14);
    points.push_back(q_W);
    points_f.push_back(q_W.cast<float>());
    sum += local.distance_m * local.distance_m;
  }
  EXPECT_NEAR(RmsDistance(patch, points), std::sqrt(sum / 50.0), 1e-15);
  std::vector<double> signed_distances(points.size());
  SignedDistances(patch, points, signed_distances);
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_NEAR(signed_distances[i], SignedDistanceToSurface(patch, points[i]), 1e-15);
  }
  // Single precision: the same as the double points rounded to float.
  std::vector<Vector3d> rounded;
  for (const Eigen::Vector3f& p : points_f) rounded.push_back(p.cast<double>());
  EXPECT_EQ(RmsDistance(patch, points_f), RmsDistance(patch, rounded));
  std::vector<double> signed_f(points.size());
  SignedDistances(patch, points_f, signed_f);
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_NEAR(signed_f[i], SignedDistanceToSurface(patch, rounded[i]), 1e-15);
  }
}

// RmsDistance takes a fast path for the paraboloids (two Halley steps for blocks of points,
// certified per point, else the exact solver): it must agree with the per-point distances to
// rounding, for every block length (padding) and from the surface to far away. Rounding here is
// the conditioning of a distance computed from coordinates: a few eps |q| (m), which for a
// point 1e-6 length scales off the surface is 1e-10 of the distance.
TEST(RmsDistance, MatchesThePerPointDistances) {
  std::mt19937 rng(77);
  double max_excess = 0.0;  // |RmsDistance - per point| over (eps max |q|)
  int groups = 0;
  for (SurfaceType s : kAllTypes) {
    for (int trial = 0; trial < 300; ++trial) {
      const Vector2d k = RandomCurvatures(rng, s);
      const Patch patch = MakePatch(s, k);  // identity pose: q_W = q_L exactly
      for (const int n : {1, 2, 3, 7, 8, 9, 17, 64}) {
        std::vector<Vector3d> points;
        double sum = 0.0;
        double q_max = 0.0;
        for (int i = 0; i < n; ++i) {
          // Mostly fitting residuals (1e-6 to 1 length scales off the surface), some far.
          const Vector3d q = i % 8 == 7 ? FarQuery(rng, k) : NearQuery(rng, s, k);
          const double d = ClosestPointOnSurface(s, k, q).distance_m;
          sum += d * d;
          q_max = std::max(q_max, q.norm());
          points.push_back(q);
        }
        const double expected = std::sqrt(sum / n);
        const double rms = RmsDistance(patch, points);
        EXPECT_NEAR(rms, expected, 1e-14 * expected + 8.0 * kEps * q_max)
            << ToString(s) << " k " << k.transpose() << " n " << n;
        max_excess = std::max(max_excess, std::abs(rms - expected) / (kEps * q_max));
        ++groups;
      }
    }
  }
  std::printf("  %d groups: max |RmsDistance - per point| = %.3g eps max |q|\n", groups,
              max_excess);
}

// Points a fitted patch sees (millimetres of noise on a 10 cm patch, in a general pose): the
// fast path's squared distances against the per-point distances, per paraboloid type.
TEST(RmsDistance, FittingResidualsInAGeneralPose) {
  std::mt19937 rng(78);
  std::normal_distribution<double> noise(0.0, 0.003);
  std::uniform_real_distribution<double> unit(-0.1, 0.1);
  for (SurfaceType s : kAllTypes) {
    for (int trial = 0; trial < 50; ++trial) {
      Vector2d k = RandomCurvatures(rng, s);
      const double scale = std::max(1.0, 0.1 * k.cwiseAbs().maxCoeff() / 5.0);
      k /= scale;  // at most 5 1/m over 10 cm, so that the patch is a height field
      const Patch base = MakePatch(s, k);
      const Patch patch(s, k, base.boundary(),
                        Pose(Vector3d(unit(rng), unit(rng), unit(rng)),
                             Vector3d(unit(rng), unit(rng), 1.0 + unit(rng))));
      std::vector<Vector3d> points;
      double sum = 0.0;
      for (int i = 0; i < 500; ++i) {
        const Vector2d u(unit(rng), unit(rng));
        if (IsCap(s) &&
            (s == SurfaceType::kSphere ? u.norm() : std::abs(u.y())) * std::abs(CapK(s, k)) >= 0.99)
          continue;
        const Vector3d q_W = patch.pose().ToWorld(SurfacePoint(s, k, u)) +
                             Vector3d(noise(rng), noise(rng), noise(rng));
        const double d = ClosestPointOnSurface(patch, q_W).distance_m;
        sum += d * d;
        points.push_back(q_W);
      }
      const double expected = std::sqrt(sum / static_cast<double>(points.size()));
      EXPECT_NEAR(RmsDistance(patch, points), expected, 1e-14 * expected)
          << ToString(s) << " k " << k.transpose();
    }
  }
}

TEST(ClosestPointOnSurface, BadInputThrowsNamingTheField) {
  const auto throws = [](auto f, const std::string& text) {
    try {
      f();
      ADD_FAILURE() << "did not throw; expected " << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  const Vector3d q(0.1, 0.2, 0.3);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  throws([&] { ClosestPointOnSurface(SurfaceType::kSphere, {1.0, 2.0}, q); }, "k = [1, 2]");
  throws([&] { ClosestPointOnSurface(SurfaceType::kCylinder, {1.0, 0.0}, q); }, "k = [1, 0]");
  throws([&] { ClosestPointOnSurface(SurfaceType::kPlane, {0.0, 1.0}, q); }, "plane");
  throws(
      [&] {
        ClosestPointOnSurface(SurfaceType::kEllipticParaboloid, {1.0, 1.0}, q);
      },
      "elliptic");
  throws(
      [&] {
        ClosestPointOnSurface(SurfaceType::kHyperbolicParaboloid, {1.0, 1.0}, q);
      },
      "hyperbolic");
  throws(
      [&] {
        ClosestPointOnSurface(SurfaceType::kCylindricParaboloid, {1.0, 1.0}, q);
      },
      "cylindric");
  throws(
      [&] {
        ClosestPointOnSurface(SurfaceType::kCircularParaboloid, {1.0, 2.0}, q);
      },
      "circular");
  throws([&] { ClosestPointOnSurface(SurfaceType::kCircularParaboloid, {nan, nan}, q); }, "k[0]");
  throws([&] { ClosestPointOnSurface(SurfaceType::kPlane, {0.0, 0.0}, {0.0, nan, 0.0}); }, "q_L");
  const Patch patch(SurfaceType::kSphere, {2.0, 2.0}, Boundary::Circle(0.3), Pose());
  throws([&] { ClosestPointOnSurface(patch, {nan, 0.0, 0.0}); }, "q_W");
  throws(
      [&] {
        DistanceToSurface(patch, {0.0, 0.0, std::numeric_limits<double>::infinity()});
      },
      "q_W");
  throws([&] { RmsDistance(patch, std::span<const Vector3d>()); }, "q_W.size");
  const std::vector<Vector3d> points = {{0.0, 0.0, 0.0}, {nan, 0.0, 0.0}};
  throws([&] { RmsDistance(patch, points); }, "q_W[1]");
  std::vector<double> out(1);
  throws([&] { SignedDistances(patch, points, out); }, "signed_distance_m.size");
}
}  // namespace
}  // namespace foothold
