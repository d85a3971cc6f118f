// The patch map (paper Sec. I, Fig. 2-b): footholds, each an environment patch with its contact
// for a foot, indexed over the ground plane for a footstep planner.
//
// The ground plane is the plane through the world origin orthogonal to `up_W` (gravity's
// opposite). Its coordinates g = (g1, g2) are p_W . e1 and p_W . e2 for a fixed right-handed
// basis (e1, e2, up_W). The plane is cut into square cells of `cell_size_m`; like the original's
// map cells, a cell holds at most one foothold: the one with the highest score (ties: the one
// inserted first), so a map built from the same footholds in the same order is always the same.
#pragma once

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "foothold/map/ground_frame.h"
#include "foothold/map/map_patch.h"

namespace foothold {

class PatchMap {
 public:
  /// @throws std::invalid_argument unless up_W is finite and nonzero (it is normalized) and
  ///     0 < cell_size_m < inf.
  PatchMap(const Eigen::Vector3d& up_W, double cell_size_m);

  const Eigen::Vector3d& up_W() const { return ground_.up_W(); }
  /// The ground frame of up (ground_frame.h): the plane and basis of the cells.
  const GroundFrame& ground() const { return ground_; }
  double cell_size_m() const { return cell_size_m_; }
  /// The footholds, in the order their cells were first filled.
  const std::vector<MapPatch>& patches() const { return patches_; }

  /// Ground-plane coordinates of p_W (m).
  Eigen::Vector2d Ground(const Eigen::Vector3d& p_W) const;

  /// Adds `patch` to its cell unless the cell holds one with a score >= patch.score. Returns
  /// whether it was kept. @throws std::invalid_argument if p_W or score is not finite.
  bool Insert(MapPatch patch);

  /// The index of the foothold in p_W's cell, if the cell holds one.
  /// @throws std::invalid_argument if p_W is not finite.
  std::optional<std::size_t> Find(const Eigen::Vector3d& p_W) const;

  /// Indices of the footholds whose ground coordinates lie in the box [lo_G, hi_G] (m), sorted.
  std::vector<std::size_t> InRegion(const Eigen::Vector2d& lo_G, const Eigen::Vector2d& hi_G) const;

  /// Indices of the footholds within radius_m (ground distance) of p_W, nearest first.
  std::vector<std::size_t> Near(const Eigen::Vector3d& p_W, double radius_m) const;

  /// The best foothold within radius_m (ground distance) of target_W for a robot facing
  /// heading_W: the one maximizing
  ///   score * (1 - 0.5 d / radius_m) * (0.5 + 0.5 cos(dpsi)),
  /// d the ground distance and dpsi the angle between the foothold's and the robot's headings in
  /// the ground plane (a flat sole is symmetric under a half turn, so dpsi is taken mod pi).
  /// Empty when no foothold is that close or every candidate scores <= 0.
  std::optional<std::size_t> BestNear(const Eigen::Vector3d& target_W,
                                      const Eigen::Vector3d& heading_W, double radius_m) const;

  /// {"up": [..], "cell_size": m, "patches": [...]}, each patch an entry of map_json.h (the
  /// foothold position and heading as "foothold": {"p": [..], "heading": [..]}).
  /// @throws std::invalid_argument naming the patch for an entry MapPatchToJson rejects.
  nlohmann::json ToJson() const;
  /// The inverse of ToJson. @throws std::invalid_argument naming the field for bad content.
  static PatchMap FromJson(const nlohmann::json& json);

 private:
  std::int64_t CellKey(const Eigen::Vector3d& p_W) const;
  // Indices of the footholds whose cells meet the box [lo_G, hi_G], sorted (a superset).
  std::vector<std::size_t> Candidates(const Eigen::Vector2d& lo_G,
                                      const Eigen::Vector2d& hi_G) const;

  GroundFrame ground_;
  double cell_size_m_;
  std::vector<MapPatch> patches_;
  std::unordered_map<std::int64_t, std::size_t> cells_;
};

}  // namespace foothold
