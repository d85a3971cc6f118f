#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <unordered_map>

#include "foothold/common/error.h"
#include "foothold/contact/contact_analysis.h"
#include "foothold/patch/sampling.h"
#include "foothold/plan/foothold_source.h"
#include "plan/height_grid.h"
#include "plan/height_window.h"

namespace foothold {
namespace {

// What the source needs of a map entry beyond its patch: whether the map calls it stable (an
// entry without a contact is not), and its positive residual (NaN when unknown).
struct EntryFacts {
  bool stable = false;
  double positive_residual_m = std::numeric_limits<double>::quiet_NaN();
  bool risky = false;
};

EntryFacts FactsOf(const MapPatch& entry) {
  EntryFacts facts;
  if (!entry.contact.has_value() || !entry.contact->contact.has_value()) return facts;
  const Contact& c = *entry.contact->contact;
  facts.stable = c.stable;
  if (c.residual.has_value()) {
    facts.positive_residual_m = c.residual->rms_m;
    facts.risky = c.residual->risky;
  }
  return facts;
}

class MapFootholdSource final : public FootholdSource {
 public:
  MapFootholdSource(const PatchMap& map, const Foot& foot, const FootholdSourceOptions& options)
      : map_(map),
        foot_(foot),
        options_(options),
        snap_m_(options.snap_radius_m.value_or(map.cell_size_m())),
        ground_(map.ground()),
        terrain_(ground_, TerrainSamples(map, options.terrain_cell_m), options.terrain_cell_m) {
    for (const MapPatch& entry : map.patches()) facts_.push_back(FactsOf(entry));
  }

  const GroundFrame& ground() const override { return ground_; }
  const Foot& foot() const override { return foot_; }

  std::optional<StepFoothold> Find(const Eigen::Vector2d& g_G, double height_lo_m,
                                   double height_hi_m, const Eigen::Vector3d& heading_W,
                                   const SolePoseFilter& accept) const override {
    internal::RequireNoNanWindow(height_lo_m, height_hi_m);
    const double step = options_.yaw_resolution_deg * M_PI / 180.0;
    const long yaw_bin = std::lround(ground_.Yaw(heading_W) / step);
    const Eigen::Vector3d p_W = ground_.Point(g_G, 0.0);
    std::optional<StepFoothold> best;
    double best_value = -std::numeric_limits<double>::infinity();
    for (const std::size_t i : map_.Near(p_W, snap_m_)) {
      const MapPatch& entry = map_.patches()[i];
      const double h = ground_.Height(entry.p_W);
      if (!facts_[i].stable || h < height_lo_m || h > height_hi_m) continue;
      const std::optional<StepFoothold>& f = ContactAt(i, yaw_bin);
      if (!f.has_value()) continue;
      // The map's best-near rule (PatchMap::BestNear) without its heading term: the contact is
      // already at the wanted heading.
      const double d = (map_.Ground(entry.p_W) - map_.Ground(p_W)).norm();
      const double value = f->score * (1.0 - 0.5 * d / snap_m_);
      if (value > best_value) {
        best_value = value;
        best = f;
      }
    }
    if (best.has_value() && accept && !accept(best->X_WS)) return std::nullopt;
    return best;
  }

  std::optional<std::vector<Eigen::Vector3d>> AllFootholds() const override {
    std::vector<Eigen::Vector3d> all;
    for (std::size_t i = 0; i < facts_.size(); ++i) {
      if (facts_[i].stable) all.push_back(map_.patches()[i].p_W);
    }
    return all;
  }

  double MaxHeightAlong(const Eigen::Vector2d& a_G, const Eigen::Vector2d& b_G,
                        double half_width_m) const override {
    return terrain_.MaxAlong(a_G, b_G, half_width_m);
  }

 private:
  static std::vector<Eigen::Vector3f> TerrainSamples(const PatchMap& map, double cell_m) {
    std::vector<Eigen::Vector3f> samples;
    for (const MapPatch& entry : map.patches()) {
      for (const Eigen::Vector3d& p : SampleGrid(entry.patch, cell_m)) {
        samples.push_back(p.cast<float>());
      }
    }
    return samples;
  }

  // The contact on entry i at yaw bin `bin` (cached): stable and contained, or absent.
  const std::optional<StepFoothold>& ContactAt(std::size_t i, long bin) const {
    const std::int64_t key = static_cast<std::int64_t>(i) * 100000 + (bin + 50000);
    const auto it = contacts_.find(key);
    if (it != contacts_.end()) return it->second;
    const MapPatch& entry = map_.patches()[i];
    ContactQuery query;
    query.heading_W =
        ground_.Heading(static_cast<double>(bin) * options_.yaw_resolution_deg * M_PI / 180.0);
    const ContactAnalysis analysis = AnalyzeContact(entry.patch, foot_, query);
    std::optional<StepFoothold> f;
    // The bump height of the pipeline's footprint check at this entry's noise.
    const double bump_m =
        std::max(kLeastBump_m, options_.bump_sigmas * entry.noise_sigma_m.value_or(0.0));
    if (analysis.contained && analysis.contact.has_value() && analysis.contact->stable &&
        FootprintClear(analysis.contact->X_WS, bump_m)) {
      const Contact& c = *analysis.contact;
      f = StepFoothold{
          entry.patch,     c.X_WS,      c.set.type, c.points_W, facts_[i].positive_residual_m,
          facts_[i].risky, entry.score, i};
    }
    return contacts_.emplace(key, std::move(f)).first->second;
  }

  // Whether no surface of the map rises more than bump_m above the sole at X_WS inside its
  // footprint (tested on the highest sample of each terrain cell). The map's own positive
  // residual and footprint checks were made at the map's yaw; a sole turned to another yaw covers
  // other ground (a rock beside the patch), which the map's patches, sampled on the terrain grid,
  // still show. Neighbouring patches of one noisy floor differ by about the noise, so the
  // tolerance follows it as the pipeline's bump height does (a fixed 1 cm turned down most of a
  // dense map's soles on far ground: on the scene's dense map the walk across took 914
  // expansions and 13 steps, with the noise's tolerance 72 and 10).
  bool FootprintClear(const Pose& X_WS, double bump_m) const {
    bool clear = true;
    terrain_.ForEachCellTop(ground_.Ground(X_WS.t()), foot_.FootprintRadius(),
                            [&](const Eigen::Vector2d& g, double h) {
                              if (!clear) return;
                              const Eigen::Vector3d p_S = X_WS.ToLocal(ground_.Point(g, h));
                              if (p_S.z() > bump_m && foot_.InFootprint(p_S.head<2>())) {
                                clear = false;
                              }
                            });
    return clear;
  }

  // 1 cm: the pipeline's least bump height (PipelineOptions::bump_sigmas).
  static constexpr double kLeastBump_m = 0.01;

  const PatchMap& map_;
  const Foot& foot_;
  FootholdSourceOptions options_;
  double snap_m_;
  GroundFrame ground_;
  internal::HeightGrid terrain_;
  std::vector<EntryFacts> facts_;
  mutable std::unordered_map<std::int64_t, std::optional<StepFoothold>> contacts_;
};

}  // namespace

void FootholdSourceOptions::Validate() const {
  if (snap_radius_m.has_value()) {
    RequireValue(std::isfinite(*snap_radius_m) && *snap_radius_m > 0.0, "snap_radius_m",
                 *snap_radius_m, "must be a finite length > 0 (m)");
  }
  RequireValue(
      std::isfinite(yaw_resolution_deg) && yaw_resolution_deg > 0.0 && yaw_resolution_deg <= 90.0,
      "yaw_resolution_deg", yaw_resolution_deg, "must be in (0, 90] (degrees)");
  RequireValue(std::isfinite(terrain_cell_m) && terrain_cell_m > 0.0, "terrain_cell_m",
               terrain_cell_m, "must be a finite length > 0 (m)");
  RequireValue(std::isfinite(bump_sigmas) && bump_sigmas >= 0.0, "bump_sigmas", bump_sigmas,
               "must be finite and >= 0");
}

std::unique_ptr<FootholdSource> MakeMapFootholdSource(const PatchMap& map, const Foot& foot,
                                                      const FootholdSourceOptions& options) {
  options.Validate();
  return std::make_unique<MapFootholdSource>(map, foot, options);
}

}  // namespace foothold
