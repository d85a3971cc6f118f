#include <type_traits>

#include "foothold/scene/primitives.h"

namespace foothold {

std::string_view TypeName(const Primitive& primitive) {
  return std::visit(
      [](const auto& shape) -> std::string_view {
        using T = std::decay_t<decltype(shape)>;
        if constexpr (std::is_same_v<T, GroundPlane>) return "ground_plane";
        if constexpr (std::is_same_v<T, Ellipsoid>) return "ellipsoid";
        if constexpr (std::is_same_v<T, Box>) return "box";
        if constexpr (std::is_same_v<T, Cylinder>) return "cylinder";
        if constexpr (std::is_same_v<T, ParaboloidBowl>) return "paraboloid_bowl";
      },
      primitive);
}

std::optional<RayHit> Intersect(const Primitive& primitive, const Ray& ray, double t_min) {
  return std::visit([&](const auto& shape) { return Intersect(shape, ray, t_min); }, primitive);
}

}  // namespace foothold
