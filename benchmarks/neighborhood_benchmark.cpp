// Radius neighborhoods on a simulated 640x480 depth image (radius 0.11 m): the k-d tree against
// the image-window search, per query and per index build.
#include <cmath>
#include <random>
#include <vector>

#include <benchmark/benchmark.h>

#include "../tests/support/depth_camera_sim.h"
#include "foothold/fitting/neighborhood.h"

namespace {

constexpr double kRadius = 0.11;

const foothold::PointCloud& Cloud() {
  static const foothold::PointCloud cloud = foothold::test::RenderDepth(
      foothold::test::SimCamera{}, foothold::test::DefaultScene(), 0.05, 0.002, 1);
  return cloud;
}

// 256 seeds on valid pixels, the same for every method.
const std::vector<Eigen::Vector3d>& Seeds() {
  static const std::vector<Eigen::Vector3d> seeds = [] {
    std::vector<Eigen::Vector3d> out;
    std::mt19937_64 rng(3);
    std::uniform_int_distribution<std::size_t> pick(0, Cloud().points.size() - 1);
    while (out.size() < 256) {
      const Eigen::Vector3f& p = Cloud().points[pick(rng)];
      if (std::isfinite(p.x())) out.push_back(p.cast<double>());
    }
    return out;
  }();
  return seeds;
}

void Query(benchmark::State& state, foothold::NeighborhoodSearch method) {
  const foothold::NeighborhoodIndex index(Cloud(), method);
  std::vector<std::size_t> out;
  std::size_t k = 0;
  std::size_t found = 0;
  for (auto _ : state) {
    index.Radius(Seeds()[k++ % Seeds().size()], kRadius, &out);
    found += out.size();
    benchmark::DoNotOptimize(out.data());
  }
  state.counters["points_per_query"] =
      benchmark::Counter(static_cast<double>(found), benchmark::Counter::kAvgIterations);
}

void BM_RadiusKdTree(benchmark::State& state) {
  Query(state, foothold::NeighborhoodSearch::kKdTree);
}
void BM_RadiusImageWindow(benchmark::State& state) {
  Query(state, foothold::NeighborhoodSearch::kImageWindow);
}

void Build(benchmark::State& state, foothold::NeighborhoodSearch method) {
  for (auto _ : state) {
    foothold::NeighborhoodIndex index(Cloud(), method);
    benchmark::DoNotOptimize(&index);
  }
}

void BM_BuildKdTree(benchmark::State& state) {
  Build(state, foothold::NeighborhoodSearch::kKdTree);
}
void BM_BuildImageWindow(benchmark::State& state) {
  Build(state, foothold::NeighborhoodSearch::kImageWindow);
}

BENCHMARK(BM_RadiusKdTree)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RadiusImageWindow)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_BuildKdTree)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BuildImageWindow)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
