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
    // fit; the seeds are the highest cloud point in the window within the lattice spacing of it,
    // then (when that gives no stable foothold) the one nearest it.
    const double s = options_.snap_radius_m.value_or(0.05);
    const SeedPair& seeds = SeedsNear(g_G, s, height_lo_m, height_hi_m);
    if (!seeds.highest.has_value()) return std::nullopt;
    const double step = options_.yaw_resolution_deg * M_PI / 180.0;
    const long yaw_bin = std::lround(ground_.Yaw(heading_W) / step);
    const auto at = [&](std::size_t seed) -> SeedAnalysis& {
      return Placed(seed, yaw_bin, ground_.Heading(static_cast<double>(yaw_bin) * step));
    };
    SeedAnalysis& first = at(*seeds.highest);
    // The answer is the first seed's foothold, else the second's; with a filter, absent where it
    // turns that foothold down. A pose the filter refuses costs no checks unless the answer
    // hangs on them (the first seed's pose refused, the second's accepted).
    if (MayStand(first)) {
      if (!accept || accept(PoseOf(first))) {
        Check(&first);
        if (first.foothold.has_value()) return first.foothold;
      } else {
        if (!seeds.nearest.has_value()) return std::nullopt;
        SeedAnalysis& second = at(*seeds.nearest);
        if (!MayStand(second) || !accept(PoseOf(second))) return std::nullopt;
        Check(&first);
        if (first.foothold.has_value()) return std::nullopt;
        Check(&second);
        return second.foothold;
      }
    }
    if (!seeds.nearest.has_value()) return std::nullopt;
    SeedAnalysis& second = at(*seeds.nearest);
    if (!MayStand(second) || (accept && !accept(PoseOf(second)))) return std::nullopt;
    Check(&second);
    return second.foothold;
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

  // The analysis of `seed` at `yaw_bin` (cached), placed at `heading_W`: pending when its
  // contact may be stable (the pose is final, so a filter can turn it down before the checks),
  // else final and absent.
  SeedAnalysis& Placed(std::size_t seed, long yaw_bin, const Eigen::Vector3d& heading_W) const {
    const std::int64_t key = static_cast<std::int64_t>(seed) * 1000 + (yaw_bin + 500);
    auto it = contacts_.find(key);
    if (it == contacts_.end()) {
      SeedAnalysis placed;
      const SeedResult& fit = FitAt(seed);
      if (fit.fit.fit.accepted()) {
        placed.pending = fit;
        if (!finder_.PlaceContact(&*placed.pending, heading_W) ||
            !placed.pending->contact->contact->stable) {
          placed.pending.reset();  // no contact, or one that cannot be stable: final, absent
        }
      }
      it = contacts_.emplace(key, std::move(placed)).first;
    }
    return it->second;  // unordered_map keeps references to its elements valid on rehash
  }

  // A pending analysis checked in full (CheckContact): final.
  void Check(SeedAnalysis* a) const {
    if (!a->pending.has_value()) return;
    finder_.CheckContact(&*a->pending);
    a->foothold = FootholdOf(*a->pending);
    a->pending.reset();
  }

  static bool MayStand(const SeedAnalysis& a) {
    return a.pending.has_value() || a.foothold.has_value();
  }
  static const Pose& PoseOf(const SeedAnalysis& a) {
    return a.pending.has_value() ? a.pending->contact->contact->X_WS : a.foothold->X_WS;
  }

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

  // The wish's seeds: the highest point in the height window within s of the lattice point
  // nearest g_G, and the nearest to that lattice point (absent where it is the highest).
  struct SeedPair {
    std::optional<std::size_t> highest;
    std::optional<std::size_t> nearest;
  };

  // The wish's seeds (cached: the actions that differ only in yaw ask the same of one stance).
  const SeedPair& SeedsNear(const Eigen::Vector2d& g_G, double s, double lo_m, double hi_m) const {
    const Eigen::Vector2d cell = (g_G / s).array().round().matrix();
    const SeedKey key{cell.x(), cell.y(), lo_m, hi_m};
    const auto it = seeds_.find(key);
    if (it != seeds_.end()) return it->second;
    SeedPair pair;
    pair.highest = terrain_.HighestIn(cell * s, s, lo_m, hi_m);
    if (pair.highest.has_value()) {
      pair.nearest = terrain_.NearestIn(cell * s, s, lo_m, hi_m);
      if (pair.nearest == pair.highest) pair.nearest.reset();
    }
    return seeds_.emplace(key, pair).first->second;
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
  mutable std::unordered_map<SeedKey, SeedPair, SeedKeyHash> seeds_;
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
