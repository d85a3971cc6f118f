#include "foothold/fitting/seeds.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <string>

#include "common/lanes.h"
#include "fitting/kd_tree.h"
#include "fitting/radius_predicate.h"
#include "foothold/common/error.h"
#include "foothold/fitting/normals.h"

namespace foothold {
namespace {

std::vector<std::size_t> ValidIndices(const PointCloud& cloud) {
  std::vector<std::size_t> valid;
  valid.reserve(cloud.points.size());
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    if (internal::IsValidPoint(cloud.points[i])) valid.push_back(i);
  }
  return valid;
}

void Validate(const SalientSeedOptions& o) {
  RequireValue(std::isfinite(o.normal_radius_m) && o.normal_radius_m > 0.0,
               "SalientSeedOptions.normal_radius_m", o.normal_radius_m,
               "must be finite and > 0 (m)");
  RequireValue(std::isfinite(o.min_normal_agreement), "SalientSeedOptions.min_normal_agreement",
               o.min_normal_agreement, "must be finite");
  RequireValue(std::isfinite(o.min_gravity_alignment), "SalientSeedOptions.min_gravity_alignment",
               o.min_gravity_alignment, "must be finite");
  RequireValue(o.gravity.allFinite() && o.gravity.norm() > 0.0, "SalientSeedOptions.gravity",
               "[" + internal::ToText(o.gravity.x()) + ", " + internal::ToText(o.gravity.y()) +
                   ", " + internal::ToText(o.gravity.z()) + "]",
               "must be finite and nonzero");
  RequireValue(o.min_neighbors >= 3, "SalientSeedOptions.min_neighbors", o.min_neighbors,
               "must be >= 3");
  RequireValue(std::isfinite(o.min_separation_m) && o.min_separation_m >= 0.0,
               "SalientSeedOptions.min_separation_m", o.min_separation_m,
               "must be finite and >= 0 (m)");
}

Saliency Evaluate(const PointCloud& cloud, const NeighborhoodIndex& neighborhoods,
                  std::size_t index, const SalientSeedOptions& options,
                  std::vector<std::size_t>* scratch) {
  Saliency s;
  const Eigen::Vector3d center = cloud.points[index].cast<double>();
  const Eigen::Vector3d& viewpoint = cloud.sensor_origin;
  neighborhoods.Radius(center, 0.5 * options.normal_radius_m, scratch);
  s.neighbors = scratch->size();
  if (scratch->size() < options.min_neighbors) return s;
  const NormalEstimate half = EstimateNormal(cloud, *scratch, viewpoint);
  neighborhoods.Radius(center, options.normal_radius_m, scratch);
  const NormalEstimate full = EstimateNormal(cloud, *scratch, viewpoint);
  s.normal = full.normal;
  s.half_normal = half.normal;
  s.normal_agreement = std::abs(full.normal.dot(half.normal));
  s.gravity_alignment = full.normal.dot(-options.gravity.normalized());
  s.salient = half.well_defined && full.well_defined &&
              s.normal_agreement >= options.min_normal_agreement &&
              s.gravity_alignment >= options.min_gravity_alignment;
  return s;
}

}  // namespace

double NeighborhoodRadiusForFoot(double foot_length_m, double foot_width_m) {
  RequireValue(std::isfinite(foot_length_m) && foot_length_m > 0.0, "foot_length_m", foot_length_m,
               "must be finite and > 0 (m)");
  RequireValue(std::isfinite(foot_width_m) && foot_width_m > 0.0, "foot_width_m", foot_width_m,
               "must be finite and > 0 (m)");
  return NeighborhoodRadiusForFootprint(0.5 * std::hypot(foot_length_m, foot_width_m));
}

double NeighborhoodRadiusForFootprint(double footprint_radius_m) {
  RequireValue(std::isfinite(footprint_radius_m) && footprint_radius_m > 0.0, "footprint_radius_m",
               footprint_radius_m, "must be finite and > 0 (m)");
  return 1.1 * footprint_radius_m;
}

std::vector<SnappedPoint> SnapToCloud(const PointCloud& cloud,
                                      std::span<const Eigen::Vector3d> points) {
  std::vector<SnappedPoint> out;
  if (points.empty()) return out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) {
      ThrowInvalid("points[" + std::to_string(i) + "]", "non-finite", "must be finite (m)");
    }
  }
  const internal::KdTree tree(cloud.points);
  RequireValue(tree.size() > 0, "cloud", "no valid point", "snapping needs a valid cloud point");
  out.reserve(points.size());
  for (const Eigen::Vector3d& p : points) {
    const auto [index, distance_sq] = tree.Nearest(p);
    out.push_back({index, std::sqrt(distance_sq)});
  }
  return out;
}

std::vector<std::size_t> SpreadSeeds(const PointCloud& cloud, std::size_t count,
                                     std::uint64_t random_seed) {
  std::vector<std::size_t> seeds;
  const std::vector<std::size_t> valid = ValidIndices(cloud);
  if (count == 0 || valid.empty()) return seeds;
  std::mt19937_64 rng(random_seed);
  std::size_t next = valid[static_cast<std::size_t>(rng() % valid.size())];
  // The valid points by coordinate, in double (internal::SquaredDistance's arithmetic), for the
  // two-lane update of the nearest-seed distances (common/lanes.h; the pipeline's seed stage,
  // 300 seeds over 5000 candidates: 3.0 -> 1.7 ms); the farthest point is then the first one at
  // the largest distance, as a strict running maximum would pick it.
  const std::size_t n = valid.size();
  std::vector<double> x(n);
  std::vector<double> y(n);
  std::vector<double> z(n);
  for (std::size_t k = 0; k < n; ++k) {
    const Eigen::Vector3f& p = cloud.points[valid[k]];
    x[k] = p.x();
    y[k] = p.y();
    z[k] = p.z();
  }
  std::vector<double> nearest_sq(n, std::numeric_limits<double>::infinity());
  seeds.reserve(std::min(count, n));
  while (true) {
    seeds.push_back(next);
    if (seeds.size() == count) break;
    const Eigen::Vector3d c = cloud.points[next].cast<double>();
    internal::Lanes best_lanes = internal::Lanes{} - 1.0;
    std::size_t k = 0;
    for (; k + internal::kLanes <= n; k += internal::kLanes) {
      const internal::Lanes dx = internal::LoadLanes(&x[k]) - c.x();
      const internal::Lanes dy = internal::LoadLanes(&y[k]) - c.y();
      const internal::Lanes dz = internal::LoadLanes(&z[k]) - c.z();
      const internal::Lanes nearest =
          internal::Min(dx * dx + dy * dy + dz * dz, internal::LoadLanes(&nearest_sq[k]));
      internal::StoreLanes(nearest, &nearest_sq[k]);
      best_lanes = internal::Max(nearest, best_lanes);
    }
    double best = -1.0;
    for (int lane = 0; lane < internal::kLanes; ++lane) best = std::max(best, best_lanes[lane]);
    for (; k < n; ++k) {
      const double dx = x[k] - c.x();
      const double dy = y[k] - c.y();
      const double dz = z[k] - c.z();
      nearest_sq[k] = std::min(dx * dx + dy * dy + dz * dz, nearest_sq[k]);
      best = std::max(best, nearest_sq[k]);
    }
    if (!(best > 0.0)) break;  // every valid point coincides with a seed
    next = valid[static_cast<std::size_t>(std::find(nearest_sq.begin(), nearest_sq.end(), best) -
                                          nearest_sq.begin())];
  }
  return seeds;
}

Saliency EvaluateSaliency(const PointCloud& cloud, const NeighborhoodIndex& neighborhoods,
                          std::size_t index, const SalientSeedOptions& options) {
  Validate(options);
  RequireValue(neighborhoods.cloud_size() == cloud.points.size(), "neighborhoods.cloud_size",
               neighborhoods.cloud_size(),
               "must equal the cloud size " + std::to_string(cloud.points.size()));
  RequireValue(index < cloud.points.size(), "index", index,
               "must be < the cloud size " + std::to_string(cloud.points.size()));
  RequireValue(internal::IsValidPoint(cloud.points[index]), "index", index,
               "must name a valid (finite) point");
  std::vector<std::size_t> scratch;
  return Evaluate(cloud, neighborhoods, index, options, &scratch);
}

std::vector<std::size_t> SalientSeeds(const PointCloud& cloud,
                                      const NeighborhoodIndex& neighborhoods,
                                      const SalientSeedOptions& options) {
  Validate(options);
  RequireValue(neighborhoods.cloud_size() == cloud.points.size(), "neighborhoods.cloud_size",
               neighborhoods.cloud_size(),
               "must equal the cloud size " + std::to_string(cloud.points.size()));
  std::vector<std::size_t> candidates = ValidIndices(cloud);
  std::mt19937_64 rng(options.random_seed);
  std::vector<std::size_t> seeds;
  std::vector<std::size_t> scratch;
  const double separation_sq = options.min_separation_m * options.min_separation_m;
  const std::size_t tests = std::min(options.max_candidates, candidates.size());
  for (std::size_t t = 0; t < tests && seeds.size() < options.max_seeds; ++t) {
    // Partial Fisher-Yates: candidates[t] becomes a uniform pick among the untested ones.
    const std::size_t pick = t + static_cast<std::size_t>(rng() % (candidates.size() - t));
    std::swap(candidates[t], candidates[pick]);
    const std::size_t i = candidates[t];
    const Eigen::Vector3d p = cloud.points[i].cast<double>();
    if (separation_sq > 0.0 && std::any_of(seeds.begin(), seeds.end(), [&](std::size_t s) {
          return internal::SquaredDistance(cloud.points[s], p) < separation_sq;
        })) {
      continue;
    }
    if (Evaluate(cloud, neighborhoods, i, options, &scratch).salient) seeds.push_back(i);
  }
  return seeds;
}

}  // namespace foothold
