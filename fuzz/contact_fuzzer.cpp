// libFuzzer target: contact analysis (contact/contact_analysis.h) on arbitrary patch parameters,
// feet and queries. Patches come through the Patch constructor and feet through ParseFoot or the
// foot constructors, which may reject them with std::invalid_argument; a query with a documented
// bad value must throw std::invalid_argument, any other must not throw. Every output must be
// finite: the yaw intervals (sorted, disjoint, in [0, 2 pi]), the lift, the contact points, the
// pose, the support polygon and the positive residual. The yaw-interval and containment
// functions of contact/yaw_intervals.h are called directly as well.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "foothold/contact/contact_analysis.h"
#include "foothold/contact/foot.h"
#include "foothold/contact/foot_factory.h"
#include "foothold/contact/rectangular_foot.h"
#include "foothold/contact/spherical_foot.h"
#include "foothold/contact/yaw_intervals.h"
#include "foothold/patch/boundary.h"
#include "foothold/patch/patch.h"
#include "fuzz_input.h"

namespace {

using foothold::fuzz::Check;
using foothold::fuzz::FuzzInput;

constexpr double kTwoPi = 2 * std::numbers::pi;

std::optional<foothold::Patch> MakePatch(FuzzInput& in) {
  const auto surface = static_cast<foothold::SurfaceType>(in.Choice(7));
  const auto boundary_type = static_cast<foothold::BoundaryType>(in.Choice(4));
  const double k[2] = {in.Double(), in.Double()};
  const double d[5] = {in.Double(), in.Double(), in.Double(), in.Double(), in.Double()};
  const Eigen::Vector3d r(in.Double(), in.Double(), in.Double());
  const Eigen::Vector3d t(in.Double(), in.Double(), in.Double());
  const bool one_k =
      surface == foothold::SurfaceType::kSphere || surface == foothold::SurfaceType::kCylinder;
  const std::size_t d_count[] = {1, 2, 2, 5};
  try {
    const foothold::Boundary boundary = foothold::Boundary::FromParameters(
        boundary_type, std::span<const double>(d, d_count[static_cast<int>(boundary_type)]));
    return foothold::Patch::FromCurvatureList(surface, std::span<const double>(k, one_k ? 1 : 2),
                                              boundary, foothold::Pose(r, t));
  } catch (const std::invalid_argument&) {
    return std::nullopt;
  }
}

std::unique_ptr<foothold::Foot> MakeFoot(FuzzInput& in) {
  try {
    switch (in.Choice(3)) {
      case 0: {
        std::string text;
        const int n = in.Byte() % 40;
        for (int i = 0; i < n; ++i) text.push_back(static_cast<char>(in.Byte()));
        return foothold::ParseFoot(text);
      }
      case 1: {
        const double length = in.Double(), width = in.Double();
        return std::make_unique<foothold::RectangularFoot>(length, width);
      }
      default:
        return std::make_unique<foothold::SphericalFoot>(in.Double());
    }
  } catch (const std::invalid_argument&) {
    return nullptr;
  }
}

void CheckIntervals(const std::vector<foothold::YawInterval>& intervals) {
  double previous = -1.0;
  for (const foothold::YawInterval& i : intervals) {
    Check(std::isfinite(i.lo) && std::isfinite(i.hi));
    Check(0.0 <= i.lo && i.lo <= i.hi && i.hi <= kTwoPi);
    Check(i.lo > previous);  // sorted and disjoint
    previous = i.hi;
  }
}

// The range in which every output must be finite and the foot, when it fits, must get a contact:
// lengths (boundary, foot, offset) 1 mm .. 100 m, curvatures 0 or 1e-6 .. 1e3 1/m with a slope
// |k| r of at most 1e3 at the rim, positions within 1e9 m, tolerances 1e-12 .. 1 m. Outside it
// (1e-300 m balls, 1e300 m soles, a 1 mm radius of curvature over 20 km) only the absence of
// crashes, undefined behaviour and undocumented exceptions is checked, and AnalyzeContact may
// answer "not representable" (docs/bad-inputs.md).
bool Length(double v) { return v >= 1e-3 && v <= 1e2; }

bool InRange(const foothold::Patch& patch, const foothold::Foot& foot,
             const foothold::ContactQuery& q) {
  const double k = patch.k().cwiseAbs().maxCoeff();
  const double k_min = patch.k().cwiseAbs().minCoeff();
  bool ok = k <= 1e3 && (k == 0 || k >= 1e-6) && (k_min == 0 || k_min >= 1e-6) &&
            k * patch.boundary().CircumscribedRadius() <= 1e3 &&
            patch.pose().t().cwiseAbs().maxCoeff() <= 1e9;
  const auto d = patch.boundary().parameters();
  for (std::size_t i = 0; i < d.size(); ++i) {
    ok = ok &&
         ((patch.boundary().type() == foothold::BoundaryType::kQuad && i == 4) || Length(d[i]));
  }
  if (const auto* rect = dynamic_cast<const foothold::RectangularFoot*>(&foot)) {
    ok = ok && Length(rect->length_m()) && Length(rect->width_m());
  } else if (const auto* ball = dynamic_cast<const foothold::SphericalFoot*>(&foot)) {
    ok = ok && Length(ball->radius_m());
  }
  return ok && q.offset_L.cwiseAbs().maxCoeff() <= 1e2 && q.contact_tolerance_m >= 1e-12 &&
         q.contact_tolerance_m <= 1.0;
}

void CheckAnalysis(const foothold::ContactAnalysis& a, bool in_range) {
  Check(!a.contained || !a.yaw_intervals.empty());
  if (!a.contact) Check(!a.reason.empty());
  if (!in_range) return;
  CheckIntervals(a.yaw_intervals);
  if (!a.contact) {
    Check(a.reason.find("not representable") == std::string::npos);
    return;
  }
  const foothold::Contact& c = *a.contact;
  Check(std::isfinite(c.yaw_rad) && c.yaw_rad >= 0.0 && c.yaw_rad < kTwoPi);
  Check(c.offset_L.allFinite());
  Check(std::isfinite(c.set.delta_m));
  for (const Eigen::Vector3d& p : c.set.AllPoints()) Check(p.allFinite());
  for (const foothold::ContactLine& line : c.set.lines_L) {
    for (const Eigen::Vector3d& p : line.points_L) Check(p.allFinite());
  }
  for (const Eigen::Vector3d& p : c.points_W) Check(p.allFinite());
  Check(c.X_WS.r().allFinite() && c.X_WS.t().allFinite());
  for (const Eigen::Vector2d& v : c.support.vertices_S) Check(v.allFinite());
  Check(std::isfinite(c.support.area_m2) && std::isfinite(c.support.width_m) &&
        std::isfinite(c.support.margin_m));
  if (c.residual) {
    Check(std::isfinite(c.residual->rms_m) && c.residual->rms_m >= 0.0);
    Check(c.residual->points_above <= c.residual->points_in_footprint);
    Check(c.residual->points_in_footprint == 0 || std::isfinite(c.residual->max_height_m));
  }
}

// RectangleYawIntervals, RectangleContained, DiskContained and YawInIntervals on raw values:
// they throw std::invalid_argument exactly for the documented bad values.
void FuzzYawFunctions(FuzzInput& in, const foothold::Boundary& boundary) {
  const double hx = in.Double(), hy = in.Double(), yaw = in.Double();
  const Eigen::Vector2d offset(in.Double(), in.Double());
  const bool sizes_ok = std::isfinite(hx) && std::isfinite(hy) && hx > 0 && hy > 0;
  const bool offset_ok = offset.allFinite();
  bool threw = false;
  try {
    const std::vector<foothold::YawInterval> intervals =
        foothold::RectangleYawIntervals(boundary, hx, hy, offset);
    if (Length(hx) && Length(hy) && offset.cwiseAbs().maxCoeff() <= 1e2) CheckIntervals(intervals);
    if (std::isfinite(yaw)) foothold::YawInIntervals(intervals, yaw, foothold::kYawTolerance_rad);
  } catch (const std::invalid_argument&) {
    threw = true;
  }
  Check(threw == !(sizes_ok && offset_ok));
  threw = false;
  try {
    foothold::RectangleContained(boundary, hx, hy, yaw, offset);
  } catch (const std::invalid_argument&) {
    threw = true;
  }
  Check(threw == !(sizes_ok && offset_ok && std::isfinite(yaw)));
  threw = false;
  try {
    foothold::DiskContained(boundary, hx, offset);
  } catch (const std::invalid_argument&) {
    threw = true;
  }
  Check(threw == !(std::isfinite(hx) && hx > 0 && offset_ok));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzInput in(data, size);
  const std::optional<foothold::Patch> patch = MakePatch(in);
  if (!patch) return 0;
  const std::unique_ptr<foothold::Foot> foot = MakeFoot(in);
  if (!foot) return 0;

  foothold::ContactQuery query;
  bool valid = true;
  if (in.Flag()) {
    query.yaw_rad = in.Double();
    valid = valid && std::isfinite(*query.yaw_rad);
  }
  if (in.Flag()) {
    query.heading_W = Eigen::Vector3d(in.Double(), in.Double(), in.Double());
    valid = valid && query.heading_W->allFinite() && !query.heading_W->isZero(0.0);
  }
  if (in.Flag()) {
    query.offset_L = Eigen::Vector2d(in.Double(), in.Double());
    valid = valid && query.offset_L.allFinite();
  }
  if (in.Flag()) {
    query.contact_tolerance_m = in.Double();
    valid = valid && std::isfinite(query.contact_tolerance_m) && query.contact_tolerance_m > 0;
  }
  if (in.Flag()) {
    query.residual_threshold_m = in.Double();
    valid = valid && std::isfinite(query.residual_threshold_m) && query.residual_threshold_m >= 0;
  }
  std::vector<Eigen::Vector3f> cloud_W;
  if (in.Flag()) {
    const int n = in.Byte() % 32;
    for (int i = 0; i < n; ++i) {
      const Eigen::Vector3d p_L(in.Physical(), in.Physical(), in.Physical());
      cloud_W.push_back(patch->pose().ToWorld(p_L).cast<float>());
    }
    query.cloud_W = std::span<const Eigen::Vector3f>(cloud_W);
  }

  if (std::getenv("FOOTHOLD_FUZZ_PRINT") != nullptr) {  // to read a crashing input
    std::cerr.precision(17);
    std::cerr << "patch " << foothold::ToString(patch->surface()) << " k " << patch->k().transpose()
              << " d";
    for (const double d : patch->boundary().parameters()) std::cerr << " " << d;
    std::cerr << " r " << patch->pose().r().transpose() << " t " << patch->pose().t().transpose()
              << "\nfoot " << foot->Description() << "\nyaw " << query.yaw_rad.value_or(NAN)
              << " heading " << query.heading_W.value_or(Eigen::Vector3d::Zero()).transpose()
              << " offset " << query.offset_L.transpose() << " tolerance "
              << query.contact_tolerance_m << " cloud " << cloud_W.size() << "\n";
  }
  if (valid) {
    CheckAnalysis(foothold::AnalyzeContact(*patch, *foot, query), InRange(*patch, *foot, query));
  } else {
    bool threw = false;
    try {
      foothold::AnalyzeContact(*patch, *foot, query);
    } catch (const std::invalid_argument&) {
      threw = true;
    }
    Check(threw);
  }
  const std::vector<foothold::YawInterval> at_apex =
      foot->YawIntervals(patch->boundary(), Eigen::Vector2d::Zero());
  foothold::ContactQuery plain;
  if (InRange(*patch, *foot, plain)) CheckIntervals(at_apex);
  FuzzYawFunctions(in, patch->boundary());
  return 0;
}
