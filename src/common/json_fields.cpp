#include "common/json_fields.h"

#include <cmath>
#include <cstdint>

#include "foothold/common/error.h"

namespace foothold::internal {

std::string JsonField(std::string_view path, std::string_view key) {
  if (path.empty()) return std::string(key);
  return std::string(path) + "." + std::string(key);
}

std::string JsonIndex(std::string_view path, std::size_t i) {
  return std::string(path) + "[" + std::to_string(i) + "]";
}

std::string ShowJson(const nlohmann::json& value) {
  std::string text = value.dump();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

const nlohmann::json& RequireJsonField(const nlohmann::json& object, std::string_view key,
                                       std::string_view path) {
  if (!object.is_object()) {
    ThrowInvalid(path.empty() ? std::string("the top level") : std::string(path), ShowJson(object),
                 "must be a JSON object");
  }
  const auto it = object.find(key);
  if (it == object.end()) ThrowInvalid(JsonField(path, key), "(missing)", "is required");
  return *it;
}

double JsonNumber(const nlohmann::json& value, std::string_view field) {
  if (!value.is_number()) ThrowInvalid(field, ShowJson(value), "must be a number");
  const double x = value.get<double>();
  RequireValue(std::isfinite(x), field, ShowJson(value), "must be a finite number");
  return x;
}

double JsonNumberOrNaN(const nlohmann::json& value, std::string_view field) {
  if (value.is_null()) return std::nan("");
  if (!value.is_number()) ThrowInvalid(field, ShowJson(value), "must be a number or null");
  return JsonNumber(value, field);
}

bool JsonBool(const nlohmann::json& value, std::string_view field) {
  if (!value.is_boolean()) ThrowInvalid(field, ShowJson(value), "must be true or false");
  return value.get<bool>();
}

std::size_t JsonCount(const nlohmann::json& value, std::string_view field) {
  if (!value.is_number_integer() ||
      (!value.is_number_unsigned() && value.get<std::int64_t>() < 0)) {
    ThrowInvalid(field, ShowJson(value), "must be an integer >= 0 (a count)");
  }
  return value.get<std::size_t>();
}

std::string JsonString(const nlohmann::json& value, std::string_view field) {
  if (!value.is_string()) ThrowInvalid(field, ShowJson(value), "must be a string");
  return value.get<std::string>();
}

std::vector<double> JsonNumbers(const nlohmann::json& value, std::size_t size,
                                std::string_view field) {
  if (!value.is_array() || value.size() != size) {
    ThrowInvalid(field, ShowJson(value),
                 "must be an array of " + std::to_string(size) + " numbers");
  }
  std::vector<double> out;
  out.reserve(size);
  for (std::size_t i = 0; i < size; ++i) out.push_back(JsonNumber(value[i], JsonIndex(field, i)));
  return out;
}

Eigen::Vector2d JsonVector2(const nlohmann::json& value, std::string_view field) {
  const std::vector<double> v = JsonNumbers(value, 2, field);
  return {v[0], v[1]};
}

Eigen::Vector3d JsonVector3(const nlohmann::json& value, std::string_view field) {
  const std::vector<double> v = JsonNumbers(value, 3, field);
  return {v[0], v[1], v[2]};
}

std::vector<Eigen::Vector3d> JsonPoints3(const nlohmann::json& value, std::string_view field) {
  if (!value.is_array()) ThrowInvalid(field, ShowJson(value), "must be an array of [x, y, z]");
  std::vector<Eigen::Vector3d> out;
  out.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    out.push_back(JsonVector3(value[i], JsonIndex(field, i)));
  }
  return out;
}

std::vector<Eigen::Vector2d> JsonPoints2(const nlohmann::json& value, std::string_view field) {
  if (!value.is_array()) ThrowInvalid(field, ShowJson(value), "must be an array of [x, y]");
  std::vector<Eigen::Vector2d> out;
  out.reserve(value.size());
  for (std::size_t i = 0; i < value.size(); ++i) {
    out.push_back(JsonVector2(value[i], JsonIndex(field, i)));
  }
  return out;
}

nlohmann::json NumberOrNull(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json JsonArray(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

nlohmann::json JsonArray(const std::vector<Eigen::Vector3d>& points) {
  nlohmann::json out = nlohmann::json::array();
  for (const Eigen::Vector3d& p : points) out.push_back(JsonArray(p));
  return out;
}

}  // namespace foothold::internal
