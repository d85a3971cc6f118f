#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <unordered_map>

#include "foothold/common/error.h"
#include "foothold/plan/foothold_source.h"
#include "plan/height_grid.h"
#include "plan/height_window.h"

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
                                   double height_hi_m, const Eigen::Vector3d& heading_W,
                                   const SolePoseFilter& accept) const override {
    internal::RequireNoNanWindow(height_lo_m, height_hi_m);
    // The wanted point snapped to the lattice of snap_radius_m, so that nearby wishes share a
    // fit; the seed is the highest cloud point in the window within the lattice spacing of it.
    const double s = options_.snap_radius_m.value_or(0.05);
    const std::optional<std::size_t> seed = SeedNear(g_G, s, height_lo_m, height_hi_m);
    if (!seed.has_value()) return std::nullopt;
    const double step = options_.yaw_resolution_deg * M_PI / 180.0;
    const long yaw_bin = std::lround(ground_.Yaw(heading_W) / step);
    const std::int64_t key = static_cast<std::int64_t>(*seed) * 1000 + (yaw_bin + 500);
    auto it = contacts_.find(key);
    if (it == contacts_.end()) {
      // Placed, not yet checked: the pose is final, so a filter can turn it down first.
      SeedAnalysis placed;
      const SeedResult& fit = FitAt(*seed);
      if (fit.fit.fit.accepted()) {
        placed.pending = fit;
        if (!finder_.PlaceContact(&*placed.pending,
                                  ground_.Heading(static_cast<double>(yaw_bin) * step)) ||
            !placed.pending->contact->contact->stable) {
          placed.pending.reset();  // no contact, or one that cannot be stable: final, absent
        }
      }
      it = contacts_.emplace(key, std::move(placed)).first;
    }
    SeedAnalysis& a = it->second;
    if (a.pending.has_value()) {
      if (accept && !accept(a.pending->contact->contact->X_WS)) return std::nullopt;
      finder_.CheckContact(&*a.pending);
      a.foothold = FootholdOf(*a.pending);
      a.pending.reset();
    }
    if (a.foothold.has_value() && accept && !accept(a.foothold->X_WS)) return std::nullopt;
    return a.foothold;
  }

  double MaxHeightAlong(const Eigen::Vector2d& a_G, const Eigen::Vector2d& b_G,
                        double half_width_m) const override {
    return terrain_.MaxAlong(a_G, b_G, half_width_m);
  }

 private:
  // One seed's contact at one yaw: placed and waiting for its checks (`pending`), or checked
  // (`foothold`, absent when it is not a stable foothold).
  struct SeedAnalysis {
    std::optional<SeedResult> pending;
    std::optional<StepFoothold> foothold;
  };

  static std::optional<StepFoothold> FootholdOf(const SeedResult& r) {
    if (r.outcome != SeedOutcome::kFoothold || !r.contact->contact->stable) return std::nullopt;
    const Contact& c = *r.contact->contact;
    return StepFoothold{*r.fit.fit.patch,
                        c.X_WS,
                        c.set.type,
                        c.points_W,
                        c.residual.has_value() ? c.residual->rms_m : 0.0,
                        c.residual.has_value() && c.residual->risky,
                        r.score->score,
                        std::nullopt};
  }

  // The wish's seed: the highest point in the height window within s of the lattice point
  // nearest g_G (cached: the actions that differ only in yaw ask the same of one stance).
  std::optional<std::size_t> SeedNear(const Eigen::Vector2d& g_G, double s, double lo_m,
                                      double hi_m) const {
    const Eigen::Vector2d cell = (g_G / s).array().round().matrix();
    const SeedKey key{cell.x(), cell.y(), lo_m, hi_m};
    const auto it = seeds_.find(key);
    if (it != seeds_.end()) return it->second;
    return seeds_.emplace(key, terrain_.HighestIn(cell * s, s, lo_m, hi_m)).first->second;
  }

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
  struct SeedKey {
    double i, j, lo_m, hi_m;  // the lattice point's coordinates (integers) and the window
    bool operator==(const SeedKey&) const = default;
  };
  struct SeedKeyHash {
    std::size_t operator()(const SeedKey& k) const {
      std::size_t h = 0;
      for (const double v : {k.i, k.j, k.lo_m, k.hi_m}) {
        h = (h ^ std::hash<double>{}(v)) * 0x100000001b3ULL;
      }
      return h;
    }
  };
  mutable std::unordered_map<SeedKey, std::optional<std::size_t>, SeedKeyHash> seeds_;
  mutable std::unordered_map<std::size_t, SeedResult> fits_;
  mutable std::unordered_map<std::int64_t, SeedAnalysis> contacts_;
};

}  // namespace

std::unique_ptr<FootholdSource> MakeCloudFootholdSource(const FootholdFinder& finder,
                                                        const FootholdSourceOptions& options) {
  options.Validate();
  return std::make_unique<CloudFootholdSource>(finder, options);
}

}  // namespace foothold
