// A robot foot: what the contact analysis needs to know about its shape.
//
// Every foot has a sole frame S. Its origin is the sole's reference point (the centre of a flat
// sole, the lowest point of a ball), its z axis points up, away from the ground, and its x axis
// points forward. In contact with a patch, S is the patch frame L turned by the yaw phi about
// z and moved to (ox, oy, delta): R_LS = Rz(phi), t_LS = (ox, oy, delta). The footprint is the
// foot's vertical shadow in S's xy plane; the sole's lower surface is z = SoleHeight(x, y) over
// it.
//
// To add a foot type: write its Foot subclass with a parser for its text form (a header and a
// source file, like rectangular_foot.h), and add one line for it to the table in
// src/contact/foot_factory.cpp. Nothing else changes: the analysis, JSON and CLI only use Foot.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "foothold/contact/contact_set.h"
#include "foothold/contact/support_polygon.h"
#include "foothold/contact/yaw_intervals.h"
#include "foothold/patch/boundary.h"
#include "foothold/patch/patch.h"

namespace foothold {

class Foot {
 public:
  virtual ~Foot() = default;

  /// The type's name in the text form: "rect", "sphere".
  virtual std::string_view Kind() const = 0;
  /// The text form ParseFoot reads back, e.g. "rect:0.2x0.1" (sizes in m).
  virtual std::string Description() const = 0;
  virtual std::unique_ptr<Foot> Clone() const = 0;

  /// Whether the footprint at `yaw_rad` and sole-centre `offset_L` (m, patch xy plane) lies
  /// inside `boundary`.
  virtual bool Contained(const Boundary& boundary, double yaw_rad,
                         const Eigen::Vector2d& offset_L) const = 0;
  /// Every yaw in [0, 2 pi] (rad) at which the footprint at `offset_L` is inside `boundary`:
  /// sorted, disjoint closed intervals; empty when none fits.
  virtual std::vector<YawInterval> YawIntervals(const Boundary& boundary,
                                                const Eigen::Vector2d& offset_L) const = 0;

  /// Lowers the foot at `yaw_rad` and `offset_L` onto `patch` until it touches; see
  /// contact_set.h. A point is in contact when its foot-to-surface gap is <= `tolerance_m`.
  /// Containment is not checked (the caller does), but the footprint must lie where the
  /// surface exists.
  /// @throws std::invalid_argument if yaw or offset is not finite, tolerance_m is not a finite
  ///     value > 0, or (sphere and cylinder patches) the footprint leaves the surface's domain.
  virtual ContactSet Localize(const Patch& patch, double yaw_rad, const Eigen::Vector2d& offset_L,
                              double tolerance_m) const = 0;

  /// Whether `p_S` (sole frame xy, m) lies in the closed footprint.
  virtual bool InFootprint(const Eigen::Vector2d& p_S) const = 0;
  /// Height (m) in S of the sole's lower surface above `p_S`, which must be in the footprint:
  /// 0 for a flat sole, R - sqrt(R^2 - |p|^2) for a ball.
  virtual double SoleHeight(const Eigen::Vector2d& p_S) const = 0;
  /// The radius (m) of the smallest disk about S's origin that holds the footprint: a rectangle's
  /// half-diagonal, a ball's radius. A patch must reach this far around the sole's centre to
  /// contain the foot at every yaw.
  virtual double FootprintRadius() const = 0;
  /// The footprint's outline in S (m), counter-clockwise; a disk is sampled by `samples` points.
  virtual std::vector<Eigen::Vector2d> FootprintOutline(int samples = 64) const = 0;

  /// Whether a contact with this support polygon is stable for this foot type. A flat sole
  /// needs at least 3 non-collinear contact points (paper Sec. III-B); a ball needs one.
  virtual bool IsStable(const SupportPolygon& support) const = 0;
};

}  // namespace foothold
