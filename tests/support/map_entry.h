// A map entry for the planner's tests: a level disc that the map calls a stable foothold.
#pragma once

#include <optional>
#include <utility>

#include <Eigen/Core>

#include "foothold/map/map_patch.h"

namespace foothold::test {

/// A level plane disc of radius_m centred at p_W (m), with a stable contact there and nothing
/// under the sole, its score and (optionally) the sensor's noise sigma at it (m).
inline MapPatch StableLevelDisc(const Eigen::Vector3d& p_W, double radius_m, double score,
                                std::optional<double> noise_sigma_m = std::nullopt) {
  MapPatch entry{Patch(SurfaceType::kPlane, Eigen::Vector2d::Zero(), Boundary::Circle(radius_m),
                       Pose(Eigen::Vector3d::Zero(), p_W)),
                 p_W, Eigen::Vector3d::UnitX(), score};
  ContactAnalysis contact;
  contact.contained = true;
  contact.contact.emplace();
  contact.contact->X_WS = Pose(Eigen::Vector3d::Zero(), p_W);
  contact.contact->stable = true;
  contact.contact->residual.emplace();
  entry.contact = std::move(contact);
  entry.noise_sigma_m = noise_sigma_m;
  return entry;
}

}  // namespace foothold::test
