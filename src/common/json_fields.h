// Reading the fields of the JSON documents foothold writes (contact, fit, map), each error naming
// the field by its JSON path ("patches[3].contact.pose.r[1]"), its value and the rule, as the
// patch reader does (io/patch_json.h).
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

namespace foothold::internal {

/// `path`.`key`, or `key` when path is empty.
std::string JsonField(std::string_view path, std::string_view key);
/// `path`[i].
std::string JsonIndex(std::string_view path, std::size_t i);
/// The JSON text of a value for an error message, shortened if long.
std::string ShowJson(const nlohmann::json& value);

/// `object`[key]. @throws std::invalid_argument naming path.key if `object` is not an object
///     (naming path) or has no `key`.
const nlohmann::json& RequireJsonField(const nlohmann::json& object, std::string_view key,
                                       std::string_view path);

/// The value as a finite double. @throws std::invalid_argument naming `field` otherwise.
double JsonNumber(const nlohmann::json& value, std::string_view field);
/// A number, or NaN for null (how NaN is written).
double JsonNumberOrNaN(const nlohmann::json& value, std::string_view field);
/// The value as a bool.
bool JsonBool(const nlohmann::json& value, std::string_view field);
/// The value as a count (an integer >= 0).
std::size_t JsonCount(const nlohmann::json& value, std::string_view field);
/// The value as a string.
std::string JsonString(const nlohmann::json& value, std::string_view field);
/// An array of exactly `size` finite numbers.
std::vector<double> JsonNumbers(const nlohmann::json& value, std::size_t size,
                                std::string_view field);
/// [x, y] and [x, y, z].
Eigen::Vector2d JsonVector2(const nlohmann::json& value, std::string_view field);
Eigen::Vector3d JsonVector3(const nlohmann::json& value, std::string_view field);
/// [[x, y, z], ...] and [[x, y], ...].
std::vector<Eigen::Vector3d> JsonPoints3(const nlohmann::json& value, std::string_view field);
std::vector<Eigen::Vector2d> JsonPoints2(const nlohmann::json& value, std::string_view field);

/// The value as written: a number, or null for NaN and infinities.
nlohmann::json NumberOrNull(double value);
/// [x, y, z] and [[x, y, z], ...].
nlohmann::json JsonArray(const Eigen::Vector3d& v);
nlohmann::json JsonArray(const std::vector<Eigen::Vector3d>& points);

}  // namespace foothold::internal
