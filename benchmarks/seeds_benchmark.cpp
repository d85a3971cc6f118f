// Seeds on a simulated 640x480 depth image: farthest-point spreading and ICRA 2014 saliency.
#include <benchmark/benchmark.h>

#include "../tests/support/depth_camera_sim.h"
#include "foothold/fitting/seeds.h"
#include "foothold/scene/simulate_scan.h"
#include "foothold/scene/terrain.h"

namespace {

const foothold::PointCloud& Cloud() {
  static const foothold::PointCloud cloud = foothold::test::RenderDepth(
      foothold::test::SimCamera{}, foothold::test::DefaultScene(), 0.05, 0.002, 1);
  return cloud;
}

void BM_SpreadSeeds(benchmark::State& state) {
  for (auto _ : state) {
    const std::vector<std::size_t> seeds =
        foothold::SpreadSeeds(Cloud(), static_cast<std::size_t>(state.range(0)), 1);
    benchmark::DoNotOptimize(seeds.data());
  }
}

void BM_SalientSeeds(benchmark::State& state) {
  const foothold::NeighborhoodIndex index(Cloud());
  foothold::SalientSeedOptions options;
  options.gravity = -foothold::test::DefaultScene().planes[0].n;
  options.max_seeds = static_cast<std::size_t>(state.range(0));
  std::size_t found = 0;
  for (auto _ : state) {
    const std::vector<std::size_t> seeds = foothold::SalientSeeds(Cloud(), index, options);
    found = seeds.size();
    benchmark::DoNotOptimize(seeds.data());
  }
  state.counters["seeds"] = static_cast<double>(found);
}

// The pipeline's default seeds and its salient seeds on the built-in scene's 640 x 480 frame at
// the pipeline's cells (the 0.123 m radius of a 0.20 x 0.10 m sole; the salient normal radius
// 0.11 m), 300 seeds: the salient ones should cost at most twice the ground ones.
const foothold::PointCloud& Scene() {
  static const foothold::PointCloud cloud = [] {
    foothold::DepthCamera camera;
    return foothold::SimulateScan(foothold::DefaultTerrain(), camera, 1).cloud;
  }();
  return cloud;
}

void BM_GroundSeeds(benchmark::State& state) {
  foothold::GroundSeedOptions options;
  options.cell_size_m = 0.123;
  options.viewpoint_W = Scene().sensor_origin;
  options.count = static_cast<std::size_t>(state.range(0));
  std::size_t found = 0;
  for (auto _ : state) {
    const std::vector<Eigen::Vector3d> seeds = foothold::GroundSeeds(Scene(), options);
    found = seeds.size();
    benchmark::DoNotOptimize(seeds.data());
  }
  state.counters["seeds"] = static_cast<double>(found);
}

void BM_SalientCellSeeds(benchmark::State& state) {
  foothold::SalientSeedOptions options;
  options.max_seeds = static_cast<std::size_t>(state.range(0));
  std::size_t found = 0;
  for (auto _ : state) {
    const std::vector<Eigen::Vector3d> seeds =
        foothold::SalientCellSeeds(Scene(), options, Scene().sensor_origin);
    found = seeds.size();
    benchmark::DoNotOptimize(seeds.data());
  }
  state.counters["seeds"] = static_cast<double>(found);
}

BENCHMARK(BM_SpreadSeeds)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_GroundSeeds)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SalientCellSeeds)->Arg(300)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SalientSeeds)->Arg(100)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
