// Closest point / distance to a patch surface, per surface type, over 500 points: the fitting
// residual's inner loop. Reports ns per point (items_per_second is points per second).
//
//   build/benchmarks/distance_benchmark
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "foothold/patch/distance.h"

namespace foothold {
namespace {

constexpr int kPoints = 500;

struct Case {
  SurfaceType surface;
  Eigen::Vector2d k;
  Boundary boundary;
};

Case CaseFor(int index) {
  switch (static_cast<SurfaceType>(index)) {
    case SurfaceType::kPlane:
      return {SurfaceType::kPlane, {0.0, 0.0}, Boundary::Circle(0.1)};
    case SurfaceType::kEllipticParaboloid:
      return {SurfaceType::kEllipticParaboloid, {4.0, 9.0}, Boundary::Ellipse(0.1, 0.08)};
    case SurfaceType::kHyperbolicParaboloid:
      return {SurfaceType::kHyperbolicParaboloid, {5.0, -7.0}, Boundary::Ellipse(0.1, 0.08)};
    case SurfaceType::kCylindricParaboloid:
      return {SurfaceType::kCylindricParaboloid, {0.0, 6.0}, Boundary::Rectangle(0.1, 0.08)};
    case SurfaceType::kCircularParaboloid:
      return {SurfaceType::kCircularParaboloid, {-5.0, -5.0}, Boundary::Circle(0.1)};
    case SurfaceType::kSphere:
      return {SurfaceType::kSphere, {-8.0, -8.0}, Boundary::Circle(0.1)};
    case SurfaceType::kCylinder:
      return {SurfaceType::kCylinder, {0.0, 7.0}, Boundary::Rectangle(0.1, 0.08)};
  }
  return {SurfaceType::kPlane, {0.0, 0.0}, Boundary::Circle(0.1)};
}

// A patch 10 cm across in a general pose, and 500 world points on it with 5 mm of noise: what a
// fitted neighbourhood looks like.
struct Fixture {
  Patch patch;
  std::vector<Eigen::Vector3d> points_W;
};

Fixture MakeFixture(int index) {
  const Case c = CaseFor(index);
  Patch patch(c.surface, c.k, c.boundary,
              Pose(Eigen::Vector3d(0.3, -0.2, 0.5), Eigen::Vector3d(1.0, 2.0, 0.5)));
  std::mt19937 rng(index + 1);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::normal_distribution<double> noise(0.0, 0.005);
  std::vector<Eigen::Vector3d> points;
  while (static_cast<int>(points.size()) < kPoints) {
    const Eigen::Vector2d u(0.1 * unit(rng), 0.1 * unit(rng));
    if (!c.boundary.Contains(u)) continue;
    const Eigen::Vector3d p = patch.SurfacePointWorld(u);
    points.push_back(p + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)));
  }
  return {patch, points};
}

void BM_RmsDistance(benchmark::State& state) {
  const Fixture f = MakeFixture(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    benchmark::DoNotOptimize(RmsDistance(f.patch, f.points_W));
  }
  state.SetLabel(std::string(ToString(f.patch.surface())));
  state.SetItemsProcessed(state.iterations() * kPoints);
  state.counters["ns_per_point"] =
      benchmark::Counter(static_cast<double>(state.iterations() * kPoints),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void BM_ClosestPointOnSurface(benchmark::State& state) {
  const Fixture f = MakeFixture(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    double sum = 0.0;
    for (const Eigen::Vector3d& q : f.points_W) sum += ClosestPointOnSurface(f.patch, q).p_L.z();
    benchmark::DoNotOptimize(sum);
  }
  state.SetLabel(std::string(ToString(f.patch.surface())));
  state.SetItemsProcessed(state.iterations() * kPoints);
  state.counters["ns_per_point"] =
      benchmark::Counter(static_cast<double>(state.iterations() * kPoints),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

BENCHMARK(BM_RmsDistance)->DenseRange(0, 6);
BENCHMARK(BM_ClosestPointOnSurface)->DenseRange(0, 6);

}  // namespace
}  // namespace foothold

BENCHMARK_MAIN();
