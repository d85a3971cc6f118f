// Footprint containment and yaw intervals, per boundary type (the per-patch contact hot path).
//
// Each benchmark cycles through 256 random cases of one boundary type: patch sizes 0.1-0.3 m,
// a 0.08 x 0.05 m (half sizes) sole, and offsets inside the patch (or 0, for the "Centered"
// variants), so that partial, full and empty results all occur.
#include <cmath>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>
#include <Eigen/Core>

#include "foothold/contact/yaw_intervals.h"

namespace foothold {
namespace {

struct Case {
  Boundary boundary;
  Eigen::Vector2d offset;
  double hx;
  double hy;
};

std::vector<Case> MakeCases(BoundaryType type, bool centered) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> size(0.1, 0.3), unit(-1.0, 1.0);
  std::uniform_real_distribution<double> gamma(0.3, M_PI / 2 - 0.3);
  std::vector<Case> cases;
  while (cases.size() < 256) {
    const Boundary b = type == BoundaryType::kCircle    ? Boundary::Circle(size(rng))
                       : type == BoundaryType::kEllipse ? Boundary::Ellipse(size(rng), size(rng))
                       : type == BoundaryType::kRectangle
                           ? Boundary::Rectangle(size(rng), size(rng))
                           : Boundary::Quad(size(rng), size(rng), size(rng), size(rng), gamma(rng));
    Eigen::Vector2d o = Eigen::Vector2d::Zero();
    if (!centered) {
      const auto [lo, hi] = b.BoundingBox();
      o = 0.5 * (lo + hi) + 0.5 * (hi - lo).cwiseProduct(Eigen::Vector2d(unit(rng), unit(rng)));
      if (b.Implicit(o) > 0.0) continue;
    }
    cases.push_back({b, o, 0.08, 0.05});
  }
  return cases;
}

void BM_RectangleYawIntervals(benchmark::State& state, BoundaryType type, bool centered) {
  const std::vector<Case> cases = MakeCases(type, centered);
  std::size_t i = 0, intervals = 0;
  for (auto _ : state) {
    const Case& c = cases[i++ % cases.size()];
    const std::vector<YawInterval> v = RectangleYawIntervals(c.boundary, c.hx, c.hy, c.offset);
    intervals += v.size();
    benchmark::DoNotOptimize(v.data());
  }
  state.counters["intervals/call"] =
      benchmark::Counter(static_cast<double>(intervals) / static_cast<double>(state.iterations()));
}

void BM_RectangleContained(benchmark::State& state, BoundaryType type) {
  const std::vector<Case> cases = MakeCases(type, false);
  std::size_t i = 0;
  for (auto _ : state) {
    const Case& c = cases[i % cases.size()];
    benchmark::DoNotOptimize(
        RectangleContained(c.boundary, c.hx, c.hy, 0.1 * static_cast<double>(i), c.offset));
    ++i;
  }
}

void BM_DiskContained(benchmark::State& state, BoundaryType type) {
  const std::vector<Case> cases = MakeCases(type, false);
  std::size_t i = 0;
  for (auto _ : state) {
    const Case& c = cases[i++ % cases.size()];
    benchmark::DoNotOptimize(DiskContained(c.boundary, c.hy, c.offset));
  }
}

#define FOOTHOLD_PER_TYPE(type, name)                                                    \
  BENCHMARK_CAPTURE(BM_RectangleYawIntervals, name, BoundaryType::type, false);          \
  BENCHMARK_CAPTURE(BM_RectangleYawIntervals, name##Centered, BoundaryType::type, true); \
  BENCHMARK_CAPTURE(BM_RectangleContained, name, BoundaryType::type);                    \
  BENCHMARK_CAPTURE(BM_DiskContained, name, BoundaryType::type)

FOOTHOLD_PER_TYPE(kCircle, Circle);
FOOTHOLD_PER_TYPE(kEllipse, Ellipse);
FOOTHOLD_PER_TYPE(kRectangle, Rectangle);
FOOTHOLD_PER_TYPE(kQuad, Quad);

}  // namespace
}  // namespace foothold

BENCHMARK_MAIN();
