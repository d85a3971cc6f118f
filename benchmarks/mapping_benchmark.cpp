// The multi-frame mapper (mapping/mapper.h) on the simulated walk (scene/walk.h: 20 frames of
// 640 x 480, each in its sensor frame with its pose), on one core:
//  - BM_MapWalk: a fresh Mapper fed the 20 frames (each a map update: the cloud moved into the
//    world, the pipeline's 300 seeds, the fusion). Items are frames, so items_per_second is
//    the map updates per second (the goal: >= 20). Counters: fusion_share and transform_share,
//    the parts of an update the mapper adds to the pipeline; footholds, the map's size at the end.
//  - BM_PipelineWalk: the peer in the same run, RunPipeline alone on the same 20 frames
//    already in the world (what a single-frame user pays), so the mapper's overhead is the ratio
//    of the two.
//
//   ./build/benchmarks/mapping_benchmark
//
// Results: benchmarks/README.md.
#include <memory>
#include <vector>

#include <benchmark/benchmark.h>

#include "foothold/cloud/transform_cloud.h"
#include "foothold/contact/foot_factory.h"
#include "foothold/mapping/mapper.h"
#include "foothold/pipeline/pipeline.h"
#include "foothold/scene/walk.h"

namespace foothold {
namespace {

struct Frames {
  std::vector<PointCloud> sensor;  // each frame in its camera frame
  std::vector<PointCloud> world;   // the same frames as the scan gives them, in W
  std::vector<Pose> poses;
};

const Frames& Walk() {
  static const Frames frames = [] {
    Frames f;
    WalkTruth truth;
    truth.terrain = DefaultTerrain();
    for (const Pose& X_WC : WalkCameraPoses(WalkOptions{})) {
      DepthCamera camera;
      camera.X_WC = X_WC;
      truth.cameras.push_back(camera);
      truth.seeds.push_back(truth.seeds.size() + 1);
    }
    for (SimulatedScan& scan : SimulateWalk(truth)) {
      const Pose& X_WC = truth.cameras[f.poses.size()].X_WC;
      PointCloud sensor = TransformCloud(scan.cloud, X_WC.Inverse());
      sensor.has_viewpoint = false;
      f.sensor.push_back(std::move(sensor));
      f.world.push_back(std::move(scan.cloud));
      f.poses.push_back(X_WC);
    }
    return f;
  }();
  return frames;
}

const Foot& Sole() {
  static const std::unique_ptr<Foot> foot = ParseFoot("rect:0.2x0.1");
  return *foot;
}

void BM_MapWalk(benchmark::State& state) {
  const Frames& walk = Walk();
  double fusion_s = 0.0, transform_s = 0.0, total_s = 0.0;
  std::size_t footholds = 0;
  for (auto _ : state) {
    Mapper mapper(Sole(), MapperOptions{});
    for (std::size_t i = 0; i < walk.sensor.size(); ++i) {
      const MapUpdate u = mapper.Add(walk.sensor[i], walk.poses[i]);
      fusion_s += u.fusion_s;
      transform_s += u.transform_s;
      total_s += u.fusion_s + u.transform_s + u.pipeline_timings.total_s;
    }
    footholds = mapper.map().patches().size();
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(walk.sensor.size()));
  state.counters["fusion_share"] = fusion_s / total_s;
  state.counters["transform_share"] = transform_s / total_s;
  state.counters["footholds"] = static_cast<double>(footholds);
}
BENCHMARK(BM_MapWalk)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_PipelineWalk(benchmark::State& state) {
  const Frames& walk = Walk();
  PipelineOptions options;
  options.up_W = Eigen::Vector3d::UnitZ();
  for (auto _ : state) {
    for (const PointCloud& cloud : walk.world) {
      benchmark::DoNotOptimize(RunPipeline(cloud, Sole(), options));
    }
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(walk.world.size()));
}
BENCHMARK(BM_PipelineWalk)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace foothold

BENCHMARK_MAIN();
