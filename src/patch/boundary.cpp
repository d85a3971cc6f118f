#include "foothold/patch/boundary.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/enum_text.h"
#include "foothold/common/error.h"

namespace foothold {
namespace {

void RequireLength(double value, const std::string& field) {
  RequireValue(std::isfinite(value) && value > 0.0, field, value,
               "must be a finite length > 0 (m)");
}

double Cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

}  // namespace

std::string_view ToString(BoundaryType type) {
  switch (type) {
    case BoundaryType::kCircle:
      return "circle";
    case BoundaryType::kEllipse:
      return "ellipse";
    case BoundaryType::kRectangle:
      return "rectangle";
    case BoundaryType::kQuad:
      return "quad";
  }
  return "unknown";
}

BoundaryType BoundaryTypeFromString(std::string_view name, std::string_view field) {
  return internal::EnumFromText<BoundaryType>(
      name, static_cast<std::size_t>(BoundaryType::kQuad) + 1, field);
}

Boundary::Boundary(BoundaryType type) : type_(type) {}

Boundary Boundary::Circle(double radius_m) {
  const double d[] = {radius_m};
  return FromParameters(BoundaryType::kCircle, d);
}

Boundary Boundary::Ellipse(double dx_m, double dy_m) {
  const double d[] = {dx_m, dy_m};
  return FromParameters(BoundaryType::kEllipse, d);
}

Boundary Boundary::Rectangle(double dx_m, double dy_m) {
  const double d[] = {dx_m, dy_m};
  return FromParameters(BoundaryType::kRectangle, d);
}

Boundary Boundary::Quad(double d1_m, double d2_m, double d3_m, double d4_m, double gamma_rad) {
  const double d[] = {d1_m, d2_m, d3_m, d4_m, gamma_rad};
  return FromParameters(BoundaryType::kQuad, d);
}

Boundary Boundary::FromParameters(BoundaryType type, std::span<const double> d,
                                  std::string_view field) {
  const std::size_t expected = type == BoundaryType::kCircle ? 1
                               : type == BoundaryType::kQuad ? 5
                                                             : 2;
  const std::string name(field);
  if (d.size() != expected) {
    ThrowInvalid(name + ".size", d.size(),
                 "a " + std::string(ToString(type)) + " boundary takes " +
                     std::to_string(expected) + " values");
  }
  const std::size_t lengths = type == BoundaryType::kQuad ? 4 : expected;
  for (std::size_t i = 0; i < lengths; ++i) {
    RequireLength(d[i], name + "[" + std::to_string(i) + "]");
  }
  if (type == BoundaryType::kQuad) {
    RequireValue(std::isfinite(d[4]) && d[4] > 0.0 && d[4] < M_PI / 2.0, name + "[4]", d[4],
                 "quad half-angle gamma must satisfy 0 < gamma < pi/2 (rad)");
  }
  Boundary b(type);
  b.count_ = expected;
  std::copy(d.begin(), d.end(), b.d_.begin());
  b.CacheCorners();
  return b;
}

void Boundary::CacheCorners() {
  if (type_ == BoundaryType::kRectangle) {
    corners_ = {Eigen::Vector2d(d_[0], d_[1]), Eigen::Vector2d(-d_[0], d_[1]),
                Eigen::Vector2d(-d_[0], -d_[1]), Eigen::Vector2d(d_[0], -d_[1])};
  } else if (type_ == BoundaryType::kQuad) {
    const double g = d_[4];
    const double angles[4] = {g, M_PI - g, M_PI + g, -g};
    for (std::size_t i = 0; i < 4; ++i) {
      corners_[i] = d_[i] * Eigen::Vector2d(std::cos(angles[i]), std::sin(angles[i]));
    }
  } else {
    return;
  }
  // Outward unit normal n_i of edge i (from corner i to i + 1, counter-clockwise) and its line's
  // offset b_i, so that n_i . u - b_i is the signed distance from u to the edge's line.
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector2d e = corners_[(i + 1) % 4] - corners_[i];
    edge_normals_[i] = Eigen::Vector2d(e.y(), -e.x()) / e.norm();
    edge_offsets_[i] = edge_normals_[i].dot(corners_[i]);
  }
}

double Boundary::Implicit(const Eigen::Vector2d& u) const {
  switch (type_) {
    case BoundaryType::kCircle:
      return u.squaredNorm() / (d_[0] * d_[0]) - 1.0;
    case BoundaryType::kEllipse:
      return u.x() * u.x() / (d_[0] * d_[0]) + u.y() * u.y() / (d_[1] * d_[1]) - 1.0;
    case BoundaryType::kRectangle:
      return std::max(std::abs(u.x()) - d_[0], std::abs(u.y()) - d_[1]);
    case BoundaryType::kQuad: {
      double worst = -std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < 4; ++i) {
        worst = std::max(worst, edge_normals_[i].dot(u) - edge_offsets_[i]);
      }
      return worst;
    }
  }
  return std::numeric_limits<double>::quiet_NaN();
}

bool Boundary::Contains(const Eigen::Vector2d& u, double tolerance) const {
  return Implicit(u) <= tolerance;
}

std::vector<Eigen::Vector2d> Boundary::Vertices() const {
  if (!IsPolygon()) return {};
  return {corners_.begin(), corners_.end()};
}

double Boundary::Area() const {
  switch (type_) {
    case BoundaryType::kCircle:
      return M_PI * d_[0] * d_[0];
    case BoundaryType::kEllipse:
      return M_PI * d_[0] * d_[1];
    case BoundaryType::kRectangle:
      return 4.0 * d_[0] * d_[1];
    case BoundaryType::kQuad:
      // Diagonals of lengths d1 + d3 and d2 + d4 crossing at angle pi - 2 gamma.
      return 0.5 * (d_[0] + d_[2]) * (d_[1] + d_[3]) * std::sin(2.0 * d_[4]);
  }
  return 0.0;
}

std::pair<Eigen::Vector2d, Eigen::Vector2d> Boundary::BoundingBox() const {
  switch (type_) {
    case BoundaryType::kCircle:
      return {Eigen::Vector2d(-d_[0], -d_[0]), Eigen::Vector2d(d_[0], d_[0])};
    case BoundaryType::kEllipse:
    case BoundaryType::kRectangle:
      return {Eigen::Vector2d(-d_[0], -d_[1]), Eigen::Vector2d(d_[0], d_[1])};
    case BoundaryType::kQuad: {
      Eigen::Vector2d lo = Eigen::Vector2d::Constant(std::numeric_limits<double>::infinity());
      Eigen::Vector2d hi = -lo;
      for (const Eigen::Vector2d& v : Vertices()) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
      }
      return {lo, hi};
    }
  }
  return {};
}

double Boundary::InscribedRadius() const {
  switch (type_) {
    case BoundaryType::kCircle:
      return d_[0];
    case BoundaryType::kEllipse:
    case BoundaryType::kRectangle:
      return std::min(d_[0], d_[1]);
    case BoundaryType::kQuad: {
      const std::vector<Eigen::Vector2d> v = Vertices();
      double r = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < 4; ++i) {
        const Eigen::Vector2d e = v[(i + 1) % 4] - v[i];
        // Twice the area of the triangle (origin, v_i, v_i+1) over its base.
        r = std::min(r, Cross(v[i], e) / e.norm());
      }
      return r;
    }
  }
  return 0.0;
}

double Boundary::CircumscribedRadius() const {
  switch (type_) {
    case BoundaryType::kCircle:
      return d_[0];
    case BoundaryType::kEllipse:
      return std::max(d_[0], d_[1]);
    case BoundaryType::kRectangle:
      return std::hypot(d_[0], d_[1]);
    case BoundaryType::kQuad:
      return *std::max_element(d_.begin(), d_.begin() + 4);
  }
  return 0.0;
}

std::vector<Eigen::Vector2d> Boundary::SamplePerimeter(int n) const {
  RequireValue(n >= 3, "n", n, "must be >= 3");
  std::vector<Eigen::Vector2d> out;
  out.reserve(static_cast<std::size_t>(n) + 4);
  if (!IsPolygon()) {
    const double dx = d_[0];
    const double dy = type_ == BoundaryType::kCircle ? d_[0] : d_[1];
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * M_PI * i / n;
      out.emplace_back(dx * std::cos(a), dy * std::sin(a));
    }
    return out;
  }
  // Polygons: max(n, 4) points, every vertex among them. Each edge gets at least its start
  // vertex; the other points go to the edges in proportion to their lengths (largest remainder).
  const std::vector<Eigen::Vector2d> v = Vertices();
  const int total = std::max(n, 4);
  double lengths[4];
  double perimeter = 0.0;
  for (std::size_t i = 0; i < 4; ++i) {
    lengths[i] = (v[(i + 1) % 4] - v[i]).norm();
    perimeter += lengths[i];
  }
  int counts[4];
  double remainders[4];
  int assigned = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    const double share = (total - 4) * lengths[i] / perimeter;
    counts[i] = 1 + static_cast<int>(std::floor(share));
    remainders[i] = share - std::floor(share);
    assigned += counts[i];
  }
  while (assigned < total) {
    const std::size_t i =
        static_cast<std::size_t>(std::max_element(remainders, remainders + 4) - remainders);
    ++counts[i];
    remainders[i] = -1.0;
    ++assigned;
  }
  for (std::size_t i = 0; i < 4; ++i) {
    const Eigen::Vector2d e = v[(i + 1) % 4] - v[i];
    for (int j = 0; j < counts[i]; ++j)
      out.push_back(v[i] + e * (static_cast<double>(j) / counts[i]));
  }
  return out;
}

}  // namespace foothold
