#include "foothold/fitting/seed_fit.h"

#include <cmath>
#include <string>
#include <vector>

#include "common/enum_text.h"
#include "common/parallel_for.h"
#include "fitting/every_kth.h"
#include "foothold/common/error.h"

namespace foothold {

std::string_view ToString(NeighborhoodSample sample) {
  switch (sample) {
    case NeighborhoodSample::kIndexOrder:
      return "index_order";
    case NeighborhoodSample::kImageLattice:
      return "image_lattice";
  }
  return "unknown";
}

NeighborhoodSample NeighborhoodSampleFromString(std::string_view name, std::string_view field) {
  return internal::EnumFromText<NeighborhoodSample>(
      name, static_cast<std::size_t>(NeighborhoodSample::kImageLattice) + 1, field);
}

void ValidateSeedFitOptions(const SeedFitOptions& options) {
  RequireValue(std::isfinite(options.radius_m) && options.radius_m > 0.0, "radius_m",
               options.radius_m, "must be finite and > 0");
  RequireValue(options.neighborhood_max_points >= 0, "neighborhood_max_points",
               options.neighborhood_max_points, "must be >= 0");
  RequireValue(options.threads >= 0, "threads", options.threads, "must be >= 0");
  options.fit.Validate();
}

SeedFit FitAtSeed(const PointCloud& cloud, const NeighborhoodIndex& index,
                  const Eigen::Vector3d& seed_W, const SeedFitOptions& options) {
  // Per-call buffers: a thread_local cache would save two allocations per seed but keep
  // memory alive in every thread that ever called this.
  std::vector<std::size_t> indices;
  std::size_t n = 0;
  if (options.neighborhood_max_points > 0 &&
      options.neighborhood_sample == NeighborhoodSample::kImageLattice) {
    n = index.RadiusSample(seed_W, options.radius_m,
                           static_cast<std::size_t>(options.neighborhood_max_points), &indices);
  } else {
    index.Radius(seed_W, options.radius_m, &indices);
    n = indices.size();
  }
  // kIndexOrder: every floor(i n / m)-th (RadiusSample subsamples its own hits the same way).
  internal::KeepEveryKth(&indices, static_cast<std::size_t>(options.neighborhood_max_points));
  std::vector<Eigen::Vector3d> points_W;
  points_W.reserve(indices.size());
  for (const std::size_t i : indices) points_W.push_back(cloud.points[i].cast<double>());
  SeedFit out;
  out.seed_W = seed_W;
  out.num_points = n;
  // The coverage test knows the ball (CoverageOptions rules 7 and 8): its empty cells beyond
  // the ball's reach, and the parts of cells beyond it, are the neighborhood's shape, not holes.
  FitOptions fit = options.fit;
  fit.coverage.ball_center_W = seed_W;
  fit.coverage.ball_radius_m = options.radius_m;
  out.fit = FitPatch(points_W, fit);
  return out;
}

std::vector<SeedFit> FitAtSeeds(const PointCloud& cloud, const NeighborhoodIndex& index,
                                std::span<const Eigen::Vector3d> seeds_W,
                                const SeedFitOptions& options) {
  ValidateSeedFitOptions(options);
  RequireValue(index.cloud_size() == cloud.size(), "index.cloud_size", index.cloud_size(),
               "must equal the cloud's size " + std::to_string(cloud.size()));
  for (std::size_t s = 0; s < seeds_W.size(); ++s) {
    RequireValue(seeds_W[s].allFinite(), "seeds_W[" + std::to_string(s) + "]",
                 seeds_W[s].transpose(), "must be finite");
  }
  std::vector<SeedFit> fits(seeds_W.size());
  internal::ParallelFor(seeds_W.size(), options.threads, [&](std::size_t s) {
    fits[s] = FitAtSeed(cloud, index, seeds_W[s], options);
  });
  return fits;
}

SeedFit FitWholeCloud(const PointCloud& cloud, const FitOptions& options) {
  options.Validate();
  std::vector<Eigen::Vector3d> points_W;
  points_W.reserve(cloud.size());
  Eigen::Vector3d sum_W = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3f& p : cloud.points) {
    if (!IsValidPoint(p)) continue;
    points_W.push_back(p.cast<double>());
    sum_W += points_W.back();
  }
  SeedFit out;
  out.num_points = points_W.size();
  if (!points_W.empty()) out.seed_W = sum_W / static_cast<double>(points_W.size());
  out.fit = FitPatch(points_W, options);
  return out;
}

}  // namespace foothold
