#include "foothold/scene/walk.h"

#include <cmath>
#include <string>
#include <unordered_map>

#include "foothold/common/error.h"
#include "foothold/scene/scene_json.h"
#include "io/file_bytes.h"

namespace foothold {
namespace {

constexpr double kRadPerDeg = M_PI / 180.0;

}  // namespace

void WalkOptions::Validate() const {
  RequireValue(frames >= 1, "frames", frames, "must be >= 1");
  RequireValue(std::isfinite(eye_height_m) && eye_height_m > 0.0, "eye_height_m", eye_height_m,
               "must be finite and > 0 (m)");
  RequireValue(pitch_deg > 0.0 && pitch_deg <= 90.0, "pitch_deg", pitch_deg,
               "must be in (0, 90] (degrees)");
  RequireValue(std::isfinite(start_x_m), "start_x_m", start_x_m, "must be finite (m)");
  RequireValue(std::isfinite(end_x_m), "end_x_m", end_x_m, "must be finite (m)");
  RequireValue(std::isfinite(sway_m), "sway_m", sway_m, "must be finite (m)");
  RequireValue(yaw_sway_deg >= 0.0 && yaw_sway_deg < 90.0, "yaw_sway_deg", yaw_sway_deg,
               "must be in [0, 90) (degrees)");
}

std::vector<Pose> WalkCameraPoses(const WalkOptions& options) {
  options.Validate();
  std::vector<Pose> poses;
  poses.reserve(options.frames);
  for (std::size_t i = 0; i < options.frames; ++i) {
    const double s = options.frames == 1
                         ? 0.0
                         : static_cast<double>(i) / static_cast<double>(options.frames - 1);
    const Eigen::Vector3d eye_W(options.start_x_m + s * (options.end_x_m - options.start_x_m),
                                options.sway_m * std::sin(2.0 * M_PI * s), options.eye_height_m);
    const double yaw = options.yaw_sway_deg * kRadPerDeg * std::sin(2.0 * M_PI * s + 0.5 * M_PI);
    const double pitch = options.pitch_deg * kRadPerDeg;
    // Straight down (pitch 90 degrees) has no horizon to keep level: the image's up is then
    // the heading.
    const Eigen::Vector3d heading_W(std::cos(yaw), std::sin(yaw), 0.0);
    const Eigen::Vector3d view_W =
        std::cos(pitch) * heading_W - std::sin(pitch) * Eigen::Vector3d::UnitZ();
    const Eigen::Vector3d up_W = options.pitch_deg >= 89.999 ? heading_W : Eigen::Vector3d::UnitZ();
    poses.push_back(DepthCamera::LookAt(eye_W, eye_W + view_W, up_W));
  }
  return poses;
}

nlohmann::json WalkTruthToJson(const WalkTruth& truth) {
  RequireValue(truth.cameras.size() == truth.seeds.size(), "WalkTruth.seeds.size()",
               truth.seeds.size(),
               "must equal cameras.size() = " + std::to_string(truth.cameras.size()));
  nlohmann::json frames = nlohmann::json::array();
  for (std::size_t i = 0; i < truth.cameras.size(); ++i) {
    frames.push_back({{"camera", ToJson(truth.cameras[i])}, {"seed", truth.seeds[i]}});
  }
  return {{"frame", "world"},
          {"up", {0.0, 0.0, 1.0}},
          {"units", "m"},
          {"primitives", ToJson(truth.terrain)},
          {"frames", frames}};
}

WalkTruth WalkTruthFromJson(const nlohmann::json& json) {
  if (!json.is_object()) ThrowInvalid("walk truth", json.dump(), "must be an object");
  const auto field = [&](const char* key) -> const nlohmann::json& {
    const auto it = json.find(key);
    if (it == json.end()) ThrowInvalid(key, "(missing)", "is required");
    return *it;
  };
  WalkTruth truth;
  truth.terrain = TerrainFromJson(field("primitives"), "primitives");
  const nlohmann::json& frames = field("frames");
  if (!frames.is_array() || frames.empty()) {
    ThrowInvalid("frames", frames.dump().substr(0, 40), "must be a non-empty array");
  }
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::string at = "frames[" + std::to_string(i) + "]";
    const nlohmann::json& frame = frames[i];
    if (!frame.is_object() || !frame.contains("camera") || !frame.contains("seed")) {
      ThrowInvalid(at, frame.dump().substr(0, 40),
                   "must be an object with \"camera\" and \"seed\"");
    }
    truth.cameras.push_back(DepthCameraFromJson(frame["camera"], at + ".camera"));
    const nlohmann::json& seed = frame["seed"];
    if (!seed.is_number_unsigned())
      ThrowInvalid(at + ".seed", seed.dump(), "must be a whole number >= 0");
    truth.seeds.push_back(seed.get<std::uint64_t>());
  }
  return truth;
}

std::vector<SimulatedScan> SimulateWalk(const WalkTruth& truth) {
  RequireValue(truth.cameras.size() == truth.seeds.size(), "WalkTruth.seeds.size()",
               truth.seeds.size(),
               "must equal cameras.size() = " + std::to_string(truth.cameras.size()));
  std::vector<SimulatedScan> scans;
  scans.reserve(truth.cameras.size());
  for (std::size_t i = 0; i < truth.cameras.size(); ++i) {
    scans.push_back(SimulateScan(truth.terrain, truth.cameras[i], truth.seeds[i]));
  }
  return scans;
}

WalkEvaluation EvaluateWalk(const WalkTruth& truth, const std::vector<SimulatedScan>& scans,
                            const std::vector<SoleClaim>& claims,
                            const TruthEvaluationOptions& options, double grid_cell_m) {
  RequireValue(scans.size() == truth.cameras.size(), "scans.size()", scans.size(),
               "must equal the walk's frames (" + std::to_string(truth.cameras.size()) + ")");
  RequireValue(std::isfinite(grid_cell_m) && grid_cell_m > 0.0, "grid_cell_m", grid_cell_m,
               "must be finite and > 0 (m)");
  WalkEvaluation out;
  out.footholds = JudgeFootholds(truth.terrain, claims, options);
  for (std::size_t c = 0; c < claims.size(); ++c) {
    if (!claims[c].stable) continue;
    ++out.stable;
    out.stable_safe += out.footholds[c].verdict == FootholdVerdict::kSafe;
  }
  if (out.stable > 0) out.precision = static_cast<double>(out.stable_safe) / out.stable;
  const std::vector<SoleClaim> safe = SafeStableClaims(claims, out.footholds);
  // The union: each grid square seen by some frame, and whether some pixel in it is covered.
  std::unordered_map<std::int64_t, bool> squares;
  for (std::size_t f = 0; f < scans.size(); ++f) {
    const GroundCoverage ground = CoverGround(truth.cameras[f], scans[f], safe, options);
    out.frame_coverage.push_back(ground.seen_m2 > 0.0 ? ground.covered_m2 / ground.seen_m2
                                                      : std::numeric_limits<double>::quiet_NaN());
    for (std::size_t i = 0; i < ground.pixels.size(); ++i) {
      if (ground.pixels[i] == 0) continue;
      const Eigen::Vector3f& p = scans[f].true_point_W[i];
      const auto ix = static_cast<std::int64_t>(std::floor(p.x() / grid_cell_m));
      const auto iy = static_cast<std::int64_t>(std::floor(p.y() / grid_cell_m));
      bool& covered = squares[ix * (std::int64_t{1} << 32) + iy];
      covered = covered || ground.pixels[i] == 2;
    }
  }
  const double square_m2 = grid_cell_m * grid_cell_m;
  for (const auto& [key, covered] : squares) {
    out.seen_ground_m2 += square_m2;
    if (covered) out.covered_ground_m2 += square_m2;
  }
  if (out.seen_ground_m2 > 0.0) out.coverage = out.covered_ground_m2 / out.seen_ground_m2;
  return out;
}

WalkTruth ReadWalkTruth(const std::filesystem::path& path) {
  const std::string text = internal::ReadFileText(path);
  try {
    return WalkTruthFromJson(nlohmann::json::parse(text));
  } catch (const nlohmann::json::exception& e) {
    throw ParseError(path.string() + ": " + e.what());
  } catch (const std::invalid_argument& e) {
    throw ParseError(path.string() + ": " + e.what());
  }
}

}  // namespace foothold
