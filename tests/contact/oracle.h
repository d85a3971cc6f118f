// Brute-force oracles for the contact tests: dense sampling plus local refinement, sharing
// nothing with the library's closed forms.
#pragma once

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "foothold/contact/contact_set.h"
#include "foothold/patch/patch.h"

namespace foothold::test {

/// A maximisation domain in 2 parameters: a box [-a, a] x [-b, b] (flat sole, in sole
/// coordinates) or a disk of radius a (ball).
struct SampleDomain {
  bool disk = false;
  double a = 0.0;
  double b = 0.0;
  bool Contains(const Eigen::Vector2d& p) const {
    if (disk) return p.norm() <= a;
    return std::abs(p.x()) <= a && std::abs(p.y()) <= b;
  }
  Eigen::Vector2d Clamp(const Eigen::Vector2d& p) const {
    if (disk) return p.norm() <= a ? p : Eigen::Vector2d(p * (a / p.norm()));
    return {std::clamp(p.x(), -a, a), std::clamp(p.y(), -b, b)};
  }
  double Size() const { return disk ? a : std::max(a, b); }
};

struct OracleResult {
  double max_value = -std::numeric_limits<double>::infinity();   // best found
  double max_sample = -std::numeric_limits<double>::infinity();  // best raw sample
  std::vector<Eigen::Vector2d> local_maxima;  // refined points, in parameter coordinates
  std::vector<double> local_values;
};

/// Samples f densely over the domain (grid, boundary, corners) and refines the best distinct
/// samples by compass search (step halving to 1e-12 of the domain size, at most 4000
/// evaluations per start: along a nearly flat ridge it stops early, on the ridge).
inline OracleResult MaximizeByBruteForce(const std::function<double(const Eigen::Vector2d&)>& f,
                                         const SampleDomain& dom, int grid = 41, int boundary = 400,
                                         int starts = 16) {
  std::vector<std::pair<double, Eigen::Vector2d>> samples;
  samples.reserve(dom.disk ? static_cast<std::size_t>(2 * grid * grid + 8 * grid + 1)
                           : static_cast<std::size_t>((grid + 1) * (grid + 1) + 4 * boundary + 4));
  auto add = [&](const Eigen::Vector2d& p) { samples.emplace_back(f(p), p); };
  if (dom.disk) {
    add(Eigen::Vector2d::Zero());
    for (int i = 1; i <= grid; ++i) {
      const double r = dom.a * i / grid * (1.0 - 1e-12);
      const int m = std::max(8, 3 * i);
      for (int j = 0; j < m; ++j) {
        const double t = 2.0 * M_PI * (j + 0.5 * (i % 2)) / m;
        add(r * Eigen::Vector2d(std::cos(t), std::sin(t)));
      }
    }
  } else {
    for (int i = 0; i <= grid; ++i) {
      for (int j = 0; j <= grid; ++j) {
        add({-dom.a + 2.0 * dom.a * i / grid, -dom.b + 2.0 * dom.b * j / grid});
      }
    }
    for (int i = 0; i <= boundary; ++i) {
      const double s = -1.0 + 2.0 * i / boundary;
      add({s * dom.a, dom.b});
      add({s * dom.a, -dom.b});
      add({dom.a, s * dom.b});
      add({-dom.a, s * dom.b});
    }
  }
  OracleResult out;
  for (const auto& s : samples) out.max_sample = std::max(out.max_sample, s.first);
  std::sort(samples.begin(), samples.end(),
            [](const auto& x, const auto& y) { return x.first > y.first; });
  // Distinct starts: the best samples, each at least a few grid steps from the others; the
  // corners of a box always.
  std::vector<Eigen::Vector2d> seeds;
  const double spacing = 3.0 * dom.Size() / grid;
  if (!dom.disk) {
    for (double sx : {-1.0, 1.0}) {
      for (double sy : {-1.0, 1.0}) seeds.emplace_back(sx * dom.a, sy * dom.b);
    }
  }
  for (const auto& s : samples) {
    if (static_cast<int>(seeds.size()) >= starts + 4) break;
    const bool far = std::all_of(seeds.begin(), seeds.end(), [&](const Eigen::Vector2d& p) {
      return (p - s.second).norm() > spacing;
    });
    if (far) seeds.push_back(s.second);
  }
  for (Eigen::Vector2d p : seeds) {
    double v = f(p);
    double step = dom.Size() / grid;
    const Eigen::Vector2d dirs[8] = {{1, 0}, {-1, 0}, {0, 1},  {0, -1},
                                     {1, 1}, {-1, 1}, {1, -1}, {-1, -1}};
    int evaluations = 0;
    while (step > 1e-12 * dom.Size() && evaluations < 4000) {
      evaluations += 8;
      bool moved = false;
      for (const Eigen::Vector2d& d : dirs) {
        const Eigen::Vector2d q = dom.Clamp(p + step * d);
        if (!dom.Contains(q)) continue;
        const double w = f(q);
        if (w > v) {
          v = w;
          p = q;
          moved = true;
        }
      }
      if (!moved) step *= 0.5;
    }
    out.local_maxima.push_back(p);
    out.local_values.push_back(v);
    out.max_value = std::max(out.max_value, v);
  }
  out.max_value = std::max(out.max_value, out.max_sample);
  return out;
}

inline double SegmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                              const Eigen::Vector2d& b) {
  const Eigen::Vector2d e = b - a;
  const double len2 = e.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(e) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * e)).norm();
}

/// The point of the reported contact set (its skeleton: points, polylines, outline) nearest
/// `u` in the patch's xy plane.
inline Eigen::Vector2d NearestReported(const ContactSet& set, const Eigen::Vector2d& u) {
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector2d out = u;
  auto consider = [&](const Eigen::Vector2d& q) {
    if ((q - u).norm() < best) {
      best = (q - u).norm();
      out = q;
    }
  };
  auto segment = [&](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    const Eigen::Vector2d e = b - a;
    const double len2 = e.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((u - a).dot(e) / len2, 0.0, 1.0) : 0.0;
    consider(a + t * e);
  };
  for (std::size_t i = 0; i < set.surface_L.size(); ++i) {
    segment(set.surface_L[i].head<2>(), set.surface_L[(i + 1) % set.surface_L.size()].head<2>());
  }
  for (const ContactLine& line : set.lines_L) {
    for (std::size_t i = 0; i + 1 < line.points_L.size(); ++i) {
      segment(line.points_L[i].head<2>(), line.points_L[i + 1].head<2>());
    }
  }
  for (const Eigen::Vector3d& p : set.points_L) consider(p.head<2>());
  return out;
}

/// Whether a and b are joined within {f >= level}: along the straight path from a to b, each
/// of `n` + 1 stations may move sideways (perpendicular, up to a quarter of |b - a|, inside
/// `inside`) to where f is highest, so a path that bends along a curved ridge or ring counts.
inline bool JoinedAbove(const std::function<double(const Eigen::Vector2d&)>& f,
                        const std::function<bool(const Eigen::Vector2d&)>& inside,
                        const Eigen::Vector2d& a, const Eigen::Vector2d& b, double level,
                        int n = 100) {
  const Eigen::Vector2d e = b - a;
  const double len = e.norm();
  if (len == 0.0) return f(a) >= level;
  const Eigen::Vector2d normal(-e.y() / len, e.x() / len);
  for (int i = 0; i <= n; ++i) {
    const Eigen::Vector2d p = a + e * (double(i) / n);
    double best = inside(p) ? f(p) : -std::numeric_limits<double>::infinity();
    // Coarse scan then golden-section refinement of the sideways offset.
    double lo = -0.25 * len;
    double hi = 0.25 * len;
    double s_best = 0.0;
    for (int j = 0; j <= 64; ++j) {
      const double s = lo + (hi - lo) * j / 64.0;
      const Eigen::Vector2d q = p + s * normal;
      if (inside(q) && f(q) > best) {
        best = f(q);
        s_best = s;
      }
    }
    double l = s_best - (hi - lo) / 64.0;
    double h = s_best + (hi - lo) / 64.0;
    for (int it = 0; it < 60; ++it) {
      const double m1 = h - 0.618033988749895 * (h - l);
      const double m2 = l + 0.618033988749895 * (h - l);
      const Eigen::Vector2d q1 = p + m1 * normal;
      const Eigen::Vector2d q2 = p + m2 * normal;
      const double f1 = inside(q1) ? f(q1) : -std::numeric_limits<double>::infinity();
      const double f2 = inside(q2) ? f(q2) : -std::numeric_limits<double>::infinity();
      best = std::max({best, f1, f2});
      if (f1 > f2) {
        h = m2;
      } else {
        l = m1;
      }
    }
    if (best < level) return false;
  }
  return true;
}

/// Distance in the patch's xy plane from `u` to the reported contact set (0 inside a surface
/// contact's outline).
inline double DistanceToContact(const ContactSet& set, const Eigen::Vector2d& u) {
  double best = std::numeric_limits<double>::infinity();
  if (!set.surface_L.empty()) {
    const std::size_t n = set.surface_L.size();
    bool inside = true;
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector2d a = set.surface_L[i].head<2>();
      const Eigen::Vector2d b = set.surface_L[(i + 1) % n].head<2>();
      const Eigen::Vector2d e = b - a;
      const Eigen::Vector2d d = u - a;
      if (e.x() * d.y() - e.y() * d.x() < -1e-12) inside = false;
      best = std::min(best, SegmentDistance(u, a, b));
    }
    return inside ? 0.0 : best;
  }
  for (const ContactLine& line : set.lines_L) {
    for (std::size_t i = 0; i + 1 < line.points_L.size(); ++i) {
      best = std::min(
          best, SegmentDistance(u, line.points_L[i].head<2>(), line.points_L[i + 1].head<2>()));
    }
  }
  for (const Eigen::Vector3d& p : set.points_L) best = std::min(best, (u - p.head<2>()).norm());
  return best;
}

/// The largest chord sagitta of the set's sampled curves (m): how far a polyline may lie from
/// the true arc or ring it samples.
inline double PolylineSlack(const ContactSet& set) {
  double slack = 0.0;
  for (const ContactLine& line : set.lines_L) {
    if (line.points_L.size() <= 2) continue;
    for (std::size_t i = 0; i + 1 < line.points_L.size(); ++i) {
      const double chord = (line.points_L[i + 1] - line.points_L[i]).norm();
      slack = std::max(slack, chord);
    }
  }
  return slack;
}

}  // namespace foothold::test
