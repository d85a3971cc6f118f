#include "foothold/patch/patch_json.h"

#include <array>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "common/json_fields.h"
#include "foothold/common/error.h"

namespace foothold {
namespace {

using nlohmann::json;

constexpr std::array<const char*, 6> kPatchFields = {"surface", "boundary", "k", "d", "r", "t"};

const json& Require(const json& object, const char* key, std::string_view path) {
  const auto it = object.find(key);
  if (it == object.end())
    ThrowInvalid(internal::JsonField(path, key), "(missing)", "is a required patch field");
  return *it;
}

std::string RequireString(const json& object, const char* key, std::string_view path) {
  const json& value = Require(object, key, path);
  if (!value.is_string())
    ThrowInvalid(internal::JsonField(path, key), internal::ShowJson(value), "must be a string");
  return value.get<std::string>();
}

// An array of finite numbers. `expected` = 0 accepts any size (checked by the caller).
std::vector<double> RequireNumbers(const json& object, const char* key, std::string_view path,
                                   std::size_t expected, std::string_view what) {
  const std::string field = internal::JsonField(path, key);
  const json& value = Require(object, key, path);
  if (!value.is_array())
    ThrowInvalid(field, internal::ShowJson(value), "must be an array of numbers");
  if (expected != 0 && value.size() != expected) {
    ThrowInvalid(field + ".size", value.size(),
                 "must have " + std::to_string(expected) + " values (" + std::string(what) + ")");
  }
  std::vector<double> out;
  out.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    const json& element = value[i];
    if (!element.is_number())
      ThrowInvalid(internal::JsonIndex(field, i), internal::ShowJson(element), "must be a number");
    const double x = element.get<double>();
    RequireValue(std::isfinite(x), internal::JsonIndex(field, i), internal::ShowJson(element),
                 "must be a finite number");
    out.push_back(x);
  }
  return out;
}

json Array(std::span<const double> values) {
  json a = json::array();
  for (double v : values) a.push_back(v);
  return a;
}

json Array(const Eigen::Vector3d& v) { return json::array({v.x(), v.y(), v.z()}); }

}  // namespace

bool IsPatchField(std::string_view key) {
  for (const char* f : kPatchFields) {
    if (key == f) return true;
  }
  return false;
}

json PatchToJson(const Patch& patch) {
  const std::vector<double> k = patch.CurvatureList();
  return json{{"surface", std::string(ToString(patch.surface()))},
              {"boundary", std::string(ToString(patch.boundary().type()))},
              {"k", Array(k)},
              {"d", Array(patch.boundary().parameters())},
              {"r", Array(patch.pose().r())},
              {"t", Array(patch.pose().t())}};
}

Patch PatchFromJson(const json& j, std::string_view path) {
  if (!j.is_object()) {
    ThrowInvalid(path.empty() ? std::string("patch") : std::string(path), internal::ShowJson(j),
                 "must be a JSON object (a patch)");
  }
  const std::string surface_field = internal::JsonField(path, "surface");
  const SurfaceType surface =
      SurfaceTypeFromString(RequireString(j, "surface", path), surface_field);
  const std::string boundary_field = internal::JsonField(path, "boundary");
  const BoundaryType boundary_type =
      BoundaryTypeFromString(RequireString(j, "boundary", path), boundary_field);

  const std::vector<double> k = RequireNumbers(j, "k", path, 0, "");
  const std::size_t k_count = IsParaboloid(surface) ? 2 : 1;
  if (k.size() != k_count) {
    ThrowInvalid(
        internal::JsonField(path, "k") + ".size", k.size(),
        "a " + std::string(ToString(surface)) +
            (k_count == 2 ? " takes 2 curvatures [kx, ky] (1/m)" : " takes 1 curvature [k] (1/m)"));
  }
  const std::vector<double> d = RequireNumbers(j, "d", path, 0, "");
  const std::vector<double> r = RequireNumbers(j, "r", path, 3, "rotation vector, rad");
  const std::vector<double> t = RequireNumbers(j, "t", path, 3, "translation, m");

  const Boundary boundary =
      Boundary::FromParameters(boundary_type, d, internal::JsonField(path, "d"));
  const Pose X_WL(Eigen::Vector3d(r[0], r[1], r[2]), Eigen::Vector3d(t[0], t[1], t[2]));
  try {
    return Patch::FromCurvatureList(surface, k, boundary, X_WL);
  } catch (const std::invalid_argument& e) {
    // The patch's own rules (curvatures vs type, boundary vs type, |k| d <= 1): say which patch.
    if (path.empty()) throw;
    throw std::invalid_argument(std::string(path) + ": " + e.what());
  }
}

}  // namespace foothold
