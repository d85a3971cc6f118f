#include "foothold/contact/contact_analysis.h"

#include <cmath>
#include <string>

#include "foothold/common/error.h"

namespace foothold {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;

double WrapYaw(double yaw) {
  double w = std::fmod(yaw, kTwoPi);
  if (w < 0.0) w += kTwoPi;
  return w >= kTwoPi ? 0.0 : w;
}

// Distance between two yaws on the circle (rad).
double CircularDistance(double a, double b) {
  const double d = std::abs(WrapYaw(a) - WrapYaw(b));
  return std::min(d, kTwoPi - d);
}

bool InIntervals(const std::vector<YawInterval>& intervals, double yaw) {
  for (const YawInterval& in : intervals) {
    for (double y : {yaw, yaw + kTwoPi, yaw - kTwoPi}) {
      if (y >= in.lo - kYawTolerance_rad && y <= in.hi + kYawTolerance_rad) return true;
    }
  }
  return false;
}

std::string Text(const Eigen::Vector2d& v) {
  return "(" + internal::ToText(v.x()) + ", " + internal::ToText(v.y()) + ")";
}

// A heading must be finite and nonzero (any length: a subnormal one is still a direction).
void ValidateHeading(const Eigen::Vector3d& heading_W) {
  auto text = [&] {
    return "(" + internal::ToText(heading_W.x()) + ", " + internal::ToText(heading_W.y()) + ", " +
           internal::ToText(heading_W.z()) + ")";
  };
  if (!heading_W.allFinite()) ThrowInvalid("heading", text(), "must be finite");
  if (heading_W.isZero(0.0)) ThrowInvalid("heading", text(), "must be a nonzero direction");
}

// Every field is checked, also one the analysis would not use (a heading with a given yaw).
void ValidateQuery(const ContactQuery& q) {
  if (q.heading_W) ValidateHeading(*q.heading_W);
  if (q.yaw_rad) RequireValue(std::isfinite(*q.yaw_rad), "yaw", *q.yaw_rad, "must be finite (rad)");
  if (!q.offset_L.allFinite()) ThrowInvalid("offset", Text(q.offset_L), "must be finite (m)");
  RequireValue(std::isfinite(q.contact_tolerance_m) && q.contact_tolerance_m > 0.0,
               "contact tolerance", q.contact_tolerance_m, "must be finite and > 0 (m)");
  RequireValue(std::isfinite(q.residual_threshold_m) && q.residual_threshold_m >= 0.0,
               "positive residual threshold", q.residual_threshold_m,
               "must be finite and >= 0 (m)");
}

}  // namespace

std::string_view ToString(ContactRejection rejection) {
  switch (rejection) {
    case ContactRejection::kNone:
      return "none";
    case ContactRejection::kNotContained:
      return "not_contained";
    case ContactRejection::kYawOutside:
      return "yaw_outside";
    case ContactRejection::kNotRepresentable:
      return "not_representable";
  }
  return "unknown";
}

Pose ContactPose(const Patch& patch, double yaw_rad, const Eigen::Vector2d& offset_L,
                 double delta_m) {
  const Pose& X_WL = patch.pose();
  const double c = std::cos(yaw_rad);
  const double s = std::sin(yaw_rad);
  Eigen::Matrix3d Rz;
  Rz << c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0;
  return Pose::FromRotation(X_WL.R() * Rz,
                            X_WL.ToWorld(Eigen::Vector3d(offset_L.x(), offset_L.y(), delta_m)));
}

double HeadingYaw(const Patch& patch, const Eigen::Vector3d& heading_W) {
  ValidateHeading(heading_W);
  // Scaled by its largest component first, so that neither a tiny (subnormal) nor a huge heading
  // under- or overflows in the norms below.
  const Eigen::Vector3d h_W = heading_W / heading_W.cwiseAbs().maxCoeff();
  const Eigen::Vector3d h_L = patch.pose().DirectionToLocal(h_W);
  if (h_L.head<2>().norm() <= 1e-9 * h_W.norm()) return 0.0;
  return WrapYaw(std::atan2(h_L.y(), h_L.x()));
}

double NearestValidYaw(const std::vector<YawInterval>& intervals, double yaw_rad) {
  RequireValue(!intervals.empty(), "yaw intervals", "[]", "must not be empty");
  const double yaw = WrapYaw(yaw_rad);
  if (InIntervals(intervals, yaw)) return yaw;
  double best = intervals.front().lo;
  double best_distance = CircularDistance(best, yaw);
  for (const YawInterval& in : intervals) {
    for (double end : {in.lo, in.hi}) {
      const double d = CircularDistance(end, yaw);
      if (d < best_distance) {
        best_distance = d;
        best = end;
      }
    }
  }
  return WrapYaw(best);
}

ContactAnalysis AnalyzeContact(const Patch& patch, const Foot& foot, const ContactQuery& query) {
  ValidateQuery(query);
  const double heading_yaw = query.heading_W ? HeadingYaw(patch, *query.heading_W) : 0.0;
  ContactAnalysis out;
  out.yaw_intervals = foot.YawIntervals(patch.boundary(), query.offset_L);
  out.contained = !out.yaw_intervals.empty();
  if (!out.contained) {
    out.rejection = ContactRejection::kNotContained;
    out.reason = "foot " + foot.Description() + " does not fit inside the " +
                 std::string(ToString(patch.boundary().type())) + " boundary at offset " +
                 Text(query.offset_L) + " at any yaw";
    return out;
  }
  double yaw = 0.0;
  if (query.yaw_rad) {
    yaw = WrapYaw(*query.yaw_rad);
    if (!InIntervals(out.yaw_intervals, yaw)) {
      out.rejection = ContactRejection::kYawOutside;
      out.reason =
          "yaw " + internal::ToText(*query.yaw_rad) + " is outside the valid yaw intervals";
      return out;
    }
  } else {
    yaw = NearestValidYaw(out.yaw_intervals, heading_yaw);
  }

  Contact c;
  c.yaw_rad = yaw;
  c.offset_L = query.offset_L;
  // The yaw intervals hold the footprint inside the boundary, and the boundary of a sphere or a
  // cylinder lies where the surface exists (Patch checks it), so Localize's domain check fails
  // only through rounding, at sizes or proportions far outside the physical range (found by
  // fuzz/contact_fuzzer.cpp: a 1799 x 5.4e94 m sole on a half-cylinder 1.5e195 m long, whose
  // corners' polar angles round to pi/2, so that it seemed to fit at one yaw).
  try {
    c.set = foot.Localize(patch, yaw, query.offset_L, query.contact_tolerance_m);
  } catch (const std::invalid_argument& e) {
    out.rejection = ContactRejection::kNotRepresentable;
    out.reason = "the contact of foot " + foot.Description() + " at offset " +
                 Text(query.offset_L) + " is not representable in double precision (" + e.what() +
                 "): sizes, curvatures or offsets far outside the physical range";
    return out;
  }
  const std::vector<Eigen::Vector3d> points_L = c.set.AllPoints();
  c.points_W.reserve(points_L.size());
  std::vector<Eigen::Vector2d> points_S;
  points_S.reserve(points_L.size());
  const double cs = std::cos(yaw);
  const double sn = std::sin(yaw);
  bool finite = std::isfinite(c.set.delta_m) &&
                patch.pose()
                    .ToWorld(Eigen::Vector3d(query.offset_L.x(), query.offset_L.y(), c.set.delta_m))
                    .allFinite();
  for (const Eigen::Vector3d& p : points_L) {
    c.points_W.push_back(patch.pose().ToWorld(p));
    const Eigen::Vector2d d = p.head<2>() - query.offset_L;  // Rz(yaw)^T d
    points_S.emplace_back(cs * d.x() + sn * d.y(), -sn * d.x() + cs * d.y());
    finite =
        finite && p.allFinite() && c.points_W.back().allFinite() && points_S.back().allFinite();
  }
  if (!finite) {  // found by fuzz/contact_fuzzer.cpp
    out.rejection = ContactRejection::kNotRepresentable;
    out.reason = "the contact of foot " + foot.Description() + " at offset " +
                 Text(query.offset_L) +
                 " is not representable in double precision (lift, contact points or pose not "
                 "finite): sizes, curvatures or offsets far outside the physical range";
    return out;
  }
  c.X_WS = ContactPose(patch, yaw, query.offset_L, c.set.delta_m);
  c.support = ComputeSupportPolygon(points_S);
  c.stable = foot.IsStable(c.support);
  if (query.cloud_W) {
    c.residual = ComputePositiveResidual(foot, c.X_WS, *query.cloud_W, query.residual_threshold_m);
  }
  out.contact = std::move(c);
  return out;
}

}  // namespace foothold
