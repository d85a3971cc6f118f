// The image-window radius search for organized clouds from a pinhole camera. Private.
//
// Model. A pinhole camera at o, with optical frame axes Q (columns: image right, image down,
// optical axis), sees a point p at pixel h = (col, row) exactly when, with q = Q^T (p - o),
//     m(q) = (q_x / q_z, q_y / q_z) = A (h - h0) + b                                      (M1)
// for a 2x2 matrix A and a 2-vector b (the inverse intrinsics; A may hold skew). Build() finds
// o (the cloud origin or the PCD viewpoint), Q (from the homogeneous fit (p - o) x M h = 0 and
// the QR factors of M) and (A, b) (least squares), all from a sample of the valid points, then
// MEASURES over every valid point of the cloud
//     eps = max_i |m(q_i) - A (h_i - h0) - b|_inf                                        (M2)
// over the points that fit (M1) to within half a pixel; the others (such as (0, 0, 0) returns)
// are kept in a short exception list that every query checks one by one.
//
// Bound. For a query ball B(c, r), with qc = Q^T (c - o), every fitting point p in B has
// q_z >= z_min (the smallest q_z measured in Build) and m(q) inside the box
//     X = [tx-, tx+] x [ty-, ty+],
// the intersection of (i) the exact range of x/z over the ball when qc_z > r: the planes
// x = t z tangent to B, |qc_x - t qc_z| / sqrt(1 + t^2) = r, give
//     t+- = (qc_x qc_z +- r sqrt(qc_x^2 + qc_z^2 - r^2)) / (qc_z^2 - r^2),                 (B1)
// and (ii) the corner range of x/z over the box [qc_x - r, qc_x + r] x [za, zb],
// za = max(z_min, qc_z - r), zb = qc_z + r (x/z is monotone in x and in z on z > 0, so its
// extremes over that box are at its corners; this bound needs no assumption on qc_z). (Same for
// y.) By (M2) its pixel h then satisfies A (h - h0) + b in X (+) [-eps, eps]^2, so h lies in the
// image of that box under the affine map m -> h0 + A^-1 (m - b): a parallelogram inside the
// bounding box of its four mapped corners. The window is that bounding box widened by one
// pixel on each side (far more than floating-point rounding of these few operations), so it
// holds every fitting point of B; the exception list holds the rest. Hence the search is
// complete, and it is exact because each candidate then passes the same predicate as the k-d
// tree (internal::WithinRadius).
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "foothold/cloud/point_cloud.h"

namespace foothold::internal {

class PinholeWindow {
 public:
  /// The model of `cloud` or, when the cloud is not organized or is not a pinhole image (too
  /// many points off the model), nullopt with the reason in `*why`.
  static std::optional<PinholeWindow> Build(const PointCloud& cloud, std::string* why);

  /// Appends to `out`, in increasing index order, every valid point with
  /// internal::WithinRadius(p, center, radius^2).
  void Radius(const Eigen::Vector3d& center, double radius_m, std::vector<std::size_t>* out) const;

  /// A sample of Radius's hits into `out`, increasing: those at the pixels whose column and row
  /// are multiples of a stride s (the largest in [1, 64] with at least kSamplePixelsPerPoint x
  /// max_points x s^2 pixels in the window), the exception points among them included; when
  /// that lattice holds fewer than max_points hits, every hit (s = 1). Returns s. The lattice
  /// rows are read in full (their pixels classified by the vectorized loop), the other rows not.
  int RadiusSample(const Eigen::Vector3d& center, double radius_m, std::size_t max_points,
                   std::vector<std::size_t>* out) const;

  /// Radius into `out`, and into `over_box` the hits whose float coordinates along the rows of
  /// `axes` (norm <= 1 + 1e-6) from `center` are within `half_m` widened by the proven margin
  /// of NeighborhoodIndex::RadiusOverBox (a superset of the hits over the box in double).
  void RadiusOverBox(const Eigen::Vector3d& center, double radius_m,
                     const Eigen::Matrix<double, 2, 3>& axes, const Eigen::Vector2d& half_m,
                     std::vector<std::size_t>* out, std::vector<std::size_t>* over_box) const;

  /// The measured model error eps of (M2) (normalized image units) and the exception count.
  double model_error() const { return eps_; }
  std::size_t exception_count() const { return exceptions_.size(); }
  std::size_t valid_count() const { return valid_count_; }

 private:
  PinholeWindow() = default;

  // The float squared distances that decide the predicate (Radius): d2 <= inside is within,
  // d2 > outside is not, and between them the double predicate decides.
  struct FloatBand {
    float inside = -1.0f;
    float outside = 0.0f;
  };
  FloatBand MakeFloatBand(const Eigen::Vector3d& center, double r, double r2) const;

  // The box of RadiusOverBox in float: its axes and its half sides widened by the margin.
  struct FloatBox {
    Eigen::Matrix<float, 2, 3> axes;
    float half_x = 0.0f;
    float half_y = 0.0f;
    // 1 when the float offset (dx, dy, dz) from the centre lies over the widened box, else 0.
    std::int32_t Holds(float dx, float dy, float dz) const {
      const float bx = axes(0, 0) * dx + axes(0, 1) * dy + axes(0, 2) * dz;
      const float by = axes(1, 0) * dx + axes(1, 1) * dy + axes(1, 2) * dz;
      return static_cast<std::int32_t>(std::abs(bx) <= half_x) &
             static_cast<std::int32_t>(std::abs(by) <= half_y);
    }
  };
  // Every search: over_box and box are null for Radius; max_points > 0 scans RadiusSample's
  // lattice (and returns its stride), 0 every pixel (and returns 1).
  template <bool kOverBox>
  int Scan(const Eigen::Vector3d& center, double radius_m, const FloatBox* box,
           std::size_t max_points, std::vector<std::size_t>* out,
           std::vector<std::size_t>* over_box) const;

  int width_ = 0;
  int height_ = 0;
  // The cloud's coordinates, one array each (the scan reads four pixels at a time); invalid and
  // exception points are NaN.
  std::vector<float> x_, y_, z_;
  std::vector<std::size_t> exceptions_;  // valid points off the model, increasing
  std::vector<Eigen::Vector3f> exception_points_;
  std::size_t valid_count_ = 0;
  Eigen::Vector3d origin_ = Eigen::Vector3d::Zero();  // o
  Eigen::Matrix3d Q_ = Eigen::Matrix3d::Identity();   // optical frame axes
  Eigen::Matrix2d A_ = Eigen::Matrix2d::Identity();   // (M1)
  Eigen::Matrix2d A_inv_ = Eigen::Matrix2d::Identity();
  Eigen::Vector2d b_ = Eigen::Vector2d::Zero();
  Eigen::Vector2d h0_ = Eigen::Vector2d::Zero();
  double eps_ = 0.0;
  double z_min_ = 0.0;
};

}  // namespace foothold::internal
