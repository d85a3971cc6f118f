// Where the footstep planner finds its footholds (footstep_planner.h): a ready patch map, or a
// cloud fitted on demand at the places the planner wants to step (the paper's seeds at predicted
// foot locations). Both speak in the ground frame G of up (ground_frame.h).
#pragma once

#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "foothold/contact/contact_set.h"
#include "foothold/contact/foot.h"
#include "foothold/geometry/pose.h"
#include "foothold/map/ground_frame.h"
#include "foothold/map/patch_map.h"
#include "foothold/patch/patch.h"
#include "foothold/pipeline/foothold_finder.h"

namespace foothold {

/// A place a sole can stand: a stable contact of the foot on an environment patch.
struct StepFoothold {
  Patch patch;
  /// The sole frame S in W: its origin the sole centre, x the foot's heading, z the sole normal.
  Pose X_WS;
  ContactType type = ContactType::kSurface;
  /// The contact points in W (m).
  std::vector<Eigen::Vector3d> points_W;
  /// The positive residual (m): RMS height of the cloud points above the sole (NaN unknown).
  double positive_residual_m = 0.0;
  bool risky = false;
  /// The foothold's score (score.h), in [0, 1] for the pipeline's scores.
  double score = 0.0;
  /// The map entry it stands on (a map source), or absent (a cloud source).
  std::optional<std::size_t> map_index;
};

/// A test on a foothold's sole pose X_WS that a caller of FootholdSource::Find can give, so
/// that a foothold it would turn down anyway (the planner's step limits) is not checked in
/// full: an empty filter accepts every pose.
using SolePoseFilter = std::function<bool(const Pose& X_WS)>;

/// The footholds and terrain heights a plan may use.
class FootholdSource {
 public:
  virtual ~FootholdSource() = default;
  /// The ground frame (up and the basis of ground coordinates).
  virtual const GroundFrame& ground() const = 0;
  /// The foot every foothold is for.
  virtual const Foot& foot() const = 0;
  /// The best stable foothold for a sole centred near the ground point g_G (m) whose height
  /// along up is in [height_lo_m, height_hi_m], its heading (the sole's x axis) the valid one
  /// nearest heading_W. Absent: none. With a filter, the same foothold where accept(its X_WS)
  /// is true and absent where it is false (a source may test the pose before its costly checks,
  /// so accept may also see poses of footholds that are not stable, and may see a pose more
  /// than once: it must answer the same for the same pose).
  /// @throws std::invalid_argument if a height bound is NaN (infinite bounds are open ends).
  virtual std::optional<StepFoothold> Find(const Eigen::Vector2d& g_G, double height_lo_m,
                                           double height_hi_m, const Eigen::Vector3d& heading_W,
                                           const SolePoseFilter& accept = {}) const = 0;
  /// The highest terrain known (height along up, m) within half_width_m of the ground segment
  /// [a_G, b_G]; -infinity where nothing is known.
  virtual double MaxHeightAlong(const Eigen::Vector2d& a_G, const Eigen::Vector2d& b_G,
                                double half_width_m) const = 0;
  /// Where every stable foothold of the source lies (m, W), when the source knows them all
  /// beforehand (a map); absent otherwise (a cloud fitted on demand). The planner uses them to
  /// refuse a goal that no chain of footholds reaches without searching.
  virtual std::optional<std::vector<Eigen::Vector3d>> AllFootholds() const { return std::nullopt; }
};

/// Options of the sources.
struct FootholdSourceOptions {
  /// How far a foothold may lie from the wanted ground point (m), > 0: a map source takes the
  /// best map entry within it (absent: the map's cell size, since a map holds one foothold per
  /// cell); a cloud source fits at the wanted point snapped to a lattice of this spacing, so that
  /// nearby wishes share one fit (absent: 0.05 m, a quarter of the default sole's length).
  std::optional<double> snap_radius_m;
  /// Wanted headings are rounded to this (degrees, > 0) before the contact is analysed, so that
  /// nearby wishes share one analysis.
  double yaw_resolution_deg = 2.5;
  /// The terrain heights for the swing check are kept in ground cells of this side (m), > 0.
  double terrain_cell_m = 0.02;
  /// A map source turns down a sole turned to a new yaw when a map surface rises more than
  /// max(1 cm, bump_sigmas x the entry's noise sigma) above it inside its footprint (the
  /// pipeline's bump height, PipelineOptions::bump_sigmas; an entry without a noise sigma: 1 cm).
  /// Finite, >= 0.
  double bump_sigmas = 4.0;
  /// @throws std::invalid_argument naming the option, its value and the rule.
  void Validate() const;
};

/// Footholds of a patch map: the stable entries within snap_radius_m of the wanted point, each
/// contact analysed again at the wanted heading (AnalyzeContact on the entry's patch: the contact
/// pose, points and type at that yaw; it must be contained and stable). The positive residual and
/// the footprint checks are the map's, made at the map's yaw (a map holds no cloud); a sole
/// turned to another yaw must also have no map surface more than the bump height (max(1 cm,
/// bump_sigmas x the entry's noise sigma)) above it inside its
/// footprint (the map's patches, stable or not, sampled on the terrain grid). Terrain heights:
/// those samples (terrain the map does not hold is unknown). `map` and `foot` are referenced: they
/// must outlive the source. Contacts are cached (the source is not safe to call from several
/// threads at once).
/// @throws std::invalid_argument if options are invalid.
std::unique_ptr<FootholdSource> MakeMapFootholdSource(const PatchMap& map, const Foot& foot,
                                                      const FootholdSourceOptions& options = {});

/// Footholds fitted on demand: at the wanted point, the highest cloud point within the height
/// window near the snapped point seeds FootholdFinder::At (the pipeline's fit, validation,
/// contact at the wanted heading, positive residual, footprint check and score); a foothold
/// must be stable. When that seed gives none, the window's point nearest the snapped point
/// seeds a second try (the highest point near a wish is often a bump's top, whose neighborhood
/// fails where its surroundings would not). A filter given to Find sees each contact's pose
/// between FootholdFinder::PlaceContact and CheckContact, so a pose it turns down costs no
/// positive residual or footprint check (but for the first seed's when the answer hangs on
/// whether it stands). Terrain heights: the cloud's points on the terrain grid. `finder`
/// is referenced: it must outlive the source. Fits and contacts are cached (the source is not safe
/// to call from several threads at once).
/// @throws std::invalid_argument if options are invalid.
std::unique_ptr<FootholdSource> MakeCloudFootholdSource(const FootholdFinder& finder,
                                                        const FootholdSourceOptions& options = {});

}  // namespace foothold
