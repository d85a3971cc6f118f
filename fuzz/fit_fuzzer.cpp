// libFuzzer target: fitting (fitting/patch_fit.h, which runs FitSurface) on arbitrary point sets:
// NaN, infinite, huge, coincident, collinear and tiny sets as well as noisy neighborhoods of a
// point. Degenerate input must be a status, never an exception (the options are valid); a fitted
// surface and a patch must have only finite fields, and an accepted patch finite test values.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "foothold/fitting/fit_options.h"
#include "foothold/fitting/patch_fit.h"
#include "foothold/patch/patch.h"
#include "fuzz_input.h"

namespace {

using foothold::fuzz::Check;
using foothold::fuzz::FuzzInput;

constexpr int kMaxPoints = 128;  // enough for every code path, and fast enough to fuzz

std::vector<Eigen::Vector3d> Points(FuzzInput& in) {
  const int mode = in.Choice(3);
  const int n = in.Byte() % (kMaxPoints + 1);
  std::vector<Eigen::Vector3d> points;
  if (mode == 0) {  // anything: NaN, inf, 1e300, denormals, ...
    for (int i = 0; i < n && !in.empty(); ++i) {
      const double x = in.Double(), y = in.Double(), z = in.Double();
      points.emplace_back(x, y, z);
    }
  } else if (mode == 1) {  // a grid of 0.1 mm over +-3.3 m
    for (int i = 0; i < n && !in.empty(); ++i) {
      const double x = in.Raw<std::int16_t>() * 1e-4, y = in.Raw<std::int16_t>() * 1e-4;
      const double z = in.Raw<std::int16_t>() * 1e-4;
      points.emplace_back(x, y, z);
    }
  } else {  // a neighborhood: a centre anywhere, offsets of 1e-5 .. 1e-1 m steps
    const Eigen::Vector3d centre(in.Physical(), in.Physical(), in.Physical());
    const double step = 1e-5 * (1 << (2 * in.Choice(7)));  // 1e-5 .. 4e-2 m
    for (int i = 0; i < n && !in.empty(); ++i) {
      const double x = static_cast<std::int8_t>(in.Byte()), y = static_cast<std::int8_t>(in.Byte());
      const double z = static_cast<std::int8_t>(in.Byte()) / 8.0;
      points.push_back(centre + step * Eigen::Vector3d(x, y, z));
    }
  }
  return points;
}

void CheckPatch(const foothold::Patch& patch) {
  Check(patch.k().allFinite());
  Check(patch.pose().r().allFinite() && patch.pose().t().allFinite());
  for (const double d : patch.boundary().parameters()) Check(std::isfinite(d) && d > 0);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzInput in(data, size);
  foothold::FitOptions options;
  options.surface = static_cast<foothold::SurfaceChoice>(in.Choice(5));
  options.robust_loss = static_cast<foothold::RobustLoss>(in.Choice(3));
  options.constrain_apex = in.Flag();
  options.plane_boundary = static_cast<foothold::BoundaryType>(in.Choice(4));
  options.viewpoint_W = Eigen::Vector3d(in.Physical(), in.Physical(), in.Physical());
  options.max_points = in.Flag() ? 0 : 1 + in.Choice(64);
  options.min_points = 1 + in.Choice(16);
  options.max_iterations = 1 + in.Choice(50);
  const std::vector<Eigen::Vector3d> points = Points(in);

  const foothold::PatchFit fit = foothold::FitPatch(points, options);
  const foothold::SurfaceFit& s = fit.surface;
  if (s.HasSurface()) {
    Check(s.k.allFinite());
    Check(s.X_WL.r().allFinite() && s.X_WL.t().allFinite() && s.X_WL.R().allFinite());
    Check(s.covariance.allFinite());
    Check(std::isfinite(s.final_cost) && std::isfinite(s.rms_distance_m));
    Check(s.num_points >= 0 && s.num_points <= static_cast<int>(points.size()));
  } else {
    Check(!fit.patch.has_value() && !fit.accepted());
  }
  if (fit.patch) CheckPatch(*fit.patch);
  if (fit.accepted()) {
    Check(fit.patch.has_value());
    Check(std::isfinite(fit.rms_distance_m) && fit.rms_distance_m >= 0);
    Check(std::isfinite(fit.coverage) && fit.coverage >= 0 && fit.coverage <= 1);
    Check(std::isfinite(fit.curvature_extent) && fit.curvature_extent >= 0);
  }
  return 0;
}
