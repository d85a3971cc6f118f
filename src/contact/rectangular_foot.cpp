#include "foothold/contact/rectangular_foot.h"

#include <array>
#include <cmath>
#include <string>

#include "contact/internal/footprint_checks.h"
#include "contact/internal/polygon_sole_contact.h"
#include "contact/internal/size_text.h"
#include "foothold/common/error.h"

namespace foothold {

RectangularFoot::RectangularFoot(double length_m, double width_m)
    : length_m_(length_m), width_m_(width_m) {
  // Half a size must not underflow to 0 (a 5e-324 m sole: found by fuzz/contact_fuzzer.cpp).
  RequireValue(std::isfinite(length_m) && length_m / 2 > 0.0, "foot length", length_m,
               "must be a finite length > 0 (m) whose half is > 0");
  RequireValue(std::isfinite(width_m) && width_m / 2 > 0.0, "foot width", width_m,
               "must be a finite length > 0 (m) whose half is > 0");
}

RectangularFoot RectangularFoot::Parse(std::string_view parameters, std::string_view text) {
  constexpr std::string_view kRule =
      "must be rect:LxW with the sole's length L and width W finite lengths > 0 (m), "
      "e.g. rect:0.20x0.10";
  const std::size_t x = parameters.find('x');
  if (x == std::string_view::npos) internal::ThrowFootText(text, kRule);
  const double length = internal::ParseSize(parameters.substr(0, x), text, kRule);
  const double width = internal::ParseSize(parameters.substr(x + 1), text, kRule);
  return RectangularFoot(length, width);
}

std::vector<Eigen::Vector2d> RectangularFoot::Corners_S() const {
  const double hx = 0.5 * length_m_;
  const double hy = 0.5 * width_m_;
  return {{hx, hy}, {-hx, hy}, {-hx, -hy}, {hx, -hy}};
}

std::string RectangularFoot::Description() const {
  return "rect:" + internal::ToText(length_m_) + "x" + internal::ToText(width_m_);
}

std::unique_ptr<Foot> RectangularFoot::Clone() const {
  return std::make_unique<RectangularFoot>(*this);
}

bool RectangularFoot::Contained(const Boundary& boundary, double yaw_rad,
                                const Eigen::Vector2d& offset_L) const {
  return RectangleContained(boundary, 0.5 * length_m_, 0.5 * width_m_, yaw_rad, offset_L);
}

std::vector<YawInterval> RectangularFoot::YawIntervals(const Boundary& boundary,
                                                       const Eigen::Vector2d& offset_L) const {
  return RectangleYawIntervals(boundary, 0.5 * length_m_, 0.5 * width_m_, offset_L);
}

ContactSet RectangularFoot::Localize(const Patch& patch, double yaw_rad,
                                     const Eigen::Vector2d& offset_L, double tolerance_m) const {
  internal::RequireLocalizeArguments(yaw_rad, offset_L, tolerance_m);
  const double c = std::cos(yaw_rad);
  const double s = std::sin(yaw_rad);
  const double hx = 0.5 * length_m_;
  const double hy = 0.5 * width_m_;
  std::array<Eigen::Vector2d, 4> corners_L;
  const double sx[4] = {hx, -hx, -hx, hx};  // counter-clockwise, as Corners_S
  const double sy[4] = {hy, hy, -hy, -hy};
  for (std::size_t i = 0; i < 4; ++i) {
    corners_L[i] = offset_L + Eigen::Vector2d(c * sx[i] - s * sy[i], s * sx[i] + c * sy[i]);
  }
  internal::RequirePolygonInDomain(patch, corners_L);
  return internal::PolygonSoleContact(patch, corners_L, tolerance_m);
}

double RectangularFoot::FootprintRadius() const { return 0.5 * std::hypot(length_m_, width_m_); }

std::vector<Eigen::Vector2d> RectangularFoot::FootprintOutline(int /*samples*/) const {
  return Corners_S();
}

bool RectangularFoot::IsStable(const SupportPolygon& support) const {
  return support.non_collinear;
}

}  // namespace foothold
