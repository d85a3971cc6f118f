// The boundary of a patch: a closed convex region in the patch's local xy plane (meters).
//
//  circle     d = [r]                    x^2/r^2 + y^2/r^2 <= 1            (paper Eq. 2)
//  ellipse    d = [dx, dy]               x^2/dx^2 + y^2/dy^2 <= 1          (paper Eq. 2)
//  rectangle  d = [dx, dy]               |x| <= dx, |y| <= dy              (paper Eqs. 3-4)
//  quad       d = [d1, d2, d3, d4, g]    convex quadrilateral with vertices
//             v_i = d_i (cos a_i, sin a_i), a = (g, pi - g, pi + g, -g), 0 < g < pi/2.
//             Its diagonals v1-v3 and v2-v4 cross at the origin, so it is always convex and
//             contains the origin.
#pragma once

#include <array>
#include <span>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>

namespace foothold {

enum class BoundaryType { kCircle, kEllipse, kRectangle, kQuad };

/// Every boundary type, in declaration order.
inline constexpr BoundaryType kAllBoundaryTypes[] = {BoundaryType::kCircle, BoundaryType::kEllipse,
                                                     BoundaryType::kRectangle, BoundaryType::kQuad};

/// "circle", "ellipse", "rectangle" or "quad".
std::string_view ToString(BoundaryType type);
/// @throws std::invalid_argument naming `field` for an unknown name.
BoundaryType BoundaryTypeFromString(std::string_view name, std::string_view field = "boundary");

class Boundary {
 public:
  /// @throws std::invalid_argument unless 0 < radius_m < inf.
  static Boundary Circle(double radius_m);
  /// @throws std::invalid_argument unless both radii are positive and finite.
  static Boundary Ellipse(double dx_m, double dy_m);
  /// @throws std::invalid_argument unless both half-widths are positive and finite.
  static Boundary Rectangle(double dx_m, double dy_m);
  /// @throws std::invalid_argument unless every d_i > 0 is finite and 0 < gamma < pi/2.
  static Boundary Quad(double d1_m, double d2_m, double d3_m, double d4_m, double gamma_rad);
  /// From the patch JSON "d" array for `type` (1, 2, 2 or 5 values).
  /// @throws std::invalid_argument naming `field` for a wrong count or a value out of range.
  static Boundary FromParameters(BoundaryType type, std::span<const double> d,
                                 std::string_view field = "d");

  BoundaryType type() const { return type_; }
  /// The "d" parameters in the order above.
  std::span<const double> parameters() const { return {d_.data(), count_}; }

  /// Implicit boundary function, <= 0 inside. Circle and ellipse: Eq. 2 (dimensionless).
  /// Rectangle and quad: the largest signed distance (m) from u to the edges' lines (Eq. 4).
  double Implicit(const Eigen::Vector2d& u) const;
  /// Implicit(u) <= tolerance.
  bool Contains(const Eigen::Vector2d& u, double tolerance = 0.0) const;

  /// The vertices of a rectangle or quad, counter-clockwise starting with v1; empty for conics.
  std::vector<Eigen::Vector2d> Vertices() const;
  bool IsPolygon() const {
    return type_ == BoundaryType::kRectangle || type_ == BoundaryType::kQuad;
  }

  /// Enclosed area (m^2).
  double Area() const;
  /// Axis-aligned bounding box in the local xy plane: (min, max) corners (m).
  std::pair<Eigen::Vector2d, Eigen::Vector2d> BoundingBox() const;
  /// Distance from the origin to the nearest boundary point (m): the largest circle about the
  /// origin inside the boundary.
  double InscribedRadius() const;
  /// Distance from the origin to the farthest boundary point (m).
  double CircumscribedRadius() const;

  /// Points on the boundary curve (m), counter-clockwise. Circle and ellipse: exactly `n` points
  /// (dx cos a, dy sin a) at a = 2 pi i / n, starting at (dx, 0). Rectangle and quad: exactly
  /// max(n, 4) points starting at v1, every vertex included, the others spread over the edges in
  /// proportion to their lengths.
  /// @throws std::invalid_argument if n < 3.
  std::vector<Eigen::Vector2d> SamplePerimeter(int n) const;

  /// Same type and parameters.
  bool operator==(const Boundary& other) const {
    return type_ == other.type_ && count_ == other.count_ && d_ == other.d_;
  }

 private:
  explicit Boundary(BoundaryType type);
  void CacheCorners();

  BoundaryType type_;
  std::array<double, 5> d_{};
  std::size_t count_ = 0;
  // Derived from d_ (polygons only): corners, outward unit edge normals and edge-line offsets.
  std::array<Eigen::Vector2d, 4> corners_{};
  std::array<Eigen::Vector2d, 4> edge_normals_{};
  std::array<double, 4> edge_offsets_{};
};

}  // namespace foothold
