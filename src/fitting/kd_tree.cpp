#include "fitting/kd_tree.h"

#include <cstdint>
#include <limits>

#include <nanoflann.hpp>

#include "fitting/radius_predicate.h"
#include "foothold/common/error.h"

namespace foothold::internal {
namespace {

// nanoflann's dataset adaptor over the compact copy of the valid points.
struct PointsAdaptor {
  const std::vector<Eigen::Vector3f>* points = nullptr;
  std::size_t kdtree_get_point_count() const { return points->size(); }
  double kdtree_get_pt(std::uint32_t i, std::size_t dim) const {
    return static_cast<double>((*points)[i][static_cast<Eigen::Index>(dim)]);
  }
  template <class BoundingBox>
  bool kdtree_get_bbox(BoundingBox& /*bbox*/) const {
    return false;
  }
};

using Tree =
    nanoflann::KDTreeSingleIndexAdaptor<nanoflann::L2_Simple_Adaptor<double, PointsAdaptor>,
                                        PointsAdaptor, 3, std::uint32_t>;

// A radius result set that prunes with a slightly inflated squared radius (so that the tree's
// own rounding can never drop a point) and then applies the exact shared predicate.
class ExactRadiusSet {
 public:
  using DistanceType = double;
  using IndexType = std::uint32_t;

  ExactRadiusSet(const std::vector<Eigen::Vector3f>& points,
                 const std::vector<std::uint32_t>& original, const Eigen::Vector3d& center,
                 double radius_sq, std::vector<std::size_t>* out)
      : points_(points),
        original_(original),
        center_(center),
        radius_sq_(radius_sq),
        prune_sq_(radius_sq * (1.0 + 1e-9) + 1e-300),
        out_(out) {}

  bool full() const { return true; }
  double worstDist() const { return prune_sq_; }
  // Also collect the hits over a box into `over` (RadiusOverBox).
  void AlsoOverBox(const Eigen::Matrix<double, 2, 3>& axes, const Eigen::Vector2d& half,
                   std::vector<std::size_t>* over) {
    axes_ = axes;
    half_ = half;
    over_ = over;
  }

  bool addPoint(double /*tree_distance_sq*/, std::uint32_t i) {
    if (!WithinRadius(points_[i], center_, radius_sq_)) return true;
    out_->push_back(original_[i]);
    if (over_ != nullptr && WithinBox(points_[i], center_, axes_, half_)) {
      over_->push_back(original_[i]);
    }
    return true;
  }

 private:
  const std::vector<Eigen::Vector3f>& points_;
  const std::vector<std::uint32_t>& original_;
  Eigen::Vector3d center_;
  double radius_sq_;
  double prune_sq_;
  std::vector<std::size_t>* out_;
  Eigen::Matrix<double, 2, 3> axes_ = Eigen::Matrix<double, 2, 3>::Zero();
  Eigen::Vector2d half_ = Eigen::Vector2d::Zero();
  std::vector<std::size_t>* over_ = nullptr;
};

}  // namespace

struct KdTree::Impl {
  std::vector<Eigen::Vector3f> points;  // valid points, compact
  std::vector<std::uint32_t> original;  // their indices in the source vector
  PointsAdaptor adaptor;
  std::unique_ptr<Tree> tree;
};

KdTree::KdTree(const std::vector<Eigen::Vector3f>& points) : impl_(std::make_unique<Impl>()) {
  RequireValue(points.size() < std::numeric_limits<std::uint32_t>::max(), "cloud.size",
               points.size(), "a k-d tree indexes fewer than 2^32 - 1 points");
  impl_->points.reserve(points.size());
  impl_->original.reserve(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!IsValidPoint(points[i])) continue;
    impl_->points.push_back(points[i]);
    impl_->original.push_back(static_cast<std::uint32_t>(i));
  }
  impl_->adaptor.points = &impl_->points;
  impl_->tree =
      std::make_unique<Tree>(3, impl_->adaptor, nanoflann::KDTreeSingleIndexAdaptorParams(16));
}

KdTree::~KdTree() = default;
KdTree::KdTree(KdTree&&) noexcept = default;
KdTree& KdTree::operator=(KdTree&&) noexcept = default;

void KdTree::Radius(const Eigen::Vector3d& center, double radius_m,
                    std::vector<std::size_t>* out) const {
  if (impl_->points.empty()) return;
  ExactRadiusSet result(impl_->points, impl_->original, center, radius_m * radius_m, out);
  const double query[3] = {center.x(), center.y(), center.z()};
  impl_->tree->findNeighbors(result, query, nanoflann::SearchParams(32, 0.0f, false));
}

void KdTree::RadiusOverBox(const Eigen::Vector3d& center, double radius_m,
                           const Eigen::Matrix<double, 2, 3>& axes, const Eigen::Vector2d& half_m,
                           std::vector<std::size_t>* out,
                           std::vector<std::size_t>* over_box) const {
  if (impl_->points.empty()) return;
  ExactRadiusSet result(impl_->points, impl_->original, center, radius_m * radius_m, out);
  result.AlsoOverBox(axes, half_m, over_box);
  const double query[3] = {center.x(), center.y(), center.z()};
  impl_->tree->findNeighbors(result, query, nanoflann::SearchParams(32, 0.0f, false));
}

std::pair<std::size_t, double> KdTree::Nearest(const Eigen::Vector3d& center) const {
  std::uint32_t index = 0;
  double distance_sq = 0.0;
  const double query[3] = {center.x(), center.y(), center.z()};
  nanoflann::KNNResultSet<double, std::uint32_t> result(1);
  result.init(&index, &distance_sq);
  impl_->tree->findNeighbors(result, query, nanoflann::SearchParams());
  return {impl_->original[index], SquaredDistance(impl_->points[index], center)};
}

std::size_t KdTree::size() const { return impl_->points.size(); }

}  // namespace foothold::internal
