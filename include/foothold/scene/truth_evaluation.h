// Claimed footholds judged against the analytic truth of a simulated scene (terrain.h,
// simulate_scan.h): is each stable claim truly safe, and how much of the ground the sensor saw
// lies near a truly safe one.
//
// A rectangular sole at X_WS (frame S: origin the sole centre, z its normal, x along its length;
// half extents (a, b) m) is sampled on a grid of spacing h (TruthEvaluationOptions) over
// [-a, a] x [-b, b]. At each sample p_W the terrain's top surface under it is found by a vertical
// ray (W is z up), and g = p_W.z - terrain height is the sole's gap above the true terrain there
// (negative: the terrain rises into the sole). The claim is
//  - kPenetrates  if max(-g) > max_penetration_m: true terrain pokes into the sole;
//  - kUnsupported if the sole centre lies outside the convex hull of the supported samples
//                 (|g| <= support_tolerance_m): the sole would tip (or hangs over a gap);
//  - kTooSteep    if the mean true normal of the supported samples is more than max_slope_deg
//                 from up;
//  - kSafe        otherwise.
//
// Coverage: the seen up-facing ground is every pixel with a return whose true normal is within
// max_slope_deg of up, each weighted by the ground area it images (z^2 cos(theta) / (fx fy
// cos(incidence)), z its depth, theta its angle to the optical axis). A pixel is covered when its
// true point lies within coverage_distance_m (3-D distance) of the sole rectangle of a stable,
// truly safe claim. coverage = covered area / seen area.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "foothold/geometry/pose.h"
#include "foothold/scene/depth_camera.h"
#include "foothold/scene/simulate_scan.h"
#include "foothold/scene/terrain.h"

namespace foothold {

/// One claimed foothold: a rectangular sole where a map says a foot can stand.
struct SoleClaim {
  Pose X_WS;                                                 ///< The sole frame in W.
  Eigen::Vector2d half_extents_m = Eigen::Vector2d::Zero();  ///< (half length, half width), > 0.
  bool stable = false;                                       ///< Whether the map calls it stable.
};

struct TruthEvaluationOptions {
  /// The most the true terrain may rise above the sole (m), >= 0.
  double max_penetration_m = 0.02;
  /// A sample whose gap to the true terrain is at most this (m) supports the sole, > 0.
  double support_tolerance_m = 0.02;
  /// The steepest true support (degrees from up), in (0, 90].
  double max_slope_deg = 35.0;
  /// A seen ground point this close (m) to a truly safe stable sole is covered, >= 0.
  double coverage_distance_m = 0.10;
  /// The sole's sample spacing (m), > 0 (coarser when a side would take over 200 intervals).
  double sample_spacing_m = 0.01;

  /// @throws std::invalid_argument naming the option, its value and the rule it breaks.
  void Validate() const;
};

enum class FootholdVerdict { kSafe, kPenetrates, kUnsupported, kTooSteep };

/// "safe", "penetrates", "unsupported" or "too_steep".
std::string_view ToString(FootholdVerdict verdict);

/// The truth about one claim.
struct FootholdTruth {
  FootholdVerdict verdict = FootholdVerdict::kSafe;
  /// max(-g) over the samples (m): how far the terrain rises into the sole (negative: the sole
  /// is above the terrain everywhere).
  double max_penetration_m = std::numeric_limits<double>::quiet_NaN();
  /// The share of the samples that support the sole (|g| <= support_tolerance_m).
  double support_share = 0.0;
  /// Whether the sole centre lies in the convex hull of the supporting samples.
  bool centre_supported = false;
  /// The angle (rad) between up and the mean true normal of the supporting samples (NaN when
  /// none supports it).
  double true_slope_rad = std::numeric_limits<double>::quiet_NaN();
};

struct TruthEvaluation {
  std::vector<FootholdTruth> footholds;  ///< One per claim, in order.
  std::size_t stable = 0;                ///< Claims marked stable.
  std::size_t stable_safe = 0;           ///< Of those, the truly safe ones.
  /// stable_safe / stable (NaN without stable claims).
  double precision = std::numeric_limits<double>::quiet_NaN();
  double seen_ground_m2 = 0.0;     ///< The seen up-facing ground's area (m^2).
  double covered_ground_m2 = 0.0;  ///< The part of it near a truly safe stable claim (m^2).
  /// covered_ground_m2 / seen_ground_m2 (NaN when nothing up-facing was seen).
  double coverage = std::numeric_limits<double>::quiet_NaN();
  std::size_t seen_ground_pixels = 0;     ///< The seen up-facing ground's pixels.
  std::size_t covered_ground_pixels = 0;  ///< Of those, the covered ones.
};

/// The truth about each claim (the first half of EvaluateFootholds), in order.
/// @throws std::invalid_argument if the options are invalid or a claim's half extents are not
///     > 0.
std::vector<FootholdTruth> JudgeFootholds(const Terrain& terrain,
                                          const std::vector<SoleClaim>& claims,
                                          const TruthEvaluationOptions& options = {});

/// The claims that are stable and truly safe (truths from JudgeFootholds, one per claim).
/// @throws std::invalid_argument if the sizes differ.
std::vector<SoleClaim> SafeStableClaims(const std::vector<SoleClaim>& claims,
                                        const std::vector<FootholdTruth>& truths);

/// The seen up-facing ground of one scan and the part of it near `soles`, each taken as safe
/// (the second half of EvaluateFootholds, on SafeStableClaims).
struct GroundCoverage {
  double seen_m2 = 0.0;
  double covered_m2 = 0.0;
  std::size_t seen_pixels = 0;
  std::size_t covered_pixels = 0;
  /// Per pixel (row-major): 0 not seen up-facing ground, 1 seen, 2 seen and covered.
  std::vector<std::uint8_t> pixels;
};
/// @throws std::invalid_argument as EvaluateFootholds.
GroundCoverage CoverGround(const DepthCamera& camera, const SimulatedScan& scan,
                           const std::vector<SoleClaim>& soles,
                           const TruthEvaluationOptions& options = {});

/// Judges `claims` against `terrain` and the scan `scan` that `camera` made of it (see the file
/// comment). @throws std::invalid_argument if the options are invalid, a claim's half extents
/// are not > 0, or the scan's per-pixel vectors do not match the camera's image size.
TruthEvaluation EvaluateFootholds(const Terrain& terrain, const DepthCamera& camera,
                                  const SimulatedScan& scan, const std::vector<SoleClaim>& claims,
                                  const TruthEvaluationOptions& options = {});

}  // namespace foothold
