// A simulated walk through the built-in scene (terrain.h): a depth camera carried at a robot's
// head height along a path across the terrain, one scan per frame, for the multi-frame mapper
// (mapping/mapper.h). Its truth is the terrain plus each frame's camera and seed, so that every
// scan can be rendered again (scene_json.h's ScanTruth, one per frame).
//
// The path: frame i of n (s = i / (n - 1), s = 0 for one frame) has its eye at
//   x = start_x_m + s (end_x_m - start_x_m),  y = sway_m sin(2 pi s),  z = eye_height_m,
// looking along the heading yaw = yaw_sway_deg sin(2 pi s + pi / 2) from +x (toward +y), pitched
// pitch_deg below the horizon, image rows level (DepthCamera::LookAt with up = +z). Frame i's
// scan uses seed + i.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <vector>

#include <nlohmann/json.hpp>

#include "foothold/geometry/pose.h"
#include "foothold/scene/depth_camera.h"
#include "foothold/scene/simulate_scan.h"
#include "foothold/scene/terrain.h"
#include "foothold/scene/truth_evaluation.h"

namespace foothold {

struct WalkOptions {
  /// Frames, >= 1.
  std::size_t frames = 20;
  /// The eye's height above the ground (m), > 0: a quadruped's or a small humanoid's head.
  double eye_height_m = 0.8;
  /// The view's pitch below the horizon (degrees), in (0, 90].
  double pitch_deg = 40.0;
  /// The path's start and end along world x (m), finite.
  double start_x_m = -0.6;
  double end_x_m = 1.2;
  /// The sideways sway (m, finite) and the heading's swing (degrees, in [0, 90)).
  double sway_m = 0.1;
  double yaw_sway_deg = 10.0;
  /// @throws std::invalid_argument naming the option, its value and the rule it breaks.
  void Validate() const;
};

/// The camera poses X_WC of the walk (see the file comment), one per frame.
/// @throws std::invalid_argument if the options are invalid.
std::vector<Pose> WalkCameraPoses(const WalkOptions& options);

/// A walk's truth: the terrain, and each frame's camera (intrinsics, pose, noise) and seed.
struct WalkTruth {
  Terrain terrain;
  std::vector<DepthCamera> cameras;
  std::vector<std::uint64_t> seeds;
};

/// {"frame": "world", "up": [0, 0, 1], "units": "m", "primitives": [...],
///  "frames": [{"camera": {...}, "seed": s}, ...]} (the camera as scene_json.h writes it).
nlohmann::json WalkTruthToJson(const WalkTruth& truth);
/// @throws std::invalid_argument naming the field for bad content.
WalkTruth WalkTruthFromJson(const nlohmann::json& json);
/// @throws foothold::ParseError naming the file for a file that cannot be read, bad JSON or bad
///     content.
WalkTruth ReadWalkTruth(const std::filesystem::path& path);

/// Every frame's scan: SimulateScan(terrain, cameras[i], seeds[i]).
/// @throws std::invalid_argument if the sizes differ or a camera is invalid.
std::vector<SimulatedScan> SimulateWalk(const WalkTruth& truth);

/// Claims judged against a whole walk: each claim once against the terrain (JudgeFootholds), and
/// the coverage of the ground that any frame saw. Frames overlap, so the seen ground is the union
/// of the frames' seen up-facing ground (CoverGround) on a grid of grid_cell_m squares over
/// the ground plane: a square is seen when a seen pixel's true point falls in it, and covered
/// when such a pixel is covered (its point within coverage_distance_m of a safe stable sole).
struct WalkEvaluation {
  std::vector<FootholdTruth> footholds;  ///< One per claim.
  std::size_t stable = 0;
  std::size_t stable_safe = 0;
  double precision = std::numeric_limits<double>::quiet_NaN();  ///< stable_safe / stable
  double seen_ground_m2 = 0.0;                                  ///< The union's area (m^2).
  double covered_ground_m2 = 0.0;                               ///< Its covered part (m^2).
  double coverage = std::numeric_limits<double>::quiet_NaN();   ///< covered / seen
  /// Each frame's coverage of its own seen ground (CoverGround's covered_m2 / seen_m2).
  std::vector<double> frame_coverage;
};
/// @throws std::invalid_argument if scans.size() differs from the truth's frames, grid_cell_m is
///     not finite and > 0, or as EvaluateFootholds.
WalkEvaluation EvaluateWalk(const WalkTruth& truth, const std::vector<SimulatedScan>& scans,
                            const std::vector<SoleClaim>& claims,
                            const TruthEvaluationOptions& options = {}, double grid_cell_m = 0.02);

}  // namespace foothold
