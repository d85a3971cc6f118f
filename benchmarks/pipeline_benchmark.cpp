// The whole per-frame pipeline (RunPipeline: index, seeds, fits, contacts, map) on one core, on
// an organized 640 x 480 cloud: the simulated scene (`foothold scene`) and a real one
// (region_growing_rgb_tutorial.pcd, an OpenNI camera-frame cloud of a floor, read from
// $FOOTHOLD_REAL_DATA, default ../shared/data/real), at 100 and 300 seeds with the defaults (up
// found from the cloud, ground seeds), for a 0.20 x 0.10 m sole. The counters are the mean
// milliseconds of each stage and the footholds
// found (processor time, std::clock: on a loaded machine the wall clock also counts waiting);
// peer_ms is the peer, a nanoflann k-d tree of the same frame built after each one, and per_peer
// the frame's time in peer builds; BM_PipelineMaxPoints varies FitOptions::max_points at 300 seeds
// on the scene, BM_PipelineNeighborhoodSample the neighborhood sample.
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

#ifdef FOOTHOLD_HAVE_PCL
#include <limits>
#include <vector>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/search/organized.h>
#include <pcl/surface/mls.h>
#endif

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

// The neighborhood sample (PipelineOptions::neighborhood_sample): 0 kIndexOrder (the default),
// 1 kImageLattice, at 300 seeds on the scene.
void BM_PipelineNeighborhoodSample(benchmark::State& state) {
  PipelineOptions options;
  options.seed_count = 300;
  options.threads = 1;
  options.neighborhood_sample =
      state.range(0) == 1 ? NeighborhoodSample::kImageLattice : NeighborhoodSample::kIndexOrder;
  RunFrames(state, SceneCloud(), options);
}
BENCHMARK(BM_PipelineNeighborhoodSample)
    ->ArgName("lattice")
    ->Arg(0)
    ->Arg(1)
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

#ifdef FOOTHOLD_HAVE_PCL
// The cloud as PCL's, organized (NaN where a pixel has no return), so that MovingLeastSquares
// searches it with pcl::search::OrganizedNeighbor, PCL's own image-window search.
pcl::PointCloud<pcl::PointXYZ>::Ptr ToPcl(const PointCloud& cloud) {
  pcl::PointCloud<pcl::PointXYZ>::Ptr out(new pcl::PointCloud<pcl::PointXYZ>);
  out->width = cloud.width;
  out->height = cloud.height;
  out->is_dense = false;
  out->points.reserve(cloud.points.size());
  for (const Eigen::Vector3f& p : cloud.points) out->points.emplace_back(p.x(), p.y(), p.z());
  return out;
}

// The index of the cloud point nearest each of the pipeline's seeds (brute force, once).
pcl::IndicesPtr SeedIndices(const PointCloud& cloud, const PipelineResult& result) {
  pcl::IndicesPtr indices(new pcl::Indices);
  for (const SeedResult& seed : result.seeds) {
    const Eigen::Vector3f c = seed.fit.seed_W.cast<float>();
    float best = std::numeric_limits<float>::infinity();
    pcl::index_t at = 0;
    for (std::size_t i = 0; i < cloud.points.size(); ++i) {
      const float d = (cloud.points[i] - c).squaredNorm();
      if (d < best) best = d, at = static_cast<pcl::index_t>(i);
    }
    indices->push_back(at);
  }
  return indices;
}

// PCL's MovingLeastSquares (order 2, normals, no upsampling) at the given cloud points.
double MlsSeconds(const pcl::PointCloud<pcl::PointXYZ>::Ptr& cloud, const pcl::IndicesPtr& at,
                  double radius_m, bool kd_tree) {
  return CpuSeconds([&] {
    pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointNormal> mls;
    if (kd_tree) mls.setSearchMethod(pcl::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
    mls.setInputCloud(cloud);
    mls.setIndices(at);
    mls.setPolynomialOrder(2);
    mls.setSearchRadius(radius_m);
    mls.setComputeNormals(true);
    pcl::PointCloud<pcl::PointNormal> out;
    mls.process(out);
    benchmark::DoNotOptimize(out.size());
  });
}

// Per seed, the pipeline against PCL's MovingLeastSquares (order 2, normals) at the same radius
// and the same seed points, side by side in each iteration, on the scene at 300 seeds, one core.
// Each one's cost per seed is its whole run over the seeds: the pipeline's frame (up, index,
// seeds, fits, contacts, map) and MLS's process (its search's set-up and a local surface at each
// seed). Arg kd_tree: 1 gives MLS a pcl::search::KdTree (PCL's tutorial set-up, and what an
// unorganized cloud gets), 0 leaves it its default, pcl::search::OrganizedNeighbor for this
// organized cloud. The counter `ours_per_mls` is the goal's ratio (#13: at most 1/8);
// `mls_marginal_us` is MLS's cost of one more seed (its run at every seed less its run at a
// tenth of them, over the difference), the part no set-up can amortize.
void BM_PipelinePerSeedVsMls(benchmark::State& state) {
  const bool kd_tree = state.range(0) == 1;
  const PointCloud& cloud = SceneCloud();
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.20x0.10");
  PipelineOptions options;
  options.seed_count = 300;
  options.threads = 1;
  const PipelineResult first = RunPipeline(cloud, *foot, options);
  const pcl::PointCloud<pcl::PointXYZ>::Ptr pcl_cloud = ToPcl(cloud);
  const pcl::IndicesPtr all = SeedIndices(cloud, first);
  const pcl::IndicesPtr tenth(new pcl::Indices);
  for (std::size_t i = 0; i < all->size(); i += 10) tenth->push_back((*all)[i]);
  double ours_s = 0.0, mls_s = 0.0, mls_tenth_s = 0.0;
  for (auto _ : state) {
    ours_s += CpuSeconds([&] {
      const PipelineResult result = RunPipeline(cloud, *foot, options);
      benchmark::DoNotOptimize(result.map.patches().data());
    });
    state.PauseTiming();
    mls_s += MlsSeconds(pcl_cloud, all, first.radius_m, kd_tree);
    mls_tenth_s += MlsSeconds(pcl_cloud, tenth, first.radius_m, kd_tree);
    state.ResumeTiming();
  }
  const double n = static_cast<double>(state.iterations());
  const double seeds = static_cast<double>(all->size());
  const double ours_us = 1e6 * ours_s / n / seeds;
  const double mls_us = 1e6 * mls_s / n / seeds;
  state.counters["ours_us"] = ours_us;
  state.counters["mls_us"] = mls_us;
  state.counters["ours_per_mls"] = ours_us / mls_us;
  state.counters["mls_marginal_us"] =
      1e6 * (mls_s - mls_tenth_s) / n / (seeds - static_cast<double>(tenth->size()));
  // The neighborhoods both see: the pipeline's before its subsample (FitOptions::max_points) and
  // PCL's organized search's.
  double ours_points = 0.0, pcl_points = 0.0;
  pcl::search::OrganizedNeighbor<pcl::PointXYZ> search;
  search.setInputCloud(pcl_cloud);
  pcl::Indices found;
  std::vector<float> d2;
  for (std::size_t s = 0; s < all->size(); ++s) {
    ours_points += static_cast<double>(first.seeds[s].fit.num_points);
    pcl_points += search.radiusSearch((*pcl_cloud)[(*all)[s]], first.radius_m, found, d2);
  }
  state.counters["ours_points"] = ours_points / static_cast<double>(all->size());
  state.counters["pcl_points"] = pcl_points / static_cast<double>(all->size());
  state.counters["radius_m"] = first.radius_m;
}
BENCHMARK(BM_PipelinePerSeedVsMls)
    ->ArgName("kd_tree")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond);
#endif

}  // namespace
}  // namespace foothold

BENCHMARK_MAIN();
