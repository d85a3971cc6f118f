// The whole per-frame pipeline (RunPipeline: index, seeds, fits, contacts, map) on one core, on
// an organized 640 x 480 cloud: the simulated scene (`foothold scene`) and a real one
// (region_growing_rgb_tutorial.pcd, an OpenNI camera-frame cloud of a floor, read from
// $FOOTHOLD_REAL_DATA, default ../shared/data/real), at 100 and 300 seeds with the defaults (up
// found from the cloud, ground seeds), for a 0.20 x 0.10 m sole. The counters are the mean
// milliseconds of each stage and the footholds
// found (processor time, std::clock: on a loaded machine the wall clock also counts waiting);
// peer_ms is the peer, a nanoflann k-d tree of the same frame built after each one, and per_peer
// the frame's time in peer builds; BM_PipelineMaxPoints varies FitOptions::max_points at 300 seeds
// on the scene.
//
//   ./build/benchmarks/pipeline_benchmark [--benchmark_filter=...]
//
// Results: benchmarks/README.md.
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include <benchmark/benchmark.h>

#include "foothold/contact/foot_factory.h"
#include "foothold/fitting/neighborhood.h"
#include "foothold/io/cloud_io.h"
#include "foothold/pipeline/pipeline.h"
#include "foothold/scene/simulate_scan.h"
#include "foothold/scene/terrain.h"

namespace foothold {
namespace {

const PointCloud& SceneCloud() {
  static const PointCloud cloud = [] {
    DepthCamera camera;
    return SimulateScan(DefaultTerrain(), camera, 1).cloud;
  }();
  return cloud;
}

// The real cloud, or an empty one when it is missing.
const PointCloud& RealCloud() {
  static const PointCloud cloud = [] {
    const char* env = std::getenv("FOOTHOLD_REAL_DATA");
    const std::filesystem::path path =
        std::filesystem::path(env != nullptr ? env : "../shared/data/real") /
        "region_growing_rgb_tutorial.pcd";
    return std::filesystem::exists(path) ? ReadCloud(path) : PointCloud{};
  }();
  return cloud;
}

// Processor seconds of `f()`.
template <typename F>
double CpuSeconds(F&& f) {
  const std::clock_t start = std::clock();
  f();
  return static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
}

// Each iteration runs one frame and then the peer: a nanoflann k-d tree built over the same
// cloud (NeighborhoodSearch::kKdTree, what an unorganized pipeline starts with). This VM's speed
// drifts by ~30% with its host's load, within a run too; the frame's cost in peer builds
// (`per_peer`), taken side by side in every iteration, does not.
void RunFrames(benchmark::State& state, const PointCloud& cloud, const PipelineOptions& options) {
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.20x0.10");
  PipelineTimings sum;  // processor seconds (one thread: the stage's own cost)
  double frame_s = 0.0;
  double peer_s = 0.0;
  std::size_t footholds = 0;
  for (auto _ : state) {
    std::optional<PipelineResult> frame;
    frame_s += CpuSeconds([&] { frame.emplace(RunPipeline(cloud, *foot, options)); });
    const PipelineResult& result = *frame;
    benchmark::DoNotOptimize(result.map.patches().data());
    state.PauseTiming();
    peer_s += CpuSeconds([&] {
      const NeighborhoodIndex peer(cloud, NeighborhoodSearch::kKdTree);
      benchmark::DoNotOptimize(peer.valid_count());
    });
    state.ResumeTiming();
    sum.up_s += result.cpu_timings.up_s;
    sum.index_s += result.cpu_timings.index_s;
    sum.seeds_s += result.cpu_timings.seeds_s;
    sum.fit_s += result.cpu_timings.fit_s;
    sum.contact_s += result.cpu_timings.contact_s;
    sum.map_s += result.cpu_timings.map_s;
    footholds = result.map.patches().size();
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["up_ms"] = 1e3 * sum.up_s / n;
  state.counters["index_ms"] = 1e3 * sum.index_s / n;
  state.counters["seeds_ms"] = 1e3 * sum.seeds_s / n;
  state.counters["fit_ms"] = 1e3 * sum.fit_s / n;
  state.counters["contact_ms"] = 1e3 * sum.contact_s / n;
  state.counters["map_ms"] = 1e3 * sum.map_s / n;
  state.counters["footholds"] = static_cast<double>(footholds);
  state.counters["peer_ms"] = 1e3 * peer_s / n;
  state.counters["per_peer"] = frame_s / peer_s;
  state.counters["fps"] = benchmark::Counter(n, benchmark::Counter::kIsRate);
}

// Arg 0: 0 the scene, 1 the real cloud; arg 1: seeds.
void BM_Pipeline(benchmark::State& state) {
  const bool real = state.range(0) == 1;
  const PointCloud& cloud = real ? RealCloud() : SceneCloud();
  if (cloud.points.empty()) {
    state.SkipWithError("real data missing: set FOOTHOLD_REAL_DATA");
    return;
  }
  PipelineOptions options;
  options.seed_count = static_cast<std::size_t>(state.range(1));
  options.threads = 1;
  RunFrames(state, cloud, options);
}
BENCHMARK(BM_Pipeline)
    ->ArgNames({"real", "seeds"})
    ->Args({0, 100})
    ->Args({0, 300})
    ->Args({1, 100})
    ->Args({1, 300})
    ->Unit(benchmark::kMillisecond);

void BM_PipelineMaxPoints(benchmark::State& state) {
  PipelineOptions options;
  options.seed_count = 300;
  options.threads = 1;
  options.fit.max_points = static_cast<int>(state.range(0));
  RunFrames(state, SceneCloud(), options);
}
BENCHMARK(BM_PipelineMaxPoints)
    ->ArgName("max_points")
    ->Arg(0)
    ->Arg(128)
    ->Arg(256)
    ->Arg(512)
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace foothold

BENCHMARK_MAIN();
