// FitAtSeeds on several threads gives the one-thread result bit for bit, and the parallel loop
// under it hands out every index once and propagates exceptions. Run under ThreadSanitizer by
// the test command (files named *_threads_test.cpp).
#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "common/parallel_for.h"
#include "foothold/fitting/fit_json.h"
#include "foothold/fitting/seed_fit.h"
#include "foothold/fitting/seeds.h"
#include "foothold/scene/simulate_scan.h"
#include "foothold/scene/terrain.h"

namespace foothold {
namespace {

TEST(FitAtSeedsThreads, AnyThreadCountGivesTheOneThreadResult) {
  DepthCamera camera;
  camera.intrinsics = CameraIntrinsics::Scaled(160, 120);
  const PointCloud cloud = SimulateScan(DefaultTerrain(), camera, 11).cloud;
  const NeighborhoodIndex index(cloud);
  std::vector<Eigen::Vector3d> seeds_W;
  for (const std::size_t i : SpreadSeeds(cloud, 60, 5)) {
    seeds_W.push_back(cloud.points[i].cast<double>());
  }
  SeedFitOptions options;
  options.fit.viewpoint_W = cloud.sensor_origin;
  options.threads = 1;
  std::vector<std::string> expected;
  for (const SeedFit& f : FitAtSeeds(cloud, index, seeds_W, options)) {
    expected.push_back(SeedFitToJson(f).dump());
  }
  for (const int threads : {2, 3, 8, 0}) {
    options.threads = threads;
    const std::vector<SeedFit> fits = FitAtSeeds(cloud, index, seeds_W, options);
    ASSERT_EQ(fits.size(), expected.size());
    for (std::size_t s = 0; s < fits.size(); ++s) {
      EXPECT_EQ(SeedFitToJson(fits[s]).dump(), expected[s]) << "threads " << threads;
    }
  }
}

TEST(ParallelFor, EveryIndexExactlyOnce) {
  for (const std::size_t count : {0u, 1u, 2u, 7u, 1000u}) {
    for (const int threads : {1, 2, 4, 0}) {
      std::vector<std::atomic<int>> hits(count);
      internal::ParallelFor(count, threads, [&](std::size_t i) { hits[i].fetch_add(1); });
      for (std::size_t i = 0; i < count; ++i) EXPECT_EQ(hits[i].load(), 1) << i;
    }
  }
}

TEST(ParallelFor, TheFirstExceptionReachesTheCaller) {
  for (const int threads : {1, 4}) {
    std::atomic<int> calls{0};
    EXPECT_THROW(internal::ParallelFor(100, threads,
                                       [&](std::size_t i) {
                                         calls.fetch_add(1);
                                         if (i == 10) throw std::runtime_error("index 10");
                                       }),
                 std::runtime_error);
    // One thread stops right after the throwing index; more may finish indices in flight.
    if (threads == 1) {
      EXPECT_EQ(calls.load(), 11);
    }
    EXPECT_LE(calls.load(), 100);
  }
}

TEST(ParallelFor, ThreadCountResolution) {
  EXPECT_EQ(internal::ResolveThreadCount(3), 3);
  EXPECT_EQ(internal::ResolveThreadCount(0),
            std::max(1, static_cast<int>(std::thread::hardware_concurrency())));
}

}  // namespace
}  // namespace foothold
