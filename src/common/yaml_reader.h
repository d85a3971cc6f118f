// A reader of YAML config documents (internal): every error is a foothold::ParseError that names
// the source, the line and the key (`source:line: key 'a.b': message`). Used by the pipeline's
// config (config.h) and the robot model of the footstep planner (plan/robot_model.h).
#pragma once

#include <functional>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "foothold/common/error.h"

namespace foothold::internal {

class YamlReader {
 public:
  explicit YamlReader(std::string_view source) : source_(source) {}

  // The document of `text`. @throws ParseError naming the source and line for bad YAML.
  YAML::Node Load(std::string_view text) const {
    try {
      return YAML::Load(std::string(text));
    } catch (const YAML::Exception& e) {
      throw ParseError(source_ + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
    }
  }

  [[noreturn]] void Fail(const YAML::Node& node, const std::string& key,
                         const std::string& message) const {
    std::string where = source_;
    if (node.Mark().line >= 0) where += ":" + std::to_string(node.Mark().line + 1);
    throw ParseError(where + ": " + (key.empty() ? "" : "key '" + key + "': ") + message);
  }

  using Handler = std::function<void(const YAML::Node&, const std::string&)>;

  // Applies each key of the mapping `node` (at `prefix`) with its handler.
  void Section(const YAML::Node& node, const std::string& prefix,
               const std::map<std::string, Handler>& handlers) const {
    if (node.IsNull()) return;
    if (!node.IsMap()) Fail(node, prefix, "must be a mapping of keys to values");
    for (const auto& entry : node) {
      const std::string name = entry.first.Scalar();
      const std::string key = prefix.empty() ? name : prefix + "." + name;
      const auto it = handlers.find(name);
      if (it == handlers.end()) Fail(entry.first, key, "unknown key");
      it->second(entry.second, key);
    }
  }

  template <typename T>
  T Scalar(const YAML::Node& node, const std::string& key, const char* what) const {
    if (!node.IsScalar()) Fail(node, key, std::string("must be ") + what);
    try {
      return node.as<T>();
    } catch (const YAML::Exception&) {
      Fail(node, key, "'" + node.Scalar() + "' must be " + what);
    }
  }

  double Number(const YAML::Node& n, const std::string& key) const {
    return Scalar<double>(n, key, "a number");
  }
  bool Bool(const YAML::Node& n, const std::string& key) const {
    return Scalar<bool>(n, key, "true or false");
  }
  std::string String(const YAML::Node& n, const std::string& key) const {
    return Scalar<std::string>(n, key, "a string");
  }
  template <typename Int>
  Int Integer(const YAML::Node& n, const std::string& key) const {
    const std::string text = n.IsScalar() ? n.Scalar() : "";
    if (!text.empty() && text[0] == '-' && std::is_unsigned_v<Int>) {
      Fail(n, key, "'" + text + "' must be an integer >= 0");
    }
    return Scalar<Int>(n, key, std::is_unsigned_v<Int> ? "an integer >= 0" : "an integer");
  }
  Eigen::Vector3d Vector(const YAML::Node& n, const std::string& key) const {
    if (!n.IsSequence() || n.size() != 3) Fail(n, key, "must be a list of 3 numbers [x, y, z]");
    Eigen::Vector3d v;
    for (std::size_t i = 0; i < 3; ++i) v(i) = Number(n[i], key + "[" + std::to_string(i) + "]");
    return v;
  }
  std::optional<double> OptionalNumber(const YAML::Node& n, const std::string& key) const {
    if (n.IsNull() || (n.IsScalar() && n.Scalar() == "auto")) return std::nullopt;
    return Number(n, key);
  }
  std::optional<Eigen::Vector3d> OptionalVector(const YAML::Node& n, const std::string& key) const {
    if (n.IsNull()) return std::nullopt;
    return Vector(n, key);
  }
  // Runs `parse` (which may throw std::invalid_argument for a bad name) as a config error.
  template <typename F>
  auto Checked(const YAML::Node& n, const std::string& key, F parse) const {
    try {
      return parse();
    } catch (const std::invalid_argument& e) {
      Fail(n, key, e.what());
    }
  }

 private:
  std::string source_;
};

}  // namespace foothold::internal
