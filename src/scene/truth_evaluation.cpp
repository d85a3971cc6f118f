#include "foothold/scene/truth_evaluation.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <unordered_map>
#include <vector>

#include "foothold/common/error.h"
#include "geometry/hull_contains_origin.h"

namespace foothold {
namespace {

// The top surface of the terrain under (x, y): the first hit of a vertical ray from high above.
// A terrain of finite solids may have nothing there.
std::optional<RayHit> TopSurface(const Terrain& terrain, double x, double y) {
  constexpr double kAbove_m = 1e3;
  Ray down;
  down.origin_W = Eigen::Vector3d(x, y, kAbove_m);
  down.direction_W = -Eigen::Vector3d::UnitZ();
  const std::optional<TerrainHit> hit = terrain.Intersect(down);
  if (!hit.has_value()) return std::nullopt;
  return hit->hit;
}

FootholdTruth Judge(const Terrain& terrain, const SoleClaim& claim,
                    const TruthEvaluationOptions& options) {
  const Eigen::Vector2d& half = claim.half_extents_m;
  // At most 200 intervals a side: a large sole is sampled more coarsely, not endlessly.
  const auto intervals = [&](double length) {
    return static_cast<int>(std::clamp(std::ceil(length / options.sample_spacing_m), 1.0, 200.0));
  };
  const int nx = intervals(2.0 * half.x());
  const int ny = intervals(2.0 * half.y());
  FootholdTruth truth;
  truth.max_penetration_m = -std::numeric_limits<double>::infinity();
  std::vector<Eigen::Vector2d> supported_S;
  Eigen::Vector3d normal_sum_W = Eigen::Vector3d::Zero();
  int samples = 0;
  for (int i = 0; i <= nx; ++i) {
    for (int j = 0; j <= ny; ++j) {
      const Eigen::Vector2d q_S(-half.x() + 2.0 * half.x() * i / nx,
                                -half.y() + 2.0 * half.y() * j / ny);
      const Eigen::Vector3d p_W = claim.X_WS.ToWorld(Eigen::Vector3d(q_S.x(), q_S.y(), 0.0));
      ++samples;
      const std::optional<RayHit> top = TopSurface(terrain, p_W.x(), p_W.y());
      if (!top.has_value()) continue;  // nothing under this sample: no support, no penetration
      const double gap_m = p_W.z() - top->point_W.z();
      truth.max_penetration_m = std::max(truth.max_penetration_m, -gap_m);
      if (std::abs(gap_m) <= options.support_tolerance_m) {
        supported_S.push_back(q_S);
        normal_sum_W += top->normal_W;
      }
    }
  }
  truth.support_share = static_cast<double>(supported_S.size()) / samples;
  truth.centre_supported = internal::HullContainsOrigin(supported_S);
  if (!supported_S.empty() && normal_sum_W.norm() > 0.0) {
    truth.true_slope_rad = std::acos(std::clamp(normal_sum_W.normalized().z(), -1.0, 1.0));
  }
  if (truth.max_penetration_m > options.max_penetration_m) {
    truth.verdict = FootholdVerdict::kPenetrates;
  } else if (!truth.centre_supported) {
    truth.verdict = FootholdVerdict::kUnsupported;
  } else if (!(truth.true_slope_rad <= options.max_slope_deg * M_PI / 180.0)) {
    truth.verdict = FootholdVerdict::kTooSteep;
  } else {
    truth.verdict = FootholdVerdict::kSafe;
  }
  return truth;
}

// A sole rectangle for distance queries: its frame, half extents and a bounding radius.
struct Rectangle {
  Eigen::Matrix3d R_SW;
  Eigen::Vector3d t_W;
  Eigen::Vector2d half;
  double reach2;  // (circumradius + coverage distance)^2
};

}  // namespace

void TruthEvaluationOptions::Validate() const {
  const std::string p = "TruthEvaluationOptions.";
  RequireValue(max_penetration_m >= 0.0, p + "max_penetration_m", max_penetration_m,
               "must be >= 0");
  RequireValue(support_tolerance_m > 0.0, p + "support_tolerance_m", support_tolerance_m,
               "must be > 0");
  RequireValue(max_slope_deg > 0.0 && max_slope_deg <= 90.0, p + "max_slope_deg", max_slope_deg,
               "must be in (0, 90]");
  RequireValue(coverage_distance_m >= 0.0, p + "coverage_distance_m", coverage_distance_m,
               "must be >= 0");
  RequireValue(sample_spacing_m > 0.0, p + "sample_spacing_m", sample_spacing_m, "must be > 0");
}

std::string_view ToString(FootholdVerdict verdict) {
  switch (verdict) {
    case FootholdVerdict::kSafe:
      return "safe";
    case FootholdVerdict::kPenetrates:
      return "penetrates";
    case FootholdVerdict::kUnsupported:
      return "unsupported";
    case FootholdVerdict::kTooSteep:
      return "too_steep";
  }
  return "unknown";
}

GroundCoverage CoverGround(const DepthCamera& camera, const SimulatedScan& scan,
                           const std::vector<SoleClaim>& soles,
                           const TruthEvaluationOptions& options) {
  options.Validate();
  const std::size_t pixels =
      static_cast<std::size_t>(camera.intrinsics.width) * camera.intrinsics.height;
  RequireValue(scan.status.size() == pixels && scan.true_point_W.size() == pixels &&
                   scan.normal_W.size() == pixels,
               "scan.status.size", scan.status.size(),
               "must equal the camera's width x height (" + std::to_string(pixels) + ")");
  std::vector<Rectangle> safe;
  for (std::size_t c = 0; c < soles.size(); ++c) {
    const SoleClaim& sole = soles[c];
    RequireValue(sole.half_extents_m.x() > 0.0 && sole.half_extents_m.y() > 0.0,
                 "claims[" + std::to_string(c) + "].half_extents_m.minCoeff",
                 sole.half_extents_m.minCoeff(), "must be > 0 (m)");
    const double reach = sole.half_extents_m.norm() + options.coverage_distance_m;
    safe.push_back({sole.X_WS.R().transpose(), sole.X_WS.t(), sole.half_extents_m, reach * reach});
  }
  // The soles bucketed over world (x, y) in squares of the largest reach: each sole goes into
  // every square its reach disc meets, so a pixel's own square lists every sole within reach of it
  // (a 3-D distance bounds the horizontal one).
  double cell_m = 0.0;
  for (const Rectangle& r : safe) cell_m = std::max(cell_m, std::sqrt(r.reach2));
  const auto square = [&](double v) { return static_cast<std::int64_t>(std::floor(v / cell_m)); };
  const auto key = [](std::int64_t ix, std::int64_t iy) {
    return ix * (std::int64_t{1} << 32) + iy;
  };
  std::unordered_map<std::int64_t, std::vector<std::size_t>> buckets;
  for (std::size_t k = 0; k < safe.size(); ++k) {
    const double reach = std::sqrt(safe[k].reach2);
    const Eigen::Vector3d& t = safe[k].t_W;
    for (std::int64_t ix = square(t.x() - reach); ix <= square(t.x() + reach); ++ix) {
      for (std::int64_t iy = square(t.y() - reach); iy <= square(t.y() + reach); ++iy) {
        buckets[key(ix, iy)].push_back(k);
      }
    }
  }
  GroundCoverage out;
  out.pixels.assign(pixels, 0);
  const double cos_max_slope = std::cos(options.max_slope_deg * M_PI / 180.0);
  const Eigen::Vector3d c_W = camera.X_WC.t();
  const Eigen::Vector3d axis_W = camera.X_WC.R().col(2);
  const double pixel_solid_angle = 1.0 / (camera.intrinsics.fx * camera.intrinsics.fy);
  const double d2_max = options.coverage_distance_m * options.coverage_distance_m;
  for (std::size_t i = 0; i < pixels; ++i) {
    if (scan.status[i] != ReturnStatus::kValid) continue;
    const Eigen::Vector3d n_W = scan.normal_W[i].cast<double>();
    if (n_W.z() < cos_max_slope) continue;
    const Eigen::Vector3d p_W = scan.true_point_W[i].cast<double>();
    const Eigen::Vector3d ray_W = p_W - c_W;
    const double range = ray_W.norm();
    const double cos_axis = ray_W.dot(axis_W) / range;
    const double depth = range * cos_axis;
    const double cos_incidence = std::max(std::abs(ray_W.dot(n_W)) / range, 1e-3);
    const double area = depth * depth * cos_axis * pixel_solid_angle / cos_incidence;
    out.seen_m2 += area;
    ++out.seen_pixels;
    out.pixels[i] = 1;
    if (safe.empty()) continue;
    const auto bucket = buckets.find(key(square(p_W.x()), square(p_W.y())));
    if (bucket == buckets.end()) continue;
    for (const std::size_t k : bucket->second) {
      const Rectangle& r = safe[k];
      const Eigen::Vector3d d_W = p_W - r.t_W;
      if (d_W.squaredNorm() > r.reach2) continue;
      const Eigen::Vector3d q_S = r.R_SW * d_W;
      const double dx = std::max(std::abs(q_S.x()) - r.half.x(), 0.0);
      const double dy = std::max(std::abs(q_S.y()) - r.half.y(), 0.0);
      if (dx * dx + dy * dy + q_S.z() * q_S.z() <= d2_max) {
        out.covered_m2 += area;
        ++out.covered_pixels;
        out.pixels[i] = 2;
        break;
      }
    }
  }
  return out;
}

std::vector<FootholdTruth> JudgeFootholds(const Terrain& terrain,
                                          const std::vector<SoleClaim>& claims,
                                          const TruthEvaluationOptions& options) {
  options.Validate();
  std::vector<FootholdTruth> out;
  out.reserve(claims.size());
  for (std::size_t c = 0; c < claims.size(); ++c) {
    const SoleClaim& claim = claims[c];
    RequireValue(claim.half_extents_m.x() > 0.0 && claim.half_extents_m.y() > 0.0,
                 "claims[" + std::to_string(c) + "].half_extents_m.minCoeff",
                 claim.half_extents_m.minCoeff(), "must be > 0 (m)");
    out.push_back(Judge(terrain, claim, options));
  }
  return out;
}

std::vector<SoleClaim> SafeStableClaims(const std::vector<SoleClaim>& claims,
                                        const std::vector<FootholdTruth>& truths) {
  RequireValue(truths.size() == claims.size(), "truths.size()", truths.size(),
               "must equal claims.size() = " + std::to_string(claims.size()));
  std::vector<SoleClaim> out;
  for (std::size_t c = 0; c < claims.size(); ++c) {
    if (claims[c].stable && truths[c].verdict == FootholdVerdict::kSafe) out.push_back(claims[c]);
  }
  return out;
}

TruthEvaluation EvaluateFootholds(const Terrain& terrain, const DepthCamera& camera,
                                  const SimulatedScan& scan, const std::vector<SoleClaim>& claims,
                                  const TruthEvaluationOptions& options) {
  TruthEvaluation out;
  out.footholds = JudgeFootholds(terrain, claims, options);
  for (std::size_t c = 0; c < claims.size(); ++c) {
    if (!claims[c].stable) continue;
    ++out.stable;
    out.stable_safe += out.footholds[c].verdict == FootholdVerdict::kSafe;
  }
  if (out.stable > 0) out.precision = static_cast<double>(out.stable_safe) / out.stable;
  const GroundCoverage ground =
      CoverGround(camera, scan, SafeStableClaims(claims, out.footholds), options);
  out.seen_ground_m2 = ground.seen_m2;
  out.covered_ground_m2 = ground.covered_m2;
  out.seen_ground_pixels = ground.seen_pixels;
  out.covered_ground_pixels = ground.covered_pixels;
  if (out.seen_ground_m2 > 0.0) out.coverage = out.covered_ground_m2 / out.seen_ground_m2;
  return out;
}

}  // namespace foothold
