#include "foothold/fitting/neighborhood.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <string>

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

void NeighborhoodIndex::Radius(const Eigen::Vector3d& center_W, double radius_m,
                               std::vector<std::size_t>* indices) const {
  RequireValue(indices != nullptr, "indices", "null", "must point to a vector");
  for (int i = 0; i < 3; ++i) {
    RequireValue(std::isfinite(center_W(i)), "center_W[" + std::to_string(i) + "]", center_W(i),
                 "must be finite (m)");
  }
  RequireValue(std::isfinite(radius_m) && radius_m >= 0.0, "radius_m", radius_m,
               "must satisfy 0 <= radius < inf (m)");
  indices->clear();
  if (impl_->window) {
    impl_->window->Radius(center_W, radius_m, indices);
  } else {
    impl_->tree->Radius(center_W, radius_m, indices);
    std::sort(indices->begin(), indices->end());
  }
}

NeighborhoodSearch NeighborhoodIndex::method() const {
  return impl_->window ? NeighborhoodSearch::kImageWindow : NeighborhoodSearch::kKdTree;
}

std::size_t NeighborhoodIndex::valid_count() const {
  return impl_->window ? impl_->window->valid_count() : impl_->tree->size();
}

std::size_t NeighborhoodIndex::cloud_size() const { return impl_->cloud_size; }

}  // namespace foothold
