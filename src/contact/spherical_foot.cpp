#include "foothold/contact/spherical_foot.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "contact/internal/ball_contact.h"
#include "contact/internal/footprint_checks.h"
#include "contact/internal/size_text.h"
#include "foothold/common/error.h"

namespace foothold {

SphericalFoot::SphericalFoot(double radius_m) : radius_m_(radius_m) {
  RequireValue(std::isfinite(radius_m) && radius_m > 0.0, "foot radius", radius_m,
               "must be a finite length > 0 (m)");
}

SphericalFoot SphericalFoot::Parse(std::string_view parameters, std::string_view text) {
  constexpr std::string_view kRule =
      "must be sphere:R with the ball's radius R a finite length > 0 (m), e.g. sphere:0.05";
  return SphericalFoot(internal::ParseSize(parameters, text, kRule));
}

std::string SphericalFoot::Description() const { return "sphere:" + internal::ToText(radius_m_); }

std::unique_ptr<Foot> SphericalFoot::Clone() const {
  return std::make_unique<SphericalFoot>(*this);
}

bool SphericalFoot::Contained(const Boundary& boundary, double /*yaw_rad*/,
                              const Eigen::Vector2d& offset_L) const {
  return DiskContained(boundary, radius_m_, offset_L);
}

std::vector<YawInterval> SphericalFoot::YawIntervals(const Boundary& boundary,
                                                     const Eigen::Vector2d& offset_L) const {
  // Turning a ball about its vertical axis does not move its footprint (Appendix I).
  if (!DiskContained(boundary, radius_m_, offset_L)) return {};
  return {{0.0, 2.0 * M_PI}};
}

ContactSet SphericalFoot::Localize(const Patch& patch, double yaw_rad,
                                   const Eigen::Vector2d& offset_L, double tolerance_m) const {
  internal::RequireLocalizeArguments(yaw_rad, offset_L, tolerance_m);
  internal::RequireDiskInDomain(patch, radius_m_, offset_L);
  return internal::BallContact(patch, radius_m_, offset_L, tolerance_m);
}

bool SphericalFoot::InFootprint(const Eigen::Vector2d& p_S) const {
  return p_S.norm() <= radius_m_;
}

double SphericalFoot::SoleHeight(const Eigen::Vector2d& p_S) const {
  // R - sqrt(R^2 - r^2) written without cancellation: r^2 / (R + sqrt(R^2 - r^2)).
  const double r2 = std::min(p_S.squaredNorm(), radius_m_ * radius_m_);
  return r2 / (radius_m_ + std::sqrt(radius_m_ * radius_m_ - r2));
}

double SphericalFoot::FootprintRadius() const { return radius_m_; }

std::vector<Eigen::Vector2d> SphericalFoot::FootprintOutline(int samples) const {
  RequireValue(samples >= 3, "samples", samples, "must be >= 3");
  std::vector<Eigen::Vector2d> out;
  out.reserve(static_cast<std::size_t>(samples));
  for (int i = 0; i < samples; ++i) {
    const double a = 2.0 * M_PI * i / samples;
    out.emplace_back(radius_m_ * std::cos(a), radius_m_ * std::sin(a));
  }
  return out;
}

bool SphericalFoot::IsStable(const SupportPolygon& support) const {
  // A ball stands on one contact point (paper Sec. III-B: one contact per spherical foot).
  return !support.vertices_S.empty();
}

}  // namespace foothold
