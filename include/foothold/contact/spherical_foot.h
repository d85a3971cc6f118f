// A spherical foot (paper Appendix I), e.g. a quadruped's round foot.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "foothold/contact/foot.h"

namespace foothold {

/// A spherical foot (a ball) of radius R: S's origin at its lowest point, its centre at
/// (0, 0, R) in S; the footprint is the disk of radius R. Yaw does not change its contact.
class SphericalFoot final : public Foot {
 public:
  /// @throws std::invalid_argument unless the radius is finite and > 0 (m).
  explicit SphericalFoot(double radius_m);
  /// From the parameter text after "sphere:", "R" (m), e.g. "0.05".
  /// @throws std::invalid_argument naming `text` and the rule when it is not one finite
  ///     length > 0.
  static SphericalFoot Parse(std::string_view parameters, std::string_view text);

  double radius_m() const { return radius_m_; }

  std::string_view Kind() const override { return "sphere"; }
  std::string Description() const override;
  std::unique_ptr<Foot> Clone() const override;
  bool Contained(const Boundary& boundary, double yaw_rad,
                 const Eigen::Vector2d& offset_L) const override;
  std::vector<YawInterval> YawIntervals(const Boundary& boundary,
                                        const Eigen::Vector2d& offset_L) const override;
  ContactSet Localize(const Patch& patch, double yaw_rad, const Eigen::Vector2d& offset_L,
                      double tolerance_m) const override;
  bool InFootprint(const Eigen::Vector2d& p_S) const override;
  double SoleHeight(const Eigen::Vector2d& p_S) const override;
  double FootprintRadius() const override;
  std::vector<Eigen::Vector2d> FootprintOutline(int samples = 64) const override;
  bool IsStable(const SupportPolygon& support) const override;

 private:
  double radius_m_;
};

}  // namespace foothold
