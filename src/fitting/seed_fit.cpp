#include "foothold/fitting/seed_fit.h"

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "common/parallel_for.h"
#include "foothold/common/error.h"

namespace foothold {
namespace {

void ValidateSeedFitOptions(const SeedFitOptions& options) {
  RequireValue(std::isfinite(options.radius_m) && options.radius_m > 0.0, "radius_m",
               options.radius_m, "must be finite and > 0");
  RequireValue(options.threads >= 0, "threads", options.threads, "must be >= 0");
  options.fit.Validate();
}

// The neighborhood's points in double (the fit's input).
void GatherPoints(const PointCloud& cloud, const std::vector<std::size_t>& indices,
                  std::vector<Eigen::Vector3d>* points_W) {
  points_W->clear();
  points_W->reserve(indices.size());
  for (const std::size_t i : indices) points_W->push_back(cloud.points[i].cast<double>());
}

}  // namespace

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
    // Per-call buffers: a thread_local cache would save two allocations per seed but keep
    // memory alive in every thread that ever called this.
    std::vector<std::size_t> indices;
    std::vector<Eigen::Vector3d> points_W;
    index.Radius(seeds_W[s], options.radius_m, &indices);
    GatherPoints(cloud, indices, &points_W);
    SeedFit& out = fits[s];
    out.seed_W = seeds_W[s];
    out.num_points = indices.size();
    out.fit = FitPatch(points_W, options.fit);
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
