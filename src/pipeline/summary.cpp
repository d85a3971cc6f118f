#include "foothold/pipeline/summary.h"

#include <cmath>
#include <cstdio>

namespace foothold {
namespace {

std::string Format(const char* format, double a, double b = 0.0, double c = 0.0) {
  char text[512];
  std::snprintf(text, sizeof(text), format, a, b, c);
  return text;
}

}  // namespace

SeedSummary SummarizeSeeds(const PipelineResult& result) {
  SeedSummary s;
  s.seeds = result.seeds.size();
  for (const SeedResult& seed : result.seeds) {
    ++s.outcomes[static_cast<std::size_t>(seed.outcome)];
    if (seed.outcome == SeedOutcome::kFoothold && !seed.map_index.has_value()) ++s.outranked;
    if (seed.outcome == SeedOutcome::kNoPatch || seed.outcome == SeedOutcome::kRejected) {
      ++s.rejections[static_cast<std::size_t>(seed.fit.fit.rejection)];
    }
  }
  return s;
}

std::vector<std::string> SeedHints(const SeedSummary& s, const PipelineResult& result,
                                   const PipelineOptions& options) {
  std::vector<std::string> hints;
  const std::size_t footholds = s.count(SeedOutcome::kFoothold);
  if (s.seeds == 0 || 3 * footholds >= s.seeds) return hints;
  const double lost = static_cast<double>(s.seeds - footholds);
  const auto dominant = [lost](std::size_t n) { return 3.0 * static_cast<double>(n) >= lost; };
  const std::size_t sparse = s.count(PatchRejection::kTooFewPoints) +
                             s.count(PatchRejection::kSurfaceFit) +
                             s.count(PatchRejection::kBoundaryFit);
  if (dominant(s.count(SeedOutcome::kTooSteep))) {
    const Eigen::Vector3d& up = result.up.up_W;
    hints.push_back(
        Format("%.0f%% of the seeds gave patches steeper than max_slope_deg = %.0f deg from up: ",
               100.0 * s.count(SeedOutcome::kTooSteep) / s.seeds, options.max_slope_deg) +
        Format("check that up (%.3f, %.3f, %.3f) is right for this cloud (--up X,Y,Z)", up.x(),
               up.y(), up.z()));
  }
  if (dominant(sparse)) {
    hints.push_back(
        Format("%.0f%% of the seeds had too few points (or degenerate ones) for a patch within the "
               "radius %.3f m: the cloud is sparse there; a larger --radius or denser data helps",
               100.0 * sparse / s.seeds, result.radius_m));
  }
  if (dominant(s.count(PatchRejection::kResidual))) {
    hints.push_back(Format(
        "%.0f%% of the seeds gave patches whose residual is above fit.max_residual_m = %.1f mm: "
        "the data is noisier than that (far range?) or the ground is rough at this radius",
        100.0 * s.count(PatchRejection::kResidual) / s.seeds, 1e3 * options.fit.max_residual_m));
  }
  if (dominant(s.count(PatchRejection::kCoverage))) {
    hints.push_back(Format(
        "%.0f%% of the seeds gave patches with holes (coverage below fit.min_coverage = %.2f): "
        "occlusions, missing returns or sparse rings under the patch",
        100.0 * s.count(PatchRejection::kCoverage) / s.seeds, options.fit.min_coverage));
  }
  if (dominant(s.count(PatchRejection::kCurvatureExtent) +
               s.count(PatchRejection::kCurvatureBounds))) {
    hints.push_back(
        Format("%.0f%% of the seeds gave patches too strongly curved to stand on at this radius",
               100.0 *
                   (s.count(PatchRejection::kCurvatureExtent) +
                    s.count(PatchRejection::kCurvatureBounds)) /
                   s.seeds));
  }
  if (dominant(s.count(SeedOutcome::kNoContact))) {
    hints.push_back(Format(
        "%.0f%% of the seeds gave patches the foot does not fit on: a smaller foot, or a larger "
        "--radius",
        100.0 * s.count(SeedOutcome::kNoContact) / s.seeds));
  }
  return hints;
}

}  // namespace foothold
