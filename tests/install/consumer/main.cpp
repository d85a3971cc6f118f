// A program outside foothold built against the installed package (CMake and pkg-config): it
// fits a patch to points on a tilted disk and places a flat sole on it. Exits 0 when the patch
// is an accepted plane of the right size and the sole rests on its whole footprint, 1 otherwise.
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "foothold/common/version.h"
#include "foothold/contact/contact_analysis.h"
#include "foothold/contact/foot_factory.h"
#include "foothold/fitting/patch_fit.h"
#include "foothold/geometry/so3.h"

int main() {
  // A disk of radius 0.15 m tilted 0.3 rad about x, 1 m from the sensor at the origin, with a
  // deterministic +-0.5 mm ripple along its normal.
  const Eigen::Matrix3d R = foothold::Exp(Eigen::Vector3d(0.3, 0.0, 0.0));
  const Eigen::Vector3d centre(0.2, -0.1, -1.0);
  std::vector<Eigen::Vector3d> points_W;
  for (double x = -0.15; x <= 0.15; x += 0.005) {
    for (double y = -0.15; y <= 0.15; y += 0.005) {
      if (x * x + y * y > 0.15 * 0.15) continue;
      const double ripple = 5e-4 * std::sin(97.0 * x + 61.0 * y);
      points_W.push_back(centre + R * Eigen::Vector3d(x, y, ripple));
    }
  }
  const foothold::PatchFit fit = foothold::FitPatch(points_W);
  if (!fit.accepted() || fit.patch->surface() != foothold::SurfaceType::kPlane) {
    std::printf("fit: not an accepted plane (%s)\n", fit.message.c_str());
    return 1;
  }
  const double radius_m = fit.patch->boundary().parameters()[0];
  const auto foot = foothold::ParseFoot("rect:0.20x0.10");
  const foothold::ContactAnalysis analysis =
      foothold::AnalyzeContact(*fit.patch, *foot, foothold::ContactQuery{});
  if (!analysis.contact || analysis.contact->set.type != foothold::ContactType::kSurface ||
      !analysis.contact->stable) {
    std::printf("contact: no stable surface contact (%s)\n", analysis.reason.c_str());
    return 1;
  }
  std::printf(
      "foothold %s: %zu points, plane of radius %.4f m, rms %.2e m; %s contact, lift %.2e m\n",
      std::string(foothold::Version()).c_str(), points_W.size(), radius_m, fit.rms_distance_m,
      std::string(foothold::ToString(analysis.contact->set.type)).c_str(),
      analysis.contact->set.delta_m);
  return radius_m > 0.13 && radius_m < 0.16 ? 0 : 1;
}
