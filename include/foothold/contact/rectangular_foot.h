// A flat rectangular sole (paper Sec. III-A): a planar patch with a rectangular boundary.
#pragma once

#include <cmath>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "foothold/contact/foot.h"

namespace foothold {

/// A flat rectangular sole: x along the length, sole at S's z = 0, footprint
/// [-L/2, L/2] x [-W/2, W/2].
class RectangularFoot final : public Foot {
 public:
  /// @throws std::invalid_argument unless both sizes are finite and > 0 (m).
  RectangularFoot(double length_m, double width_m);
  /// From the parameter text after "rect:", "LxW" (m), e.g. "0.20x0.10".
  /// @throws std::invalid_argument naming `text` and the rule when it is not two finite
  ///     lengths > 0 separated by 'x'.
  static RectangularFoot Parse(std::string_view parameters, std::string_view text);

  double length_m() const { return length_m_; }
  double width_m() const { return width_m_; }
  /// The footprint's corners in S, counter-clockwise from (+L/2, +W/2).
  std::vector<Eigen::Vector2d> Corners_S() const;

  std::string_view Kind() const override { return "rect"; }
  std::string Description() const override;
  std::unique_ptr<Foot> Clone() const override;
  bool Contained(const Boundary& boundary, double yaw_rad,
                 const Eigen::Vector2d& offset_L) const override;
  std::vector<YawInterval> YawIntervals(const Boundary& boundary,
                                        const Eigen::Vector2d& offset_L) const override;
  ContactSet Localize(const Patch& patch, double yaw_rad, const Eigen::Vector2d& offset_L,
                      double tolerance_m) const override;
  // Inline: the positive residual calls them per cloud point (positive_residual.cpp).
  bool InFootprint(const Eigen::Vector2d& p_S) const override {
    return std::abs(p_S.x()) <= 0.5 * length_m_ && std::abs(p_S.y()) <= 0.5 * width_m_;
  }
  double SoleHeight(const Eigen::Vector2d& /*p_S*/) const override { return 0.0; }
  double FootprintRadius() const override;
  std::vector<Eigen::Vector2d> FootprintOutline(int samples = 64) const override;
  bool IsStable(const SupportPolygon& support) const override;

 private:
  double length_m_;
  double width_m_;
};

}  // namespace foothold
