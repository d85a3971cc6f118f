// Footstep plans (plan/footstep_planner.h) over the simulated scene (`foothold scene`, seed 1) for
// the default robot (a 0.20 x 0.10 m sole), on one core:
//  - BM_PlanOverMap: over a ready map (RunPipeline with 3000 seeds in 5 cm cells, built once);
//  - BM_PlanOnDemand: over the cloud, fitting patches where the planner wants to step (the
//    FootholdFinder, whose index the robot keeps from its pipeline, built once; its fits and
//    contacts are cached per plan, so each iteration starts cold);
//  - BM_FrameFinder: the finder itself (up and the neighborhood index), for the on-demand
//    plan's cost from a bare frame.
// Walks: "across" from (0.55, -0.25) to (2.2, -0.1) (1.66 m) and "beyond" to (2.4, -0.5)
// (1.87 m), the longest the scene's seen ground allows. Counters: expansions, steps tried, the
// steps of the plan, the source's Find calls (queries), and the share of the time in the source
// (finding footholds: map lookups and contact analyses, or fits and contacts); plan_ms is the
// plan's own time, the Time column adds making the source (its terrain grid). The peer in the same
// run: peer_ms is RunPipeline at its defaults (300 seeds) on the same frame, and per_frame the
// plan's time in such frames.
//
//   ./build/benchmarks/plan_benchmark
//
// Results: benchmarks/README.md.
#include <ctime>
#include <memory>

#include <benchmark/benchmark.h>

#include "foothold/contact/foot_factory.h"
#include "foothold/pipeline/foothold_finder.h"
#include "foothold/pipeline/pipeline.h"
#include "foothold/plan/footstep_planner.h"
#include "foothold/scene/simulate_scan.h"
#include "foothold/scene/terrain.h"

namespace foothold {
namespace {

const PointCloud& SceneCloud() {
  static const PointCloud cloud = SimulateScan(DefaultTerrain(), DepthCamera{}, 1).cloud;
  return cloud;
}

const Foot& Sole() {
  static const std::unique_ptr<Foot> foot = ParseFoot("rect:0.2x0.1");
  return *foot;
}

const PatchMap& DenseMap() {
  static const PatchMap map = [] {
    PipelineOptions options;
    options.seed_count = 3000;
    options.cell_size_m = 0.05;
    return RunPipeline(SceneCloud(), Sole(), options).map;
  }();
  return map;
}

// The peer: one default pipeline frame (processor ms).
double PeerMs() {
  static const double ms = [] {
    double best = 1e9;
    for (int i = 0; i < 5; ++i) {
      const std::clock_t start = std::clock();
      benchmark::DoNotOptimize(RunPipeline(SceneCloud(), Sole(), PipelineOptions{}));
      best = std::min(best, 1e3 * static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC);
    }
    return best;
  }();
  return ms;
}

PlanRequest Walk(int which) {
  PlanRequest r;
  r.start_W = Eigen::Vector3d(0.55, -0.25, 0.0);
  r.start_height_given = true;
  r.goal_W = which == 0 ? Eigen::Vector3d(2.2, -0.1, 0.0) : Eigen::Vector3d(2.4, -0.5, 0.0);
  return r;
}

void Report(benchmark::State& state, const PlanResult& plan, double total_s, double source_s,
            std::size_t runs) {
  state.counters["expansions"] = static_cast<double>(plan.stats.expansions);
  state.counters["steps_tried"] = static_cast<double>(plan.stats.steps_tried);
  state.counters["queries"] = static_cast<double>(plan.stats.source_queries);
  state.counters["steps"] = static_cast<double>(plan.steps.size() - 2);
  state.counters["found"] = plan.status == PlanStatus::kFound;
  state.counters["source_share"] = total_s > 0 ? source_s / total_s : 0.0;
  const double ms = 1e3 * total_s / static_cast<double>(runs);
  state.counters["plan_ms"] = ms;
  state.counters["peer_ms"] = PeerMs();
  state.counters["per_frame"] = ms / PeerMs();
}

void BM_PlanOverMap(benchmark::State& state) {
  const PlanRequest request = Walk(static_cast<int>(state.range(0)));
  PlanResult plan;
  double total = 0, source = 0;
  std::size_t runs = 0;
  for (auto _ : state) {
    const auto map_source = MakeMapFootholdSource(DenseMap(), Sole());
    plan = PlanFootsteps(*map_source, RobotModel{}, request);
    total += plan.stats.time_s;
    source += plan.stats.source_s;
    ++runs;
  }
  Report(state, plan, total, source, runs);
}
BENCHMARK(BM_PlanOverMap)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_PlanOnDemand(benchmark::State& state) {
  const PlanRequest request = Walk(static_cast<int>(state.range(0)));
  static const FootholdFinder finder(SceneCloud(), Sole(), PipelineOptions{});
  PlanResult plan;
  double total = 0, source = 0;
  std::size_t runs = 0;
  for (auto _ : state) {
    const auto cloud_source = MakeCloudFootholdSource(finder);
    plan = PlanFootsteps(*cloud_source, RobotModel{}, request);
    total += plan.stats.time_s;
    source += plan.stats.source_s;
    ++runs;
  }
  Report(state, plan, total, source, runs);
}
BENCHMARK(BM_PlanOnDemand)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_FrameFinder(benchmark::State& state) {
  for (auto _ : state) {
    const FootholdFinder finder(SceneCloud(), Sole(), PipelineOptions{});
    benchmark::DoNotOptimize(finder.radius_m());
  }
}
BENCHMARK(BM_FrameFinder)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace foothold

BENCHMARK_MAIN();
