#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <unordered_map>

#include "foothold/common/error.h"
#include "foothold/plan/foothold_source.h"
#include "plan/height_grid.h"

namespace foothold {
namespace {

class CloudFootholdSource final : public FootholdSource {
 public:
  CloudFootholdSource(const FootholdFinder& finder, const FootholdSourceOptions& options)
      : finder_(finder),
        options_(options),
        ground_(finder.up().up_W),
        terrain_(ground_, finder.cloud().points, options.terrain_cell_m) {}

  const GroundFrame& ground() const override { return ground_; }
  const Foot& foot() const override { return finder_.foot(); }

  std::optional<StepFoothold> Find(const Eigen::Vector2d& g_G, double height_lo_m,
                                   double height_hi_m,
                                   const Eigen::Vector3d& heading_W) const override {
    // The wanted point snapped to the lattice of snap_radius_m, so that nearby wishes share a
    // fit; the seed is the highest cloud point in the window within the lattice spacing of it.
    const double s = options_.snap_radius_m.value_or(0.05);
    const Eigen::Vector2d q_G = (g_G / s).array().round().matrix() * s;
    const std::optional<std::size_t> seed = terrain_.HighestIn(q_G, s, height_lo_m, height_hi_m);
    if (!seed.has_value()) return std::nullopt;
    const double step = options_.yaw_resolution_deg * M_PI / 180.0;
    const long yaw_bin = std::lround(ground_.Yaw(heading_W) / step);
    const std::int64_t key = static_cast<std::int64_t>(*seed) * 1000 + (yaw_bin + 500);
    const auto it = contacts_.find(key);
    if (it != contacts_.end()) return it->second;
    const SeedResult& fit = FitAt(*seed);
    std::optional<StepFoothold> f;
    if (fit.fit.fit.accepted()) {
      SeedResult seed_result = fit;
      finder_.Analyze(&seed_result, ground_.Heading(static_cast<double>(yaw_bin) * step));
      if (seed_result.outcome == SeedOutcome::kFoothold && seed_result.contact->contact->stable) {
        const Contact& c = *seed_result.contact->contact;
        f = StepFoothold{*seed_result.fit.fit.patch,
                         c.X_WS,
                         c.set.type,
                         c.points_W,
                         c.residual.has_value() ? c.residual->rms_m : 0.0,
                         c.residual.has_value() && c.residual->risky,
                         seed_result.score->score,
                         std::nullopt};
      }
    }
    return contacts_.emplace(key, std::move(f)).first->second;
  }

  double MaxHeightAlong(const Eigen::Vector2d& a_G, const Eigen::Vector2d& b_G,
                        double half_width_m) const override {
    return terrain_.MaxAlong(a_G, b_G, half_width_m);
  }

 private:
  // The fit at cloud point `index` (cached).
  const SeedResult& FitAt(std::size_t index) const {
    const auto it = fits_.find(index);
    if (it != fits_.end()) return it->second;
    return fits_.emplace(index, finder_.Fit(finder_.cloud().points[index].cast<double>()))
        .first->second;
  }

  const FootholdFinder& finder_;
  FootholdSourceOptions options_;
  GroundFrame ground_;
  internal::HeightGrid terrain_;
  mutable std::unordered_map<std::size_t, SeedResult> fits_;
  mutable std::unordered_map<std::int64_t, std::optional<StepFoothold>> contacts_;
};

}  // namespace

std::unique_ptr<FootholdSource> MakeCloudFootholdSource(const FootholdFinder& finder,
                                                        const FootholdSourceOptions& options) {
  options.Validate();
  return std::make_unique<CloudFootholdSource>(finder, options);
}

}  // namespace foothold
