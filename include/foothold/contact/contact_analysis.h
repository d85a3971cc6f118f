// The contact analysis of one foot on one patch (paper Sec. IV): containment, the valid yaws,
// the contact at one yaw (lift, points, type), its pose in the world, its stability and,
// given the cloud, its positive residual.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "foothold/contact/contact_set.h"
#include "foothold/contact/foot.h"
#include "foothold/contact/positive_residual.h"
#include "foothold/contact/support_polygon.h"
#include "foothold/contact/yaw_intervals.h"
#include "foothold/geometry/pose.h"
#include "foothold/patch/patch.h"

namespace foothold {

/// The default contact tolerance (m): a point is in contact when its gap to the foot is at
/// most this.
inline constexpr double kDefaultContactTolerance_m = 1e-9;
/// A requested yaw this close (rad) to a valid interval counts as inside it.
inline constexpr double kYawTolerance_rad = 1e-9;

struct ContactQuery {
  /// The yaw to place the foot at (rad, about the patch's z from its x axis; wrapped into
  /// [0, 2 pi)). When absent, the valid yaw nearest the heading is used.
  std::optional<double> yaw_rad;
  /// The preferred heading of the foot's x axis, a world direction; it is projected into the
  /// patch's xy plane. Absent: the patch's x axis (yaw 0). If it is (nearly) parallel to the
  /// patch normal, the patch's x axis is used as well.
  std::optional<Eigen::Vector3d> heading_W;
  /// Where the sole centre (ball's lowest point) goes in the patch's xy plane (m); the paper's
  /// case is (0, 0).
  Eigen::Vector2d offset_L = Eigen::Vector2d::Zero();
  /// Cloud points in the world (m) for the positive residual; absent: not computed. A view:
  /// the points must outlive the AnalyzeContact call.
  std::optional<std::span<const Eigen::Vector3f>> cloud_W;
  /// Gap (m) up to which a point counts as in contact; > 0.
  double contact_tolerance_m = kDefaultContactTolerance_m;
  /// Risk threshold for the positive residual (m), >= 0.
  double residual_threshold_m = kDefaultPositiveResidualThreshold_m;
};

/// One placed foot.
struct Contact {
  double yaw_rad = 0.0;                                ///< in [0, 2 pi)
  Eigen::Vector2d offset_L = Eigen::Vector2d::Zero();  ///< m
  ContactSet set;                                      ///< lift, type and points in L
  std::vector<Eigen::Vector3d> points_W;               ///< set.AllPoints() in the world (m)
  /// The sole frame in the world: R_WS = R_WL Rz(yaw), t_WS = t_WL + R_WL (ox, oy, delta).
  Pose X_WS;
  /// Hull of the contact points in the sole frame S.
  SupportPolygon support;
  /// The foot type's stability rule on `support` (Foot::IsStable).
  bool stable = false;
  /// Present when the query had a cloud.
  std::optional<PositiveResidual> residual;
};

/// Why AnalyzeContact gave no contact.
enum class ContactRejection {
  kNone,              ///< There is a contact.
  kNotContained,      ///< The footprint fits inside the boundary at no yaw, at the query's offset.
  kYawOutside,        ///< The requested yaw is outside the valid yaw intervals.
  kNotRepresentable,  ///< Not representable in double precision (see AnalyzeContact).
};

/// "none", "not_contained", "yaw_outside" or "not_representable".
std::string_view ToString(ContactRejection rejection);

struct ContactAnalysis {
  /// Whether the footprint fits inside the patch boundary at some yaw, at the query's offset.
  bool contained = false;
  /// The valid yaws (rad) at the query's offset.
  std::vector<YawInterval> yaw_intervals;
  /// The contact at the requested yaw, or at the valid yaw nearest the heading.
  std::optional<Contact> contact;
  /// Why there is no contact; kNone when there is one.
  ContactRejection rejection = ContactRejection::kNone;
  /// The rejection in words, with the values involved, such as "yaw 1.57 is outside the valid
  /// yaw intervals" (the "reason" of ContactToJson and of the CLI); empty when there is a
  /// contact.
  std::string reason;
};

/// The sole frame in the world for a contact at `yaw_rad`, `offset_L` and lift `delta_m` on
/// `patch`: R_WS = R_WL Rz(yaw), t_WS = t_WL + R_WL (ox, oy, delta).
Pose ContactPose(const Patch& patch, double yaw_rad, const Eigen::Vector2d& offset_L,
                 double delta_m);

/// The yaw (rad, [0, 2 pi)) of `heading_W` projected into the patch's xy plane; 0 when the
/// projection is shorter than 1e-9 |heading_W|.
/// @throws std::invalid_argument unless heading_W is finite and nonzero.
double HeadingYaw(const Patch& patch, const Eigen::Vector3d& heading_W);

/// The yaw in `intervals` nearest `yaw_rad` on the circle (`yaw_rad` itself when inside).
/// @throws std::invalid_argument if `intervals` is empty.
double NearestValidYaw(const std::vector<YawInterval>& intervals, double yaw_rad);

/// Runs the analysis. When the lift, a contact point or the foot's pose is not finite in double
/// precision, or rounding put the footprint where the sphere or cylinder does not exist (sizes,
/// curvatures or offsets far outside the physical range, e.g. a 1e-300 m ball, a 1e7 m
/// paraboloid or a sole 1e92 times wider than long), there is no contact
/// (ContactRejection::kNotRepresentable): the output never holds a NaN or an infinity.
/// @throws std::invalid_argument naming the field for a non-finite yaw, offset or heading, a
///     zero heading, or a tolerance or threshold out of range.
ContactAnalysis AnalyzeContact(const Patch& patch, const Foot& foot, const ContactQuery& query);

}  // namespace foothold
