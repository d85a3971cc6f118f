// Seeds on a simulated 640x480 depth image: farthest-point spreading and ICRA 2014 saliency.
#include <benchmark/benchmark.h>

#include "../tests/support/depth_camera_sim.h"
#include "foothold/fitting/seeds.h"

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

BENCHMARK(BM_SpreadSeeds)->Arg(100)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SalientSeeds)->Arg(100)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
