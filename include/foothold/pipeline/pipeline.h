// The foothold pipeline (paper Sec. I, Fig. 2): one cloud and one foot in, a patch map out.
//
// Stages, in order (each timed in PipelineTimings):
//  1. index:   a NeighborhoodIndex over the cloud (the image window on organized pinhole clouds);
//  2. seeds:   the given points snapped to the cloud, or seed_count spread or salient seeds;
//  3. fit:     at each seed, the neighborhood of radius r, subsampled to at most
//              FitOptions::max_points points, and a patch fitted and validated on them
//              (FitPatch, patch_fit.h; a SeedFit as FitAtSeeds gives, seed_fit.h);
//  4. contact: for each valid patch, its slope against up (too steep: rejected), then the
//              contact of the foot (AnalyzeContact, heading from the options) and its positive
//              residual against the cloud points near the sole, then the score (score.h);
//  5. map:     the footholds inserted into the PatchMap in seed order (one per ground cell).
// Stages 3 and 4 run in parallel over the seeds; each seed's result is written by index and the
// map is filled in seed order, so the result is the same for any thread count, bit for bit.
#pragma once

#include <cstddef>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "foothold/cloud/point_cloud.h"
#include "foothold/contact/contact_analysis.h"
#include "foothold/contact/foot.h"
#include "foothold/contact/footprint_check.h"
#include "foothold/fitting/seed_fit.h"
#include "foothold/map/patch_map.h"
#include "foothold/map/score.h"
#include "foothold/pipeline/gravity.h"
#include "foothold/pipeline/pipeline_options.h"

namespace foothold {

/// What became of one seed.
enum class SeedOutcome {
  kFoothold,   ///< A valid patch with a contact: scored and offered to the map.
  kNoPatch,    ///< The fit produced no patch (FitPatch's kSurfaceFit or kBoundaryFit).
  kRejected,   ///< The patch failed a validation test (PatchFit::rejection says which).
  kTooSteep,   ///< The patch normal is more than max_slope_deg from up.
  kNoContact,  ///< The foot has no contact on the patch (ContactAnalysis::reason says why).
};
/// The number of SeedOutcome values.
inline constexpr std::size_t kSeedOutcomeCount = 5;

/// "foothold", "no_patch", "rejected", "too_steep" or "no_contact".
std::string_view ToString(SeedOutcome outcome);

/// One seed's result.
struct SeedResult {
  SeedFit fit;
  SeedOutcome outcome = SeedOutcome::kNoPatch;
  /// The angle (rad) between the patch normal (= the sole normal) and up; NaN without a patch.
  double slope_rad = std::numeric_limits<double>::quiet_NaN();
  /// The contact analysis (present from kNoContact on); for kFoothold its contact has the
  /// positive residual.
  std::optional<ContactAnalysis> contact;
  /// The score (kFoothold only).
  std::optional<FootholdScore> score;
  /// The sensor's noise sigma(rho) at the seed (m; PipelineOptions::noise_floor_m).
  double noise_sigma_m = 0.0;
  /// The footprint check (kFoothold only): a stable contact stays stable only when no cell is
  /// unseen, supported / cells >= min_support_share and the centre is in the supported hull.
  FootprintCheck footprint;
  /// Index into the map's patches() when this seed's foothold is in the map; absent when it is
  /// not a foothold or a better one took its cell.
  std::optional<std::size_t> map_index;
};

/// Seconds per stage.
struct PipelineTimings {
  double up_s = 0.0;
  double index_s = 0.0;
  double seeds_s = 0.0;
  double fit_s = 0.0;
  double contact_s = 0.0;
  double map_s = 0.0;
  double total_s = 0.0;
};

struct PipelineResult {
  /// The footholds, each with its fit summary, contact analysis (positive residual included),
  /// slope, noise sigma, footprint check and score terms (map_patch.h; its JSON: map_file.h).
  PatchMap map;
  /// One per seed, in seed order.
  std::vector<SeedResult> seeds = {};
  /// The neighborhood radius used (m).
  double radius_m = 0.0;
  /// The up used (cloud frame W) and how it was found (gravity.h).
  UpEstimate up;
  /// The viewpoint the normals point to (m, W).
  Eigen::Vector3d viewpoint_W = Eigen::Vector3d::Zero();
  /// Wall-clock seconds per stage (steady clock).
  PipelineTimings timings = {};
  /// Processor seconds per stage (std::clock: the whole process, every thread), the cost of the
  /// work itself on a loaded machine.
  PipelineTimings cpu_timings = {};
};

/// Progress: `stage` ("fit" or "contact"), seeds done, seeds in all. Called from the worker
/// threads, never two calls at once; it must not throw.
using PipelineProgress =
    std::function<void(std::string_view stage, std::size_t done, std::size_t total)>;

/// Runs the pipeline (see the file comment). A cloud without valid points gives a result without
/// seeds and an empty map.
/// @throws std::invalid_argument if options are invalid (PipelineOptions::Validate) or a given
///     seed point is not finite.
PipelineResult RunPipeline(const PointCloud& cloud, const Foot& foot,
                           const PipelineOptions& options, const PipelineProgress& progress = {});

}  // namespace foothold
