#include "foothold/io/patch_json.h"

#include <array>
#include <cmath>
#include <span>
#include <stdexcept>
#include <string>

#include "foothold/common/error.h"
#include "io/file_bytes.h"

namespace foothold {
namespace {

using nlohmann::json;

constexpr std::array<const char*, 6> kPatchFields = {"surface", "boundary", "k", "d", "r", "t"};

std::string Join(std::string_view path, std::string_view key) {
  if (path.empty()) return std::string(key);
  return std::string(path) + "." + std::string(key);
}

std::string Index(std::string_view path, std::size_t i) {
  return std::string(path) + "[" + std::to_string(i) + "]";
}

// The JSON text of a value for an error message, shortened if long.
std::string Show(const json& value) {
  std::string text = value.dump();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

const json& Require(const json& object, const char* key, std::string_view path) {
  const auto it = object.find(key);
  if (it == object.end()) ThrowInvalid(Join(path, key), "(missing)", "is a required patch field");
  return *it;
}

std::string RequireString(const json& object, const char* key, std::string_view path) {
  const json& value = Require(object, key, path);
  if (!value.is_string()) ThrowInvalid(Join(path, key), Show(value), "must be a string");
  return value.get<std::string>();
}

// An array of finite numbers. `expected` = 0 accepts any size (checked by the caller).
std::vector<double> RequireNumbers(const json& object, const char* key, std::string_view path,
                                   std::size_t expected, std::string_view what) {
  const std::string field = Join(path, key);
  const json& value = Require(object, key, path);
  if (!value.is_array()) ThrowInvalid(field, Show(value), "must be an array of numbers");
  if (expected != 0 && value.size() != expected) {
    ThrowInvalid(field + ".size", value.size(),
                 "must have " + std::to_string(expected) + " values (" + std::string(what) + ")");
  }
  std::vector<double> out;
  out.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    const json& element = value[i];
    if (!element.is_number()) ThrowInvalid(Index(field, i), Show(element), "must be a number");
    const double x = element.get<double>();
    RequireValue(std::isfinite(x), Index(field, i), Show(element), "must be a finite number");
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

bool IsPatchField(const std::string& key) {
  for (const char* f : kPatchFields) {
    if (key == f) return true;
  }
  return false;
}

[[noreturn]] void ThrowParse(std::string_view source, const std::string& message) {
  throw ParseError(std::string(source) + ": " + message);
}

}  // namespace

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
    ThrowInvalid(path.empty() ? std::string("patch") : std::string(path), Show(j),
                 "must be a JSON object (a patch)");
  }
  const std::string surface_field = Join(path, "surface");
  const SurfaceType surface =
      SurfaceTypeFromString(RequireString(j, "surface", path), surface_field);
  const std::string boundary_field = Join(path, "boundary");
  const BoundaryType boundary_type =
      BoundaryTypeFromString(RequireString(j, "boundary", path), boundary_field);

  const std::vector<double> k = RequireNumbers(j, "k", path, 0, "");
  const std::size_t k_count = IsParaboloid(surface) ? 2 : 1;
  if (k.size() != k_count) {
    ThrowInvalid(
        Join(path, "k") + ".size", k.size(),
        "a " + std::string(ToString(surface)) +
            (k_count == 2 ? " takes 2 curvatures [kx, ky] (1/m)" : " takes 1 curvature [k] (1/m)"));
  }
  const std::vector<double> d = RequireNumbers(j, "d", path, 0, "");
  const std::vector<double> r = RequireNumbers(j, "r", path, 3, "rotation vector, rad");
  const std::vector<double> t = RequireNumbers(j, "t", path, 3, "translation, m");

  const Boundary boundary = Boundary::FromParameters(boundary_type, d, Join(path, "d"));
  const Pose X_WL(Eigen::Vector3d(r[0], r[1], r[2]), Eigen::Vector3d(t[0], t[1], t[2]));
  try {
    return Patch::FromCurvatureList(surface, k, boundary, X_WL);
  } catch (const std::invalid_argument& e) {
    // The patch's own rules (curvatures vs type, boundary vs type, |k| d <= 1): say which patch.
    if (path.empty()) throw;
    throw std::invalid_argument(std::string(path) + ": " + e.what());
  }
}

json PatchRecordToJson(const PatchRecord& record) {
  json out = PatchToJson(record.patch);
  if (record.extra.is_null()) return out;
  if (!record.extra.is_object()) ThrowInvalid("extra", Show(record.extra), "must be a JSON object");
  for (const auto& [key, value] : record.extra.items()) {
    if (IsPatchField(key)) ThrowInvalid("extra." + key, Show(value), "is a patch field, not extra");
    out[key] = value;
  }
  return out;
}

PatchRecord PatchRecordFromJson(const json& j, std::string_view path) {
  PatchRecord record{PatchFromJson(j, path), json::object()};
  for (const auto& [key, value] : j.items()) {
    if (!IsPatchField(key)) record.extra[key] = value;
  }
  return record;
}

PatchFile ParsePatches(std::string_view text, std::string_view source) {
  json root;
  try {
    root = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    ThrowParse(source, "malformed JSON at byte " + std::to_string(e.byte) + ": " + e.what());
  } catch (const json::exception& e) {
    // E.g. a number too large for a double (out_of_range.406), which has no byte position.
    ThrowParse(source, std::string("invalid JSON: ") + e.what());
  }
  PatchFile file;
  try {
    if (root.is_array()) {
      for (std::size_t i = 0; i < root.size(); ++i) {
        file.patches.push_back(PatchRecordFromJson(root[i], Index("", i)));
      }
    } else if (root.is_object() && root.contains("patches")) {
      const json& patches = root["patches"];
      if (!patches.is_array()) {
        ThrowInvalid("patches", Show(patches), "must be an array of patches");
      }
      for (std::size_t i = 0; i < patches.size(); ++i) {
        file.patches.push_back(PatchRecordFromJson(patches[i], Index("patches", i)));
      }
      for (const auto& [key, value] : root.items()) {
        if (key != "patches") file.extra[key] = value;
      }
    } else if (root.is_object()) {
      file.patches.push_back(PatchRecordFromJson(root, ""));
    } else {
      ThrowInvalid("the top level", Show(root),
                   "must be a patch object, an array of patches or {\"patches\": [...]}");
    }
  } catch (const std::invalid_argument& e) {
    ThrowParse(source, e.what());
  }
  return file;
}

PatchFile ReadPatches(const std::filesystem::path& path) {
  return ParsePatches(internal::ReadFileText(path), path.string());
}

std::string FormatPatches(const PatchFile& file) {
  json root = json::object();
  if (!file.extra.is_null()) {
    if (!file.extra.is_object())
      ThrowInvalid("PatchFile.extra", Show(file.extra), "must be a JSON object");
    for (const auto& [key, value] : file.extra.items()) {
      if (key == "patches")
        ThrowInvalid("PatchFile.extra.patches", Show(value), "is reserved for the patches");
      root[key] = value;
    }
  }
  json patches = json::array();
  for (std::size_t i = 0; i < file.patches.size(); ++i) {
    try {
      patches.push_back(PatchRecordToJson(file.patches[i]));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(Index("patches", i) + ": " + e.what());
    }
  }
  root["patches"] = std::move(patches);
  return root.dump(2) + "\n";
}

void WritePatches(const std::filesystem::path& path, const PatchFile& file) {
  const std::string text = FormatPatches(file);
  internal::WriteFileBytes(path, std::as_bytes(std::span<const char>(text)));
}

}  // namespace foothold
