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
#include "foothold/fitting/surface_cells.h"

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

// Farthest-point sampling over `points`: the first drawn with std::mt19937_64(random_seed)
// (its first output modulo the count), each next the point farthest from all taken so far (ties:
// the lowest index), until `count` are taken, every point coincides with one, or the farthest
// squared distance falls below stop_sq. Returns indices into `points` in selection order. The
// nearest-seed distances are updated two lanes at a time (common/lanes.h; the pipeline's seed
// stage, 300 seeds over 5000 candidates: 3.0 -> 1.7 ms); the farthest point is then the first
// one at the largest distance, as a strict running maximum would pick it.
std::vector<std::size_t> FarthestPoints(const std::vector<Eigen::Vector3d>& points,
                                        std::size_t count, std::uint64_t random_seed,
                                        double stop_sq,
                                        const std::vector<Eigen::Vector3d>& taken_before = {}) {
  std::vector<std::size_t> taken;
  const std::size_t n = points.size();
  if (count == 0 || n == 0) return taken;
  std::mt19937_64 rng(random_seed);
  std::size_t next = static_cast<std::size_t>(rng() % n);
  std::vector<double> x(n);
  std::vector<double> y(n);
  std::vector<double> z(n);
  for (std::size_t k = 0; k < n; ++k) {
    x[k] = points[k].x();
    y[k] = points[k].y();
    z[k] = points[k].z();
  }
  std::vector<double> nearest_sq(n, std::numeric_limits<double>::infinity());
  // Points taken before (another set's seeds): the first pick is the point farthest from them.
  if (!taken_before.empty()) {
    for (std::size_t k = 0; k < n; ++k) {
      for (const Eigen::Vector3d& s : taken_before) {
        nearest_sq[k] = std::min(nearest_sq[k], (points[k] - s).squaredNorm());
      }
    }
    const auto farthest = std::max_element(nearest_sq.begin(), nearest_sq.end());
    if (!(*farthest > 0.0) || *farthest < stop_sq) return taken;
    next = static_cast<std::size_t>(farthest - nearest_sq.begin());
  }
  taken.reserve(std::min(count, n));
  while (true) {
    taken.push_back(next);
    if (taken.size() == count) break;
    const Eigen::Vector3d& c = points[next];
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
    if (!(best > 0.0) || best < stop_sq) break;
    next = static_cast<std::size_t>(std::find(nearest_sq.begin(), nearest_sq.end(), best) -
                                    nearest_sq.begin());
  }
  return taken;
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

std::vector<Eigen::Vector3d> SeedPoints(const PointCloud& cloud,
                                        std::span<const std::size_t> indices) {
  std::vector<Eigen::Vector3d> out;
  out.reserve(indices.size());
  for (std::size_t k = 0; k < indices.size(); ++k) {
    RequireValue(indices[k] < cloud.points.size(), "indices[" + std::to_string(k) + "]", indices[k],
                 "must be < the number of cloud points");
    out.push_back(cloud.points[indices[k]].cast<double>());
  }
  return out;
}

std::vector<Eigen::Vector3d> SnappedSeedPoints(const PointCloud& cloud,
                                               std::span<const Eigen::Vector3d> points) {
  std::vector<std::size_t> indices;
  for (const SnappedPoint& s : SnapToCloud(cloud, points)) indices.push_back(s.index);
  return SeedPoints(cloud, indices);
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
  std::vector<Eigen::Vector3d> points(valid.size());
  for (std::size_t k = 0; k < valid.size(); ++k) points[k] = cloud.points[valid[k]].cast<double>();
  for (const std::size_t k : FarthestPoints(points, count, random_seed, 0.0)) {
    seeds.push_back(valid[k]);
  }
  return seeds;
}

void GroundSeedOptions::Validate() const {
  const std::string p = "GroundSeedOptions.";
  RequireValue(std::isfinite(cell_size_m) && cell_size_m > 0.0, p + "cell_size_m", cell_size_m,
               "must be finite and > 0 (m)");
  RequireValue(up_W.allFinite() && up_W.norm() > 0.0, p + "up_W", up_W.transpose(),
               "must be a finite nonzero vector");
  RequireValue(max_slope_deg > 0.0 && max_slope_deg <= 90.0, p + "max_slope_deg", max_slope_deg,
               "must be in (0, 90] (degrees)");
  RequireValue(min_points >= 1, p + "min_points", min_points, "must be >= 1");
  RequireValue(min_width >= 0.0 && min_width < 1.0, p + "min_width", min_width,
               "must be in [0, 1)");
  RequireValue(viewpoint_W.allFinite(), p + "viewpoint_W", viewpoint_W.transpose(),
               "must be finite (m)");
  RequireValue(max_points >= 1, p + "max_points", max_points, "must be >= 1");
  RequireValue(std::isfinite(dense_spacing_m) && dense_spacing_m > 0.0, p + "dense_spacing_m",
               dense_spacing_m, "must be finite and > 0 (m)");
}

std::vector<Eigen::Vector3d> GroundSeeds(const PointCloud& cloud,
                                         const GroundSeedOptions& options) {
  options.Validate();
  const Eigen::Vector3d up_W = options.up_W.normalized();
  const double cos_slope = std::cos(options.max_slope_deg * M_PI / 180.0);
  // The centroids of the ground cells of side `size`, each holding `min_points`.
  const auto ground = [&](double size, std::size_t min_points) {
    SurfaceCellOptions cell_options;
    cell_options.cell_size_m = size;
    cell_options.max_points = options.max_points;
    cell_options.min_count = 3;
    cell_options.viewpoint_W = options.viewpoint_W;
    const SurfaceCells cells = ComputeSurfaceCells(cloud, cell_options);
    std::vector<Eigen::Vector3d> centroids_W;
    for (const SurfaceCell& c : cells.cells) {
      if (c.count * cells.stride < min_points) continue;
      if (c.spread_m.y() < options.min_width * size) continue;
      if (c.normal_W.dot(up_W) < cos_slope) continue;
      centroids_W.push_back(c.centroid_W);
    }
    return centroids_W;
  };
  const std::vector<Eigen::Vector3d> coarse_W = ground(options.cell_size_m, options.min_points);
  std::vector<Eigen::Vector3d> seeds_W;
  const bool dense = options.count == 0;
  const double stop_sq = dense ? options.dense_spacing_m * options.dense_spacing_m : 0.0;
  for (const std::size_t k : FarthestPoints(coarse_W, dense ? coarse_W.size() : options.count,
                                            options.random_seed, stop_sq)) {
    seeds_W.push_back(coarse_W[k]);
  }
  if (dense || seeds_W.size() >= options.count) return seeds_W;
  // More seeds than ground cells (a small surface, such as a table top): the rest among the
  // ground cells of half the side (a quarter of the points), farthest from those taken.
  const std::vector<Eigen::Vector3d> fine_W =
      ground(options.cell_size_m / 2.0, std::max<std::size_t>(1, options.min_points / 4));
  for (const std::size_t k :
       FarthestPoints(fine_W, options.count - seeds_W.size(), options.random_seed, 0.0, seeds_W)) {
    seeds_W.push_back(fine_W[k]);
  }
  return seeds_W;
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

std::vector<Eigen::Vector3d> SalientCellSeeds(const PointCloud& cloud,
                                              const SalientSeedOptions& options,
                                              const Eigen::Vector3d& viewpoint_W) {
  Validate(options);
  RequireValue(viewpoint_W.allFinite(), "viewpoint_W", viewpoint_W.transpose(),
               "must be finite (m)");
  SurfaceCellOptions cell_options;
  cell_options.cell_size_m = options.normal_radius_m / 2.0;
  cell_options.min_count = 3;
  cell_options.viewpoint_W = viewpoint_W;
  const SurfaceCellPair cells = ComputeSurfaceCellPair(cloud, cell_options);
  const SurfaceCells& small = cells.fine;
  const SurfaceCells& large = cells.coarse;
  const Eigen::Vector3d up_W = -options.gravity.normalized();
  // Each large cell offers its salient small cell nearest its centroid: one candidate per large
  // cell, so the farthest-point sampling costs what the ground seeds' does.
  constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  std::vector<std::size_t> best(large.cells.size(), kNone);
  for (std::size_t i = 0; i < small.cells.size(); ++i) {
    const SurfaceCell& c = small.cells[i];
    if (cells.parent[i] == kNone || c.count * small.stride < options.min_neighbors) continue;
    const SurfaceCell& p = large.cells[cells.parent[i]];
    if (std::abs(p.normal_W.dot(c.normal_W)) < options.min_normal_agreement) continue;
    if (p.normal_W.dot(up_W) < options.min_gravity_alignment) continue;
    std::size_t& b = best[cells.parent[i]];
    if (b == kNone || (c.centroid_W - p.centroid_W).squaredNorm() <
                          (small.cells[b].centroid_W - p.centroid_W).squaredNorm()) {
      b = i;
    }
  }
  std::vector<Eigen::Vector3d> salient_W;
  for (const std::size_t b : best) {
    if (b != kNone) salient_W.push_back(small.cells[b].centroid_W);
  }
  std::vector<Eigen::Vector3d> seeds_W;
  const double stop_sq = options.min_separation_m * options.min_separation_m;
  for (const std::size_t k :
       FarthestPoints(salient_W, options.max_seeds, options.random_seed, stop_sq)) {
    seeds_W.push_back(salient_W[k]);
  }
  return seeds_W;
}

}  // namespace foothold
