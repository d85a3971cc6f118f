#include "foothold/map/patch_map.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include <Eigen/Geometry>

#include "foothold/common/error.h"
#include "foothold/map/map_json.h"

namespace foothold {
namespace {

Eigen::Vector3d VectorFromJson(const nlohmann::json& j, const std::string& field) {
  if (!j.is_array() || j.size() != 3)
    ThrowInvalid(field, j.dump(), "must be an array of 3 numbers");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    const nlohmann::json& e = j[static_cast<std::size_t>(i)];
    if (!e.is_number())
      ThrowInvalid(field + "[" + std::to_string(i) + "]", e.dump(), "must be a number");
    v(i) = e.get<double>();
  }
  return v;
}

// Cell (i, j) has key i * kRowStride + j; |i|, |j| <= 2e9 keeps keys distinct.
constexpr std::int64_t kRowStride = 4294967296LL;

nlohmann::json VectorToJson(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

// The in-plane angle between two headings, modulo pi (a sole turned by pi covers the same ground).
double HeadingAngle(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const double angle = std::abs(std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b)));
  return std::min(angle, M_PI - angle);
}

// up_W, once it is known to be finite and nonzero (the map's own message names its field "up").
const Eigen::Vector3d& CheckedUp(const Eigen::Vector3d& up_W) {
  RequireValue(up_W.allFinite() && up_W.norm() > 0.0, "up", VectorToJson(up_W).dump(),
               "must be a finite nonzero vector");
  return up_W;
}

}  // namespace

PatchMap::PatchMap(const Eigen::Vector3d& up_W, double cell_size_m)
    : ground_(CheckedUp(up_W)), cell_size_m_(cell_size_m) {
  RequireValue(std::isfinite(cell_size_m) && cell_size_m > 0.0, "cell_size", cell_size_m,
               "must be a finite length > 0 (m)");
}

Eigen::Vector2d PatchMap::Ground(const Eigen::Vector3d& p_W) const { return ground_.Ground(p_W); }

std::int64_t PatchMap::CellKey(const Eigen::Vector3d& p_W) const {
  const Eigen::Vector2d g = Ground(p_W) / cell_size_m_;
  // Cells are keyed by 32-bit integer coordinates; far-away points clamp to the outermost cells.
  const auto clamp = [](double c) {
    return static_cast<std::int64_t>(std::clamp(std::floor(c), -2.0e9, 2.0e9));
  };
  return clamp(g.x()) * kRowStride + clamp(g.y());
}

bool PatchMap::Insert(MapPatch patch) {
  RequireValue(patch.p_W.allFinite(), "p_W", VectorToJson(patch.p_W).dump(), "must be finite");
  RequireValue(std::isfinite(patch.score), "score", patch.score, "must be finite");
  const std::int64_t key = CellKey(patch.p_W);
  const auto it = cells_.find(key);
  if (it == cells_.end()) {
    cells_.emplace(key, patches_.size());
    patches_.push_back(std::move(patch));
    return true;
  }
  if (patches_[it->second].score >= patch.score) return false;
  patches_[it->second] = std::move(patch);
  return true;
}

std::optional<std::size_t> PatchMap::Find(const Eigen::Vector3d& p_W) const {
  RequireValue(p_W.allFinite(), "p_W", VectorToJson(p_W).dump(), "must be finite");
  const auto it = cells_.find(CellKey(p_W));
  if (it == cells_.end()) return std::nullopt;
  return it->second;
}

std::vector<std::size_t> PatchMap::Candidates(const Eigen::Vector2d& lo_G,
                                              const Eigen::Vector2d& hi_G) const {
  std::vector<std::size_t> out;
  const Eigen::Vector2d lo = (lo_G / cell_size_m_).array().floor().cwiseMax(-2.0e9).cwiseMin(2.0e9);
  const Eigen::Vector2d hi = (hi_G / cell_size_m_).array().floor().cwiseMax(-2.0e9).cwiseMin(2.0e9);
  const double cells = (hi.x() - lo.x() + 1.0) * (hi.y() - lo.y() + 1.0);
  if (!(cells <= static_cast<double>(patches_.size()))) {
    // Fewer footholds than cells in the box: scanning them all is cheaper.
    out.resize(patches_.size());
    std::iota(out.begin(), out.end(), std::size_t{0});
    return out;
  }
  for (double x = lo.x(); x <= hi.x(); ++x) {
    for (double y = lo.y(); y <= hi.y(); ++y) {
      const auto it =
          cells_.find(static_cast<std::int64_t>(x) * kRowStride + static_cast<std::int64_t>(y));
      if (it != cells_.end()) out.push_back(it->second);
    }
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<std::size_t> PatchMap::InRegion(const Eigen::Vector2d& lo_G,
                                            const Eigen::Vector2d& hi_G) const {
  std::vector<std::size_t> out;
  if (!lo_G.allFinite() || !hi_G.allFinite())
    ThrowInvalid("region", "non-finite", "must be finite");
  for (std::size_t i : Candidates(lo_G, hi_G)) {
    const Eigen::Vector2d g = Ground(patches_[i].p_W);
    if ((g.array() >= lo_G.array()).all() && (g.array() <= hi_G.array()).all()) out.push_back(i);
  }
  return out;
}

std::vector<std::size_t> PatchMap::Near(const Eigen::Vector3d& p_W, double radius_m) const {
  RequireValue(std::isfinite(radius_m) && radius_m >= 0.0, "radius", radius_m,
               "must be a finite length >= 0 (m)");
  RequireValue(p_W.allFinite(), "p_W", VectorToJson(p_W).dump(), "must be finite");
  const Eigen::Vector2d c = Ground(p_W);
  std::vector<std::pair<double, std::size_t>> found;
  const Eigen::Vector2d r = Eigen::Vector2d::Constant(radius_m);
  for (std::size_t i : Candidates(c - r, c + r)) {
    const double d = (Ground(patches_[i].p_W) - c).norm();
    if (d <= radius_m) found.emplace_back(d, i);
  }
  std::sort(found.begin(), found.end());
  std::vector<std::size_t> out;
  out.reserve(found.size());
  for (const auto& f : found) out.push_back(f.second);
  return out;
}

std::optional<std::size_t> PatchMap::BestNear(const Eigen::Vector3d& target_W,
                                              const Eigen::Vector3d& heading_W,
                                              double radius_m) const {
  RequireValue(std::isfinite(radius_m) && radius_m > 0.0, "radius", radius_m,
               "must be a finite length > 0 (m)");
  const Eigen::Vector2d heading = Ground(heading_W);
  RequireValue(heading_W.allFinite() && heading.norm() > 0.0, "heading",
               VectorToJson(heading_W).dump(), "must be finite and not parallel to up");
  std::optional<std::size_t> best;
  double best_value = 0.0;
  const Eigen::Vector2d c = Ground(target_W);
  for (std::size_t i : Near(target_W, radius_m)) {
    const MapPatch& p = patches_[i];
    const double d = (Ground(p.p_W) - c).norm();
    const double dpsi = HeadingAngle(Ground(p.heading_W), heading);
    const double value = p.score * (1.0 - 0.5 * d / radius_m) * (0.5 + 0.5 * std::cos(dpsi));
    if (value > best_value) {
      best_value = value;
      best = i;
    }
  }
  return best;
}

nlohmann::json PatchMap::ToJson() const {
  nlohmann::json patches = nlohmann::json::array();
  for (std::size_t i = 0; i < patches_.size(); ++i) {
    try {
      patches.push_back(MapPatchToJson(patches_[i]));
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument("patches[" + std::to_string(i) + "]." + e.what());
    }
  }
  return {{"up", VectorToJson(ground_.up_W())}, {"cell_size", cell_size_m_}, {"patches", patches}};
}

PatchMap PatchMap::FromJson(const nlohmann::json& json) {
  if (!json.is_object()) ThrowInvalid("map", json.type_name(), "must be an object");
  if (!json.contains("up")) ThrowInvalid("up", "missing", "a map needs \"up\"");
  if (!json.contains("cell_size") || !json["cell_size"].is_number()) {
    ThrowInvalid("cell_size", json.value("cell_size", nlohmann::json()).dump(), "must be a number");
  }
  if (!json.contains("patches") || !json["patches"].is_array()) {
    ThrowInvalid("patches", json.value("patches", nlohmann::json()).dump(), "must be an array");
  }
  PatchMap map(VectorFromJson(json["up"], "up"), json["cell_size"].get<double>());
  const nlohmann::json& patches = json["patches"];
  for (std::size_t i = 0; i < patches.size(); ++i) {
    const std::string path = "patches[" + std::to_string(i) + "]";
    MapPatch p = MapPatchFromJson(patches[i], path);
    // A saved map holds one foothold per cell, so inserting them again keeps every one.
    map.Insert(std::move(p));
  }
  return map;
}

}  // namespace foothold
