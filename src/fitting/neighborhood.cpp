#include "foothold/fitting/neighborhood.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

#include "fitting/every_kth.h"
#include "fitting/kd_tree.h"
#include "fitting/pinhole_window.h"
#include "foothold/common/error.h"

namespace foothold {

struct NeighborhoodIndex::Impl {
  std::optional<internal::KdTree> tree;
  std::optional<internal::PinholeWindow> window;
  std::size_t cloud_size = 0;
};

NeighborhoodIndex::NeighborhoodIndex(const PointCloud& cloud, NeighborhoodSearch method)
    : impl_(std::make_unique<Impl>()) {
  impl_->cloud_size = cloud.points.size();
  if (method != NeighborhoodSearch::kKdTree) {
    std::string why;
    impl_->window = internal::PinholeWindow::Build(cloud, &why);
    if (!impl_->window && method == NeighborhoodSearch::kImageWindow) {
      ThrowInvalid("NeighborhoodSearch", "kImageWindow",
                   "needs an organized pinhole image: " + why);
    }
  }
  if (!impl_->window) impl_->tree.emplace(cloud.points);
}

NeighborhoodIndex::~NeighborhoodIndex() = default;
NeighborhoodIndex::NeighborhoodIndex(NeighborhoodIndex&&) noexcept = default;
NeighborhoodIndex& NeighborhoodIndex::operator=(NeighborhoodIndex&&) noexcept = default;

std::vector<std::size_t> NeighborhoodIndex::Radius(const Eigen::Vector3d& center_W,
                                                   double radius_m) const {
  std::vector<std::size_t> indices;
  Radius(center_W, radius_m, &indices);
  return indices;
}

namespace {

void RequireQuery(const Eigen::Vector3d& center_W, double radius_m,
                  const std::vector<std::size_t>* indices) {
  RequireValue(indices != nullptr, "indices", "null", "must point to a vector");
  for (int i = 0; i < 3; ++i) {
    RequireValue(std::isfinite(center_W(i)), "center_W[" + std::to_string(i) + "]", center_W(i),
                 "must be finite (m)");
  }
  RequireValue(std::isfinite(radius_m) && radius_m >= 0.0, "radius_m", radius_m,
               "must satisfy 0 <= radius < inf (m)");
}

}  // namespace

void NeighborhoodIndex::Radius(const Eigen::Vector3d& center_W, double radius_m,
                               std::vector<std::size_t>* indices) const {
  RequireQuery(center_W, radius_m, indices);
  indices->clear();
  if (impl_->window) {
    impl_->window->Radius(center_W, radius_m, indices);
  } else {
    impl_->tree->Radius(center_W, radius_m, indices);
    std::sort(indices->begin(), indices->end());
  }
}

std::size_t NeighborhoodIndex::RadiusSample(const Eigen::Vector3d& center_W, double radius_m,
                                            std::size_t max_points,
                                            std::vector<std::size_t>* indices) const {
  RequireQuery(center_W, radius_m, indices);
  RequireValue(max_points > 0, "max_points", max_points, "must be > 0");
  indices->clear();
  std::size_t n = 0;
  if (impl_->window) {
    const auto stride = static_cast<std::size_t>(
        impl_->window->RadiusSample(center_W, radius_m, max_points, indices));
    n = indices->size() * stride * stride;
  } else {
    impl_->tree->Radius(center_W, radius_m, indices);
    std::sort(indices->begin(), indices->end());
    n = indices->size();
  }
  internal::KeepEveryKth(indices, max_points);
  return n;
}

void NeighborhoodIndex::RadiusOverBox(const Eigen::Vector3d& center_W, double radius_m,
                                      const Eigen::Matrix<double, 2, 3>& axes_W,
                                      const Eigen::Vector2d& half_m,
                                      std::vector<std::size_t>* indices,
                                      std::vector<std::size_t>* over_box) const {
  RequireQuery(center_W, radius_m, indices);
  RequireValue(over_box != nullptr, "over_box", "null", "must point to a vector");
  RequireValue(over_box != indices, "over_box", "the indices vector",
               "must be another vector than indices");
  for (int k = 0; k < 2; ++k) {
    const double norm = axes_W.row(k).norm();
    RequireValue(std::isfinite(norm) && norm <= 1.0 + 1e-6, "axes_W.row(" + std::to_string(k) + ")",
                 axes_W.row(k), "must be finite with norm <= 1 + 1e-6");
    RequireValue(std::isfinite(half_m(k)) && half_m(k) >= 0.0, "half_m[" + std::to_string(k) + "]",
                 half_m(k), "must be finite and >= 0 (m)");
  }
  indices->clear();
  over_box->clear();
  if (impl_->window) {
    impl_->window->RadiusOverBox(center_W, radius_m, axes_W, half_m, indices, over_box);
    return;
  }
  impl_->tree->RadiusOverBox(center_W, radius_m, axes_W, half_m, indices, over_box);
  std::sort(indices->begin(), indices->end());
  std::sort(over_box->begin(), over_box->end());
}

NeighborhoodSearch NeighborhoodIndex::method() const {
  return impl_->window ? NeighborhoodSearch::kImageWindow : NeighborhoodSearch::kKdTree;
}

std::size_t NeighborhoodIndex::valid_count() const {
  return impl_->window ? impl_->window->valid_count() : impl_->tree->size();
}

std::size_t NeighborhoodIndex::cloud_size() const { return impl_->cloud_size; }

}  // namespace foothold
