// A ball on a patch: the lowest non-penetrating pose and its contact set.
//
// Let the ball have radius R and centre C = (o, c) in L. Above a point u of its footprint
// D = {|u - o| <= R} its lower surface is at c - sqrt(R^2 - |u - o|^2), and below the patch
// surface is at zl(u). The ball does not penetrate the surface over D exactly when
//   c >= h(u) = zl(u) + sqrt(R^2 - |u - o|^2)   for every u in D,
// so the lowest pose has c* = max_D h, delta = c* - R (the lowest point's height), and a
// surface point is in contact when its vertical gap to the ball, c* - h(u), is <= tol.
//
// Stationary points. Moving u outward across the rim of D, sqrt(R^2 - |u - o|^2) falls with
// infinite slope while zl's slope is bounded, so the maximum is interior and stationary:
//   grad zl(u) = (u - o) / w,   w = sqrt(R^2 - |u - o|^2) in (0, R]
// (the surface normal at the contact passes through C).
//
// Paraboloids and plane (Eq. 1): grad zl = K u, K = diag(kx, ky). With d = u - o the condition
// is d = w K u, i.e. (1 - w k_i) u_i = o_i for i = x, y.
//  - If w k_i != 1 for both: u_i = o_i / (1 - w k_i), d_i = w k_i o_i / (1 - w k_i), and w
//    solves |d|^2 + w^2 = R^2. With s = w / R in (0, 1], a_i = k_i R, A = 1 - a_x s,
//    B = 1 - a_y s, multiplying by A^2 B^2 gives a polynomial of degree <= 6:
//      P(s) = (s^2 - 1) A^2 B^2 + s^2 ((kx ox)^2 B^2 + (ky oy)^2 A^2) = 0.
//  - If w k_i = 1 (only when k_i R >= 1), then o_i = 0 and u_i is free: d_i = +-sqrt(R^2 -
//    w^2 - d_j^2), a symmetric pair (kx != ky) or, for kx = ky and o = 0, the ring
//    |u|^2 = R^2 - 1/k^2.
// Every stationary point is one of these, so we start Newton's method on grad h = 0 (in u)
// from every real root of P in (0, 1] and from each pair, and keep the highest stationary
// point. Newton converges quadratically and rebuilds near a pole the otherwise ill-conditioned
// u_i = o_i / (1 - w k_i) (there d_i is taken from |d|^2 + w^2 = R^2 instead).
// Checks on the paper: for o = 0 and R > 1/ky (ky the larger curvature) the pair is
// y = +-sqrt(R^2 - 1/ky^2) with c* = zl + w = (ky R^2 + 1/ky) / 2, so
//   delta = (ky R - 1)^2 / (2 ky) = (kappa - ky)^2 / (2 kappa^2 ky),  kappa = 1/R,
// which is Eq. 11; but the contacts are (0, +-sqrt(R^2 - 1/ky^2), (ky R^2 - 1/ky) / 2), not
// the paper's [0, +-2|delta|/kx, delta]. For R <= 1/k_max and o = 0 the only contact is the
// apex (delta = 0).
//
// Sphere (Eq. 5) and cylinder (Eq. 6): the surface is a section of a sphere (cylinder) of
// radius rho = 1/|k| and centre S = (0, 0, 1/k) (axis through (0, 1/k) in every plane
// x = const). The ball touches it where the line through C and S meets it: a dome (k < 0)
// externally, |C - S| = rho + R, so c* = sqrt((rho + R)^2 - |o|^2) - rho; a bowl (k > 0)
// internally, |C - S| = rho - R (D lies in the surface's domain, so |o| <= rho - R), so
// c* = rho - sqrt((rho - R)^2 - |o|^2). The contact is S + rho (C - S) / |C - S| in both
// cases; for the cylinder this is solved in the plane x = ox, where the ball's section is
// largest, with |o| replaced by |oy|. A ball tangent inside a bowl lies inside the bowl's
// sphere, so it touches only there, unless R = rho: then the whole lower hemisphere (sphere)
// or the cross-section arc (cylinder) is in contact.
//
// Degenerate contact sets, with the tolerance: for a bowl the gap is largest at the footprint
// rim's point nearest the axis; when that gap is <= tol the whole hemisphere (arc) is reported.
// For a circular paraboloid with k R > 1 the ring |u| = sqrt(R^2 - 1/k^2) is reported when its
// lowest point (opposite o) is within tol of c*.
#include "contact/internal/ball_contact.h"
#include "contact/internal/surface_height.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Eigenvalues>

namespace foothold::internal {
namespace {

constexpr int kRingSamples = 64;  // points on a sampled ring contact
constexpr int kArcSamples = 33;   // points on a sampled arc contact
constexpr double kSamePoint_m = 1e-9;

using Poly = std::vector<double>;  // coefficients, increasing powers

Poly Multiply(const Poly& a, const Poly& b) {
  Poly c(a.size() + b.size() - 1, 0.0);
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) c[i + j] += a[i] * b[j];
  }
  return c;
}

Poly Add(Poly a, const Poly& b) {
  if (a.size() < b.size()) a.resize(b.size(), 0.0);
  for (std::size_t i = 0; i < b.size(); ++i) a[i] += b[i];
  return a;
}

Poly Scale(Poly a, double f) {
  for (double& c : a) c *= f;
  return a;
}

// Real roots of p (with a small imaginary part allowed: near-double roots come out as close
// complex pairs; the Newton polish in u decides what they are).
std::vector<double> RealRoots(Poly p) {
  double largest = 0.0;
  for (double c : p) largest = std::max(largest, std::abs(c));
  while (!p.empty() && std::abs(p.back()) <= 1e-14 * largest) p.pop_back();
  std::vector<double> out;
  if (p.size() < 2) return out;
  const int n = static_cast<int>(p.size()) - 1;
  Eigen::MatrixXd companion = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) companion(0, i) = -p[n - 1 - i] / p[n];
  for (int i = 1; i < n; ++i) companion(i, i - 1) = 1.0;
  Eigen::EigenSolver<Eigen::MatrixXd> solver(companion, false);
  if (solver.info() != Eigen::Success) return out;
  for (int i = 0; i < n; ++i) {
    const std::complex<double> z = solver.eigenvalues()(i);
    if (std::abs(z.imag()) <= 1e-4 * std::max(1.0, std::abs(z.real()))) out.push_back(z.real());
  }
  return out;
}

class ParaboloidBall {
 public:
  ParaboloidBall(const Patch& patch, double radius, const Eigen::Vector2d& offset)
      : patch_(patch), k_(patch.k()), R_(radius), o_(offset) {}

  double Height(const Eigen::Vector2d& u) const {
    const double r2 = (u - o_).squaredNorm();
    return RimSafeHeight(patch_, u) + std::sqrt(std::max(0.0, R_ * R_ - r2));
  }

  // Starting points for the stationary point(s) with vertical distance w = s R from the
  // centre to the contact.
  void AddStarts(double w, std::vector<Eigen::Vector2d>* starts) const {
    const double rem = std::max(0.0, R_ * R_ - w * w);  // |d|^2
    const Eigen::Vector2d denom(1.0 - w * k_.x(), 1.0 - w * k_.y());
    const bool near_x = std::abs(denom.x()) < 1e-3;
    const bool near_y = std::abs(denom.y()) < 1e-3;
    auto regular = [&](int i) { return w * k_(i) * o_(i) / denom(i); };
    if (!near_x && !near_y) {
      starts->push_back(o_ + Eigen::Vector2d(regular(0), regular(1)));
    } else if (near_x != near_y) {
      const int free = near_x ? 0 : 1;
      const int fixed = 1 - free;
      Eigen::Vector2d d;
      d(fixed) = regular(fixed);
      const double mag = std::sqrt(std::max(0.0, rem - d(fixed) * d(fixed)));
      for (double sign : {1.0, -1.0}) {
        d(free) = sign * mag;
        starts->push_back(o_ + d);
      }
    } else {
      const double q = o_.norm();
      const Eigen::Vector2d dir = q > 0.0 ? Eigen::Vector2d(o_ / q) : Eigen::Vector2d::UnitX();
      for (double sign : {1.0, -1.0}) starts->push_back(o_ + sign * std::sqrt(rem) * dir);
    }
  }

  // Newton's method on grad h = 0 from u; false unless it converges inside D.
  bool Polish(Eigen::Vector2d* u) const {
    const Eigen::Matrix2d K = k_.asDiagonal();
    const double inside = R_ * (1.0 - 1e-12);
    Eigen::Vector2d x = *u;
    if ((x - o_).norm() >= inside) return false;
    const double scale = R_ + o_.norm();
    for (int it = 0; it < 60; ++it) {
      const Eigen::Vector2d d = x - o_;
      const double w = std::sqrt(R_ * R_ - d.squaredNorm());
      const Eigen::Vector2d g = K * x - d / w;
      if (g.norm() <= 1e-13 * (1.0 + k_.cwiseAbs().maxCoeff() * scale)) {
        *u = x;
        return true;
      }
      const Eigen::Matrix2d H =
          K - Eigen::Matrix2d::Identity() / w - d * d.transpose() / (w * w * w);
      // Newton step in H's eigenbasis, leaving out directions of (near) zero curvature: on the
      // ring of a circular paraboloid (and next to it) H is singular along the ring, where the
      // gradient vanishes by symmetry.
      const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(H);
      const Eigen::Vector2d lambda = eig.eigenvalues();
      const double big = lambda.cwiseAbs().maxCoeff();
      if (!(big > 0.0) || !std::isfinite(big)) return false;
      Eigen::Vector2d step = Eigen::Vector2d::Zero();
      for (int i = 0; i < 2; ++i) {
        if (std::abs(lambda(i)) <= 1e-13 * big) continue;
        const Eigen::Vector2d v = eig.eigenvectors().col(i);
        step -= (v.dot(g) / lambda(i)) * v;
      }
      int halvings = 0;
      while ((x + step - o_).norm() >= inside && halvings++ < 60) step *= 0.5;
      x += step;
      if (step.norm() <= 1e-16 * scale) break;
    }
    const Eigen::Vector2d d = x - o_;
    if (d.norm() >= inside) return false;
    const double w = std::sqrt(R_ * R_ - d.squaredNorm());
    const Eigen::Vector2d g = K * x - d / w;
    if (g.norm() > 1e-9 * (1.0 + k_.cwiseAbs().maxCoeff() * scale)) return false;
    *u = x;
    return true;
  }

  ContactSet Solve(double tolerance) const {
    std::vector<Eigen::Vector2d> starts = {o_, Eigen::Vector2d::Zero()};
    const double ax = k_.x() * R_;
    const double ay = k_.y() * R_;
    const Poly A = {1.0, -ax};
    const Poly B = {1.0, -ay};
    const Poly A2 = Multiply(A, A);
    const Poly B2 = Multiply(B, B);
    const double alpha = std::pow(k_.x() * o_.x(), 2);
    const double beta = std::pow(k_.y() * o_.y(), 2);
    const Poly P = Add(Multiply({-1.0, 0.0, 1.0}, Multiply(A2, B2)),
                       Multiply({0.0, 0.0, 1.0}, Add(Scale(B2, alpha), Scale(A2, beta))));
    for (double s : RealRoots(P)) {
      if (s < -1e-3 || s > 1.0 + 1e-3) continue;
      AddStarts(std::clamp(s, 1e-12, 1.0) * R_, &starts);
    }
    for (int i = 0; i < 2; ++i) {
      if (k_(i) * R_ > 1.0) AddStarts(1.0 / k_(i), &starts);
    }

    std::vector<Eigen::Vector2d> stationary;
    for (Eigen::Vector2d u : starts) {
      if (!Polish(&u)) continue;
      const bool seen = std::any_of(stationary.begin(), stationary.end(),
                                    [&](const auto& p) { return (p - u).norm() <= kSamePoint_m; });
      if (!seen) stationary.push_back(u);
    }
    double top = -std::numeric_limits<double>::infinity();
    for (const Eigen::Vector2d& u : stationary) top = std::max(top, Height(u));

    ContactSet out;
    out.delta_m = top - R_;
    // The ring of a circular paraboloid.
    double ring = -1.0;
    if (k_.x() == k_.y() && k_.x() * R_ > 1.0) {
      const double radius = std::sqrt(R_ * R_ - 1.0 / (k_.x() * k_.x()));
      const double q = o_.norm();
      const Eigen::Vector2d dir = q > 0.0 ? Eigen::Vector2d(o_ / q) : Eigen::Vector2d::UnitX();
      if (radius + q < R_ && Height(-radius * dir) >= top - tolerance) ring = radius;
    }
    if (ring > 0.0) {
      ContactLine line;
      for (int i = 0; i <= kRingSamples; ++i) {
        const double a = 2.0 * M_PI * (i % kRingSamples) / kRingSamples;
        line.points_L.push_back(
            RimSafePoint(patch_, ring * Eigen::Vector2d(std::cos(a), std::sin(a))));
      }
      out.lines_L.push_back(std::move(line));
      out.type = ContactType::kLine;
    }
    for (const Eigen::Vector2d& u : stationary) {
      if (Height(u) < top - tolerance) continue;
      if (ring > 0.0 && std::abs(u.norm() - ring) <= 1e-6) continue;
      out.points_L.push_back(RimSafePoint(patch_, u));
    }
    return out;
  }

 private:
  const Patch& patch_;
  Eigen::Vector2d k_;
  double R_;
  Eigen::Vector2d o_;
};

// Sphere (cylinder) surfaces in the plane through the axis and the ball's centre: `q` is the
// centre's distance from the axis (signed for the cylinder), `k` the curvature. Returns c* and
// the contact's radial coordinate (its height is the surface's there).
struct SectionContact {
  double centre_height;
  double radial;
  bool tangent_everywhere;  // R == rho: centres coincide
};

SectionContact SectionTangency(double k, double R, double q) {
  const double rho = 1.0 / std::abs(k);
  SectionContact s{};
  if (k < 0.0) {
    const double dist = rho + R;
    s.centre_height = std::sqrt(std::max(0.0, dist * dist - q * q)) - rho;
    // S + rho (C - S) / |C - S| with S = (0, -rho).
    s.radial = rho * q / dist;
    return s;
  }
  const double dist = rho - R;
  const double down = std::sqrt(std::max(0.0, dist * dist - q * q));  // S_z - c*
  s.centre_height = rho - down;
  if (dist <= 0.0) {
    s.tangent_everywhere = true;
    s.radial = 0.0;
    return s;
  }
  // S + rho (C - S) / |C - S| with S = (0, rho), C - S = (q, -down).
  s.radial = rho * q / dist;
  return s;
}

ContactSet SphereBall(const Patch& patch, double R, const Eigen::Vector2d& o, double tol) {
  const double k = patch.k().x();
  const double q = o.norm();
  const SectionContact s = SectionTangency(k, R, q);
  ContactSet out;
  out.delta_m = s.centre_height - R;
  const Eigen::Vector2d dir = q > 0.0 ? Eigen::Vector2d(o / q) : Eigen::Vector2d::UnitX();
  if (k > 0.0) {
    const double gap =
        s.centre_height - RimSafeHeight(patch, Eigen::Vector2d(std::abs(q - R), 0.0));
    if (s.tangent_everywhere || gap <= tol) {
      out.type = ContactType::kSurface;
      for (int i = 0; i < kRingSamples; ++i) {
        const double a = 2.0 * M_PI * i / kRingSamples;
        out.surface_L.push_back(
            RimSafePoint(patch, o + R * Eigen::Vector2d(std::cos(a), std::sin(a))));
      }
      return out;
    }
  }
  out.points_L.push_back(RimSafePoint(patch, s.radial * dir));
  return out;
}

ContactSet CylinderBall(const Patch& patch, double R, const Eigen::Vector2d& o, double tol) {
  const double k = patch.k().y();
  const SectionContact s = SectionTangency(k, R, o.y());
  ContactSet out;
  out.delta_m = s.centre_height - R;
  if (k > 0.0) {
    const double gap = s.centre_height -
                       RimSafeHeight(patch, Eigen::Vector2d(o.x(), std::abs(std::abs(o.y()) - R)));
    if (s.tangent_everywhere || gap <= tol) {
      out.type = ContactType::kLine;
      ContactLine arc;
      for (int i = 0; i < kArcSamples; ++i) {
        const double y = o.y() - R + 2.0 * R * i / (kArcSamples - 1);
        arc.points_L.push_back(RimSafePoint(patch, Eigen::Vector2d(o.x(), y)));
      }
      out.lines_L.push_back(std::move(arc));
      return out;
    }
  }
  out.points_L.push_back(RimSafePoint(patch, Eigen::Vector2d(o.x(), s.radial)));
  return out;
}

}  // namespace

ContactSet BallContact(const Patch& patch, double radius_m, const Eigen::Vector2d& offset_L,
                       double tolerance_m) {
  switch (patch.surface()) {
    case SurfaceType::kSphere:
      return SphereBall(patch, radius_m, offset_L, tolerance_m);
    case SurfaceType::kCylinder:
      return CylinderBall(patch, radius_m, offset_L, tolerance_m);
    case SurfaceType::kPlane: {
      ContactSet out;  // h = sqrt(R^2 - |u - o|^2): the lowest point touches at o
      out.points_L.push_back(RimSafePoint(patch, offset_L));
      return out;
    }
    default:
      return ParaboloidBall(patch, radius_m, offset_L).Solve(tolerance_m);
  }
}

}  // namespace foothold::internal
