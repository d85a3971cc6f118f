// The simulated depth camera: one scan of the built-in terrain, and single ray casts.
#include <benchmark/benchmark.h>

#include "foothold/scene/simulate_scan.h"

namespace foothold {
namespace {

void BM_SimulateDefaultScan(benchmark::State& state) {
  const Terrain terrain = DefaultTerrain();
  DepthCamera camera;
  camera.intrinsics = CameraIntrinsics::Scaled(static_cast<int>(state.range(0)),
                                               static_cast<int>(state.range(0)) * 3 / 4);
  std::uint64_t seed = 1;
  for (auto _ : state) benchmark::DoNotOptimize(SimulateScan(terrain, camera, seed++));
  state.SetItemsProcessed(state.iterations() * camera.intrinsics.width * camera.intrinsics.height);
}
BENCHMARK(BM_SimulateDefaultScan)->Arg(160)->Arg(640)->Unit(benchmark::kMillisecond);

void BM_TerrainRayCast(benchmark::State& state) {
  const Terrain terrain = DefaultTerrain();
  const DepthCamera camera;
  const Ray ray{camera.X_WC.t(),
                camera.X_WC.DirectionToWorld(camera.intrinsics.PixelRay(320, 240))};
  for (auto _ : state) benchmark::DoNotOptimize(terrain.Intersect(ray));
}
BENCHMARK(BM_TerrainRayCast);

}  // namespace
}  // namespace foothold

BENCHMARK_MAIN();
