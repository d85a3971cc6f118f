#include "fitting/pinhole_window.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include <Eigen/Dense>

#include "fitting/radius_predicate.h"

namespace foothold::internal {
namespace {

// A cloud is a pinhole image when at most this fraction of its valid points is off the model.
constexpr double kMaxExceptionFraction = 0.05;
// A point fits (M1) when its residual is at most this many pixels.
constexpr double kInlierPixels = 0.5;
// The model's parameters (Q, A, b) come from the valid points among about this many pixels, a
// uniform stride through the image. Only eps, z_min and the exceptions, which the bound relies on,
// are measured on every point (Build's measuring pass), so the sample changes how tight the window
// is, never what it finds.
constexpr std::size_t kModelFitPoints = 2048;
// The fewest valid points a camera model is estimated from.
constexpr std::size_t kMinValidPoints = 100;
// RadiusSample's lattice keeps at least this many window pixels per requested point: the ball
// covers about half of its window on a surface facing the camera (pi/4 of the window's box, less
// the returns off the surface), so the lattice then holds about twice the points asked for.
constexpr double kSamplePixelsPerPoint = 4.0;

struct Candidate {
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  Eigen::Matrix3d Q = Eigen::Matrix3d::Identity();
  Eigen::Matrix2d A = Eigen::Matrix2d::Zero();  // zero until a fit succeeds
  Eigen::Vector2d b = Eigen::Vector2d::Zero();
  Eigen::Vector2d h0 = Eigen::Vector2d::Zero();
  double tolerance = 0.0;      // kInlierPixels in normalized image units
  std::size_t exceptions = 0;  // sample points off the model
};

// The pixel offset g = h - h0 of image index i, h = (column, row).
Eigen::Vector2d Pixel(std::size_t i, int width, const Eigen::Vector2d& h0) {
  return {static_cast<double>(i % static_cast<std::size_t>(width)) - h0.x(),
          static_cast<double>(i / static_cast<std::size_t>(width)) - h0.y()};
}

// The camera axes: M minimizing sum |p^ x M h|^2 with |M|_F = 1 (p^ the unit ray, h the
// normalized homogeneous pixel). Since p^ x M h = [p^]x (h^T (x) I) vec(M), the normal matrix is
// sum (h h^T) (x) (I - p^ p^T). M = Q U (QR, U upper triangular like K^-1) gives the axes Q.
Eigen::Matrix3d CameraAxes(const std::vector<Eigen::Vector3f>& points,
                           const std::vector<std::size_t>& sample, const Eigen::Vector3d& origin,
                           int width, int height) {
  Eigen::Matrix<double, 9, 9> S = Eigen::Matrix<double, 9, 9>::Zero();
  const double scale = std::max(width, height);
  const Eigen::Vector2d center(0.5 * width, 0.5 * height);
  for (const std::size_t i : sample) {
    const Eigen::Vector3d d = points[i].cast<double>() - origin;
    const double n = d.norm();
    if (!(n > 0.0)) continue;
    const Eigen::Vector3d u = d / n;
    const Eigen::Matrix3d P = Eigen::Matrix3d::Identity() - u * u.transpose();
    Eigen::Vector3d h;
    h << Pixel(i, width, center) / scale, 1.0;
    for (int a = 0; a < 3; ++a) {
      for (int c = 0; c < 3; ++c) S.block<3, 3>(3 * a, 3 * c) += h(a) * h(c) * P;
    }
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 9, 9>> eig(S);
  const Eigen::Matrix<double, 9, 1> v = eig.eigenvectors().col(0);
  Eigen::Matrix3d M;
  for (int c = 0; c < 3; ++c) M.col(c) = v.segment<3>(3 * c);
  Eigen::HouseholderQR<Eigen::Matrix3d> qr(M);
  return qr.householderQ();
}

// Fits (M1) to the sample in the frame (origin, Q): least squares, then twice again over the
// points within kInlierPixels of the last fit.
Candidate FitModel(const std::vector<Eigen::Vector3f>& points,
                   const std::vector<std::size_t>& sample, const Eigen::Vector3d& origin,
                   Eigen::Matrix3d Q, int width, int height) {
  Candidate c;
  c.origin = origin;
  c.h0 = Eigen::Vector2d(0.5 * width, 0.5 * height);
  const std::size_t n = sample.size();
  std::vector<Eigen::Vector3d> q(n);
  std::size_t negative = 0;
  for (std::size_t k = 0; k < n; ++k) {
    q[k] = Q.transpose() * (points[sample[k]].cast<double>() - origin);
    if (q[k].z() < 0.0) ++negative;
  }
  if (2 * negative > n) {
    Q.col(2) = -Q.col(2);  // the optical axis must point at the scene (a reflection is fine)
    for (Eigen::Vector3d& v : q) v.z() = -v.z();
  }
  c.Q = Q;
  std::vector<char> inlier(n, 0);
  for (std::size_t k = 0; k < n; ++k) inlier[k] = q[k].z() > 0.0 ? 1 : 0;
  c.exceptions = n;
  for (int pass = 0; pass < 3; ++pass) {
    Eigen::Matrix3d N = Eigen::Matrix3d::Zero();
    Eigen::Matrix<double, 3, 2> rhs = Eigen::Matrix<double, 3, 2>::Zero();
    std::size_t used = 0;
    for (std::size_t k = 0; k < n; ++k) {
      if (!inlier[k]) continue;
      Eigen::Vector3d g;
      g << Pixel(sample[k], width, c.h0), 1.0;
      const Eigen::Vector2d m(q[k].x() / q[k].z(), q[k].y() / q[k].z());
      N += g * g.transpose();
      rhs += g * m.transpose();
      ++used;
    }
    if (used < 3) break;
    const Eigen::Matrix<double, 3, 2> X = N.ldlt().solve(rhs);  // rows: d/dcol, d/drow, offset
    c.A = X.topRows<2>().transpose();
    c.b = X.row(2).transpose();
    c.tolerance = kInlierPixels * Eigen::JacobiSVD<Eigen::Matrix2d>(c.A).singularValues()(1);
    c.exceptions = 0;
    for (std::size_t k = 0; k < n; ++k) {
      const Eigen::Vector2d g = Pixel(sample[k], width, c.h0);
      const Eigen::Vector2d m(q[k].x() / q[k].z(), q[k].y() / q[k].z());
      inlier[k] = q[k].z() > 0.0 && (m - c.A * g - c.b).cwiseAbs().maxCoeff() <= c.tolerance;
      if (!inlier[k]) ++c.exceptions;
    }
  }
  return c;
}

// The range of x/z over the fitting points of the ball: (B1) intersected with the corner bound.
void RatioRange(double qx, double qz, double r, double za, double zb, double* lo, double* hi) {
  *lo = std::min((qx - r) / za, (qx - r) / zb);
  *hi = std::max((qx + r) / za, (qx + r) / zb);
  if (qz > r) {
    const double den = qz * qz - r * r;
    const double root = std::sqrt(std::max(0.0, qx * qx + qz * qz - r * r));
    *lo = std::max(*lo, (qx * qz - r * root) / den);
    *hi = std::min(*hi, (qx * qz + r * root) / den);
  }
}

}  // namespace

std::optional<PinholeWindow> PinholeWindow::Build(const PointCloud& cloud, std::string* why) {
  if (!cloud.IsOrganized()) {
    *why = "the cloud is not organized (height = 1)";
    return std::nullopt;
  }
  if (static_cast<std::size_t>(cloud.width) * cloud.height != cloud.points.size()) {
    *why = "width x height does not match the point count";
    return std::nullopt;
  }
  const int width = static_cast<int>(cloud.width);
  const int height = static_cast<int>(cloud.height);
  const std::vector<Eigen::Vector3f>& points = cloud.points;
  // The sample: the valid points among every stride-th pixel, else (too few of those) all valid
  // points.
  std::vector<std::size_t> sample;
  for (std::size_t stride :
       {std::max<std::size_t>(1, points.size() / kModelFitPoints), std::size_t{1}}) {
    sample.clear();
    for (std::size_t i = 0; i < points.size(); i += stride) {
      if (IsValidPoint(points[i])) sample.push_back(i);
    }
    if (sample.size() >= kMinValidPoints) break;
  }
  if (sample.size() < kMinValidPoints) {
    *why = "fewer than 100 valid points to estimate the camera";
    return std::nullopt;
  }

  // The camera at the cloud's origin, else at its viewpoint (tried only when the origin leaves
  // sample points off the model).
  std::vector<Eigen::Vector3d> origins = {Eigen::Vector3d::Zero()};
  if (cloud.has_viewpoint && cloud.sensor_origin.norm() > 0.0) {
    origins.push_back(cloud.sensor_origin);
  }
  std::optional<Candidate> best;
  for (const Eigen::Vector3d& origin : origins) {
    if (best && best->exceptions == 0) break;
    const Eigen::Matrix3d Q = CameraAxes(points, sample, origin, width, height);
    Candidate c = FitModel(points, sample, origin, Q, width, height);
    if (!best || c.exceptions < best->exceptions) best = std::move(c);
  }
  const double det = best->A.determinant();
  if (!std::isfinite(det) || det == 0.0) {
    *why = "the cloud is not a pinhole image: no camera model fits its valid points";
    return std::nullopt;
  }

  // Measure (M2) over every valid point: the inliers go to the grid, the rest to the exceptions.
  // Written without a division per point: with q_z > 0, |m - p|_inf <= t is
  // max(|q_x - q_z p_x|, |q_y - q_z p_y|) <= t q_z, and eps only needs the residual of an inlier
  // that raises it (up to rounding, which the window's one-pixel margin covers).
  PinholeWindow w;
  w.width_ = width;
  w.height_ = height;
  w.origin_ = best->origin;
  w.Q_ = best->Q;
  w.A_ = best->A;
  w.A_inv_ = best->A.inverse();
  w.b_ = best->b;
  w.h0_ = best->h0;
  w.eps_ = 0.0;
  w.z_min_ = std::numeric_limits<double>::infinity();
  constexpr float nan = std::numeric_limits<float>::quiet_NaN();
  w.x_.assign(points.size(), nan);
  w.y_.assign(points.size(), nan);
  w.z_.assign(points.size(), nan);
  const Eigen::Matrix3d R = best->Q.transpose();
  const double tolerance = best->tolerance;
  std::size_t valid_count = 0;
  for (int row = 0; row < height; ++row) {
    const std::size_t base = static_cast<std::size_t>(row) * static_cast<std::size_t>(width);
    // The model's m at (0, row), and its step per column.
    const Eigen::Vector2d start = w.A_ * Eigen::Vector2d(-w.h0_.x(), row - w.h0_.y()) + w.b_;
    const Eigen::Vector2d step = w.A_.col(0);
    for (int col = 0; col < width; ++col) {
      const std::size_t i = base + static_cast<std::size_t>(col);
      const Eigen::Vector3f& p = points[i];
      if (!IsValidPoint(p)) continue;
      ++valid_count;
      const Eigen::Vector3d q = R * (p.cast<double>() - w.origin_);
      const Eigen::Vector2d predicted = start + static_cast<double>(col) * step;
      const double scaled = std::max(std::abs(q.x() - q.z() * predicted.x()),
                                     std::abs(q.y() - q.z() * predicted.y()));
      if (q.z() > 0.0 && scaled <= tolerance * q.z()) {
        w.x_[i] = p.x();
        w.y_[i] = p.y();
        w.z_[i] = p.z();
        if (scaled > w.eps_ * q.z()) w.eps_ = std::max(w.eps_, scaled / q.z());
        w.z_min_ = std::min(w.z_min_, q.z());
      } else {
        w.exceptions_.push_back(i);
        w.exception_points_.push_back(p);
      }
    }
  }
  w.valid_count_ = valid_count;
  const double exception_fraction =
      static_cast<double>(w.exceptions_.size()) / static_cast<double>(valid_count);
  if (!(exception_fraction <= kMaxExceptionFraction)) {
    *why = "the cloud is not a pinhole image: " + std::to_string(w.exceptions_.size()) + " of " +
           std::to_string(valid_count) + " valid points are off the camera model";
    return std::nullopt;
  }
  return w;
}

PinholeWindow::FloatBand PinholeWindow::MakeFloatBand(const Eigen::Vector3d& center, double r,
                                                      double r2) const {
  // A pixel's float distance D = |d_f|, d_f = fl(p - fl(c)) per coordinate (p is a float, exact),
  // is within a of the exact |p - c|: per coordinate fl(c) is within u |c| of c and the
  // subtraction within u |p - fl(c)|, u = 2^-24, so a <= u (1 + u) (|c| + |p - c| + a), and with
  // |p - c| <= D + a, a <= a1 (|c| + D) for a1 = 1.0001 u (u < 1e-7). Its float d2 = fl(dx^2 +
  // dy^2 + dz^2) is D^2 within (1 +- 3.01 u) (three roundings of non-negative terms; a fused
  // multiply-add only drops one). The double predicate fl(|p - c|^2) <= fl(r^2) holds for every
  // |p - c| <= r (1 - 2^-50) and fails for every |p - c| >= r (1 + 2^-50) (both sides within a
  // few 2^-53 of exact). Hence:
  //   surely within: D + a1 (|c| + D) <= r (1 - 2^-50), so that d2 <= inside with
  //     inside = ((r (1 - 2^-50) - a1 |c|) / (1 + a1))^2 (1 - 3.01 u),
  //   surely not: D - a1 (|c| + D) >= r (1 + 2^-50), so that d2 > outside with
  //     outside = ((r (1 + 2^-50) + a1 |c|) / (1 - a1))^2 (1 + 3.01 u),
  // each rounded to float away from the undecided band, and |c| bounded above by |c|_1 (the
  // centre's norm is not known exactly either). Far from the origin (|c| large against r) the band
  // widens and more pixels go to the double predicate: slower, never different.
  constexpr double u = 0x1p-24;
  constexpr double a1 = 1.0001 * u;
  // Bounds below 1e-20 are left out: there a subnormal square's absolute rounding is not small
  // against the 2^-50 margins.
  constexpr double kSmallest = 1e-20;
  const double c_norm = center.cwiseAbs().sum();
  const double r_abs = std::abs(r);
  const double near = (r_abs * (1.0 - 0x1p-50) - a1 * c_norm) / (1.0 + a1);
  const double inside = near * near * (1.0 - 3.01 * u) * (1.0 - 0x1p-50);
  const double far = (r_abs * (1.0 + 0x1p-50) + a1 * c_norm) / (1.0 - a1);
  const double outside = far * far * (1.0 + 3.01 * u) * (1.0 + 0x1p-50);
  // Rounded to float outward (the double products above round by far less than the 2^-50
  // margins). A NaN or infinite radius, or bounds out of float's normal range, leave the pixels
  // they would decide to the double predicate (a NaN pixel is never within).
  FloatBand band;
  const bool finite = std::isfinite(r2) && std::isfinite(outside);
  band.inside = finite && near > 0.0 && inside >= kSmallest
                    ? std::nextafter(static_cast<float>(inside), -INFINITY)
                    : -1.0f;
  band.outside = finite && outside >= kSmallest && outside < 1e38
                     ? std::nextafter(static_cast<float>(outside), INFINITY)
                     : std::numeric_limits<float>::infinity();
  return band;
}

void PinholeWindow::Radius(const Eigen::Vector3d& center, double radius_m,
                           std::vector<std::size_t>* out) const {
  Scan<false>(center, radius_m, nullptr, 0, out, nullptr);
}

int PinholeWindow::RadiusSample(const Eigen::Vector3d& center, double radius_m,
                                std::size_t max_points, std::vector<std::size_t>* out) const {
  const std::size_t first = out->size();
  const int stride = Scan<false>(center, radius_m, nullptr, max_points, out, nullptr);
  if (stride == 1 || out->size() - first >= max_points) return stride;
  // The lattice held fewer than max_points hits (a ball that fills little of its window, such
  // as a slanted surface's): every pixel, so that the sample is never smaller than
  // min(n, max_points).
  out->resize(first);
  return Scan<false>(center, radius_m, nullptr, 0, out, nullptr);
}

void PinholeWindow::RadiusOverBox(const Eigen::Vector3d& center, double radius_m,
                                  const Eigen::Matrix<double, 2, 3>& axes,
                                  const Eigen::Vector2d& half_m, std::vector<std::size_t>* out,
                                  std::vector<std::size_t>* over_box) const {
  // The margin. For a hit p of the ball, d = p - c, |d|_1 <= sqrt(3) r (1 + 2^-50), and a row a
  // with |a_j| <= alpha = 1 + 1e-6, the scan's float coordinate x_f = fl(sum fl(a_j) e_j),
  // e_j = fl(p_j - fl(c_j)), is within
  //     |x_f - a . d| <= alpha u (5 |d|_1 + |c|_1) (1 + 1e-4),   u = 2^-24,
  // of the exact one: |e_j - d_j| <= u (1 + u) |c_j| + u |d_j| (fl(c_j) and the subtraction),
  // |fl(a_j) - a_j| <= u alpha, and the three-term sum rounds by at most
  // gamma_3 = 3u / (1 - 3u) of sum |fl(a_j) e_j| (with or without fused multiply-adds); the
  // terms of order u^2 fit in the 1e-4. The double a . d of ComputePositiveResidual is within
  // 1e-15 |d|_1 of exact, which the 1e-4 covers too. So every hit with |a . d| <= h in double has
  // |x_f| <= h + m for m = 1.001 u (9 r + |c|_1) (5 sqrt(3) < 8.67), and the scan keeps the hits
  // with |x_f| <= fl(h + m) rounded up: a superset, never missing one.
  const double m = 1.001 * 0x1p-24 * (9.0 * std::abs(radius_m) + center.cwiseAbs().sum());
  FloatBox box;
  box.axes = axes.cast<float>();
  box.half_x = std::nextafter(static_cast<float>(half_m.x() + m), INFINITY);
  box.half_y = std::nextafter(static_cast<float>(half_m.y() + m), INFINITY);
  Scan<true>(center, radius_m, &box, 0, out, over_box);
}

template <bool kOverBox>
int PinholeWindow::Scan(const Eigen::Vector3d& center, double radius_m, const FloatBox* box,
                        std::size_t max_points, std::vector<std::size_t>* out,
                        std::vector<std::size_t>* over_box) const {
  int stride = 1;
  const double r = radius_m;
  const std::size_t first_over = kOverBox ? over_box->size() : 0;
  const double r2 = r * r;
  const std::size_t first = out->size();
  const Eigen::Vector3d qc = Q_.transpose() * (center - origin_);
  const double za = std::max(z_min_, qc.z() - r);
  const double zb = qc.z() + r;
  if (za <= zb) {
    Eigen::Vector2d lo;
    Eigen::Vector2d hi;
    RatioRange(qc.x(), qc.z(), r, za, zb, &lo.x(), &hi.x());
    RatioRange(qc.y(), qc.z(), r, za, zb, &lo.y(), &hi.y());
    lo.array() -= eps_;
    hi.array() += eps_;
    double col_lo = std::numeric_limits<double>::infinity();
    double col_hi = -col_lo;
    double row_lo = col_lo;
    double row_hi = -col_lo;
    for (int corner = 0; corner < 4; ++corner) {
      const Eigen::Vector2d m((corner & 1) ? hi.x() : lo.x(), (corner & 2) ? hi.y() : lo.y());
      const Eigen::Vector2d h = h0_ + A_inv_ * (m - b_);
      col_lo = std::min(col_lo, h.x());
      col_hi = std::max(col_hi, h.x());
      row_lo = std::min(row_lo, h.y());
      row_hi = std::max(row_hi, h.y());
    }
    // Widen by one pixel and clamp to the image; a NaN or huge bound (from a huge radius) opens
    // the window to the image edge, and a window entirely off the image scans nothing.
    const auto first_index = [](double v, int size) {
      if (!(v >= 1.0)) return 0;
      return v > size ? size : static_cast<int>(std::floor(v)) - 1;
    };
    const auto last_index = [](double v, int size) {
      if (!(v <= size - 2.0)) return size - 1;
      return v < -1.0 ? -1 : static_cast<int>(std::ceil(v)) + 1;
    };
    const int c0 = first_index(col_lo, width_);
    const int c1 = last_index(col_hi, width_);
    const int r0 = first_index(row_lo, height_);
    const int r1 = last_index(row_hi, height_);
    // Each run of up to kChunk pixels is classified in float, four at a time (the loop below
    // vectorizes over the coordinate arrays), by the bounds of FloatBand; then the hits are
    // appended without a branch (the count advances by the class), and only the few pixels whose
    // float distance cannot decide go to the double predicate. A push_back per hit reloads the
    // vector's end on every pixel and mispredicts at the ball's edges.
    constexpr int kChunk = 256;
    std::array<std::size_t, kChunk> hits;
    std::array<std::int32_t, kChunk> verdict;
    // With a box: FloatBox::Holds of each pixel, and a copy of the box on the stack for the
    // vectorized loop.
    std::array<std::int32_t, kChunk> in_box{};
    std::array<std::size_t, kChunk> box_hits;
    const FloatBox local_box = kOverBox ? *box : FloatBox{};
    // The window's pixels bound its hits: one allocation instead of a vector grown (and copied)
    // a dozen times for a few thousand neighbors.
    if (r0 <= r1 && c0 <= c1) {
      const std::size_t pixels =
          static_cast<std::size_t>(r1 - r0 + 1) * static_cast<std::size_t>(c1 - c0 + 1);
      if (max_points > 0) {
        const double s = std::floor(
            std::sqrt(static_cast<double>(pixels) / (kSamplePixelsPerPoint * max_points)));
        stride = static_cast<int>(std::clamp(s, 1.0, 64.0));
      }
      const auto lattice = [stride](int lo, int hi) {
        return static_cast<std::size_t>((hi - lo) / stride + 1);
      };
      out->reserve(out->size() + lattice(r0, r1) * lattice(c0, c1));
      if constexpr (kOverBox) over_box->reserve(over_box->size() + pixels);
    }
    const FloatBand band = MakeFloatBand(center, r, r2);
    const Eigen::Vector3d c = center;
    const float cx = static_cast<float>(c.x()), cy = static_cast<float>(c.y());
    const float cz = static_cast<float>(c.z());
    // The lattice: rows and columns that are multiples of the stride (of the image, so that a
    // sample does not shift with the window). Each lattice row's pixels are classified in full
    // (the vectorized loop), and only its lattice columns appended.
    for (int row = (r0 + stride - 1) / stride * stride; row <= r1; row += stride) {
      const std::size_t base = static_cast<std::size_t>(row) * static_cast<std::size_t>(width_);
      for (int start = c0; start <= c1; start += kChunk) {
        const int end = std::min(c1 + 1, start + kChunk);
        const std::size_t from = base + static_cast<std::size_t>(start);
        const int length = end - start;
        const float* xs = x_.data() + from;
        const float* ys = y_.data() + from;
        const float* zs = z_.data() + from;
        for (int k = 0; k < length; ++k) {
          const float dx = xs[k] - cx, dy = ys[k] - cy, dz = zs[k] - cz;
          const float d2 = dx * dx + dy * dy + dz * dz;
          // 2: surely within, 1: undecided, 0: surely not (and NaN: an invalid pixel).
          verdict[k] = static_cast<std::int32_t>(d2 <= band.inside) +
                       static_cast<std::int32_t>(d2 <= band.outside);
          if constexpr (kOverBox) in_box[k] = local_box.Holds(dx, dy, dz);
        }
        std::size_t count = 0;
        std::size_t box_count = 0;
        for (int k = (stride - start % stride) % stride; k < length; k += stride) {
          const std::size_t i = from + static_cast<std::size_t>(k);
          std::int32_t v = verdict[k];
          if (v == 1) v = WithinRadius(Eigen::Vector3f(x_[i], y_[i], z_[i]), c, r2) ? 2 : 0;
          hits[count] = i;
          count += static_cast<std::size_t>(v >> 1);
          if constexpr (kOverBox) {
            box_hits[box_count] = i;
            box_count += static_cast<std::size_t>((v >> 1) & in_box[k]);
          }
        }
        out->insert(out->end(), hits.begin(), hits.begin() + static_cast<std::ptrdiff_t>(count));
        if constexpr (kOverBox) {
          over_box->insert(over_box->end(), box_hits.begin(),
                           box_hits.begin() + static_cast<std::ptrdiff_t>(box_count));
        }
      }
    }
  }
  if (!exceptions_.empty()) {
    const std::size_t middle = out->size();
    const std::size_t middle_over = kOverBox ? over_box->size() : 0;
    const auto columns = static_cast<std::size_t>(width_);
    const auto step = static_cast<std::size_t>(stride);
    for (std::size_t k = 0; k < exceptions_.size(); ++k) {
      const Eigen::Vector3f& p = exception_points_[k];
      // On a lattice, only the exceptions at its pixels (so that every hit stands for s^2).
      const std::size_t i = exceptions_[k];
      if (stride > 1 && ((i % columns) % step != 0 || (i / columns) % step != 0)) continue;
      if (!WithinRadius(p, center, r2)) continue;
      out->push_back(exceptions_[k]);
      if constexpr (kOverBox) {
        // The same float test as the scan's (so the same margin holds).
        if (box->Holds(p.x() - static_cast<float>(center.x()),
                       p.y() - static_cast<float>(center.y()),
                       p.z() - static_cast<float>(center.z())) != 0) {
          over_box->push_back(exceptions_[k]);
        }
      }
    }
    std::inplace_merge(out->begin() + static_cast<std::ptrdiff_t>(first),
                       out->begin() + static_cast<std::ptrdiff_t>(middle), out->end());
    if constexpr (kOverBox) {
      std::inplace_merge(over_box->begin() + static_cast<std::ptrdiff_t>(first_over),
                         over_box->begin() + static_cast<std::ptrdiff_t>(middle_over),
                         over_box->end());
    }
  }
  return stride;
}

}  // namespace foothold::internal
