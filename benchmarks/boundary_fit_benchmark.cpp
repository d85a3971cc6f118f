// FitBoundary and Coverage on 500 evenly spread points (the size of a subsampled patch
// neighborhood), per boundary type, for a plane.
#include <cmath>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "foothold/fitting/boundary_fit.h"
#include "foothold/fitting/coverage.h"

namespace {

const std::vector<Eigen::Vector3d>& Points() {
  static const std::vector<Eigen::Vector3d> points = [] {
    std::mt19937_64 rng(1);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const foothold::Pose X_WL(Eigen::Vector3d(0.3, -0.2, 0.1), Eigen::Vector3d(1, 2, 0.5));
    std::vector<Eigen::Vector3d> p;
    while (p.size() < 500) {
      const Eigen::Vector2d v(0.11 * u(rng), 0.07 * u(rng));
      if (v.x() * v.x() / 0.0121 + v.y() * v.y() / 0.0049 <= 1.0) {
        p.push_back(X_WL.ToWorld(Eigen::Vector3d(v.x(), v.y(), 0.0)));
      }
    }
    return p;
  }();
  return points;
}

const foothold::Pose& PlanePose() {
  static const foothold::Pose X_WL(Eigen::Vector3d(0.3, -0.2, 0.1), Eigen::Vector3d(1, 2, 0.5));
  return X_WL;
}

void BM_FitBoundary(benchmark::State& state) {
  const auto type = static_cast<foothold::BoundaryType>(state.range(0));
  for (auto _ : state) {
    const foothold::BoundaryFit fit =
        foothold::FitBoundary(foothold::SurfaceType::kPlane, Eigen::Vector2d::Zero(), PlanePose(),
                              type, Points(), foothold::kDefaultCoverageProbability);
    benchmark::DoNotOptimize(fit.boundary.parameters().data());
  }
  state.SetLabel(std::string(foothold::ToString(type)));
}

void BM_Coverage(benchmark::State& state) {
  const auto type = static_cast<foothold::BoundaryType>(state.range(0));
  const foothold::BoundaryFit fit =
      foothold::FitBoundary(foothold::SurfaceType::kPlane, Eigen::Vector2d::Zero(), PlanePose(),
                            type, Points(), foothold::kDefaultCoverageProbability);
  const foothold::Patch patch(foothold::SurfaceType::kPlane, Eigen::Vector2d::Zero(), fit.boundary,
                              fit.X_WL);
  double coverage = 0.0;
  for (auto _ : state) {
    coverage = foothold::Coverage(patch, Points());
    benchmark::DoNotOptimize(coverage);
  }
  state.counters["coverage"] = coverage;
  state.SetLabel(std::string(foothold::ToString(type)));
}

BENCHMARK(BM_FitBoundary)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Coverage)->DenseRange(0, 3)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
